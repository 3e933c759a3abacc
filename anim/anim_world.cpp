#include "anim/anim_world.hpp"

#include <algorithm>
#include <glm/gtc/quaternion.hpp>

#include "state_hash.hpp"

namespace lahaut::anim {

void balloon_spheres(const WorldSnapshot& snap, std::vector<Sphere>& out) {
  out.resize(snap.balloons.size());
  for (size_t i = 0; i < snap.balloons.size(); ++i) {
    const BalloonView& b = snap.balloons[i];
    // Both spheres lie on the axis: the big one at position, the small one offset below it.
    const glm::vec3 axis = b.orientation * glm::vec3(0.0f, 1.0f, 0.0f);
    // Along the axis they span [lo, hi] around the big centre; the smallest enclosing sphere
    // of two spheres on a line is centred on it with half that span as radius.
    const float lo = std::min(-b.radius, -b.offset - b.small_radius);
    const float hi = std::max(b.radius, -b.offset + b.small_radius);
    out[i] = {b.position + axis * (0.5f * (lo + hi)), 0.5f * (hi - lo)};
  }
}

FlockInputs flock_inputs(const WorldSnapshot& snap, float ground_height,
                         std::span<const Sphere> balloons) {
  FlockInputs in;
  in.house_position = snap.house_position;
  in.house_velocity = snap.house_velocity;
  in.house_size = snap.house_size;
  in.balloons = balloons;
  in.ground_height = ground_height;
  return in;
}

void AnimWorld::reset(const AnimSpec& spec, float ground_height) {
  spec_ = spec;
  ground_ = ground_height;
  time_ = 0.0;
  flock_.reset(spec.flock, ground_height);
  exhaust_.reset(spec.exhaust);
  last_ = FlockInputs{};
  last_.ground_height = ground_height;
}

void AnimWorld::set_params(const AnimSpec& spec) {
  spec_ = spec;
  flock_.set_params(spec.flock);
  exhaust_.set_params(spec.exhaust);
}

void AnimWorld::step(double dt, const WorldSnapshot& snap) {
  balloon_spheres(snap, balloons_);
  const FlockInputs in = flock_inputs(snap, ground_, balloons_);
  flock_.step(static_cast<float>(dt), in);
  ExhaustInputs ex;
  ex.house_position = snap.house_position;
  ex.house_velocity = snap.house_velocity;
  ex.motor_on = snap.thrust.x != 0.0f || snap.thrust.y != 0.0f || snap.thrust.z != 0.0f;
  exhaust_.step(static_cast<float>(dt), ex);
  last_ = in;
  last_.balloons = {};
  time_ += dt;
}

FlockFigures AnimWorld::flock_figures() const { return flock_.figures(last_); }

void AnimWorld::snapshot(AnimSnapshot& out) const {
  const auto pos = flock_.positions();
  const auto rot = flock_.orientations();
  const auto flap = flock_.flap_weights();
  const auto vel = flock_.velocities();
  const float scale = flock_.spec().draw_scale;
  out.birds.resize(pos.size());
  for (size_t i = 0; i < pos.size(); ++i) out.birds[i] = {pos[i], rot[i], flap[i], scale, vel[i]};
  const int pipes = std::min(exhaust_.pipe_count(), static_cast<int>(exhaust_.spec().pipes.size()));
  out.pipes.resize(static_cast<size_t>(pipes));
  for (int k = 0; k < pipes; ++k) {
    AnimPipe& p = out.pipes[static_cast<size_t>(k)];
    const PipeSpec& ps = exhaust_.spec().pipes[static_cast<size_t>(k)];
    p.base = exhaust_.pipe_base(k);
    p.axis = exhaust_.pipe_axis(k);
    p.radius = ps.radius;
    p.length = ps.length;
    exhaust_.radius_profile(k, p.profile);
    const float r0 = ps.radius > 0.0f ? ps.radius : 1.0f;
    for (float& r : p.profile) r /= r0;
  }
  const auto bb = exhaust_.billboards();
  out.billboards.resize(bb.size());
  const auto particles = exhaust_.particles();  // billboards are the particles, in order
  for (size_t i = 0; i < bb.size(); ++i) {
    const bool flame = i < particles.size() && particles[i].kind == ParticleKind::kFlame;
    out.billboards[i] = {bb[i].position, bb[i].size, bb[i].color, flame ? 1.0f : 0.0f};
  }
  out.motor_on = exhaust_.motor_on();
  out.bell = exhaust_.bell();
}

uint64_t AnimWorld::state_hash() const {
  StateHasher h;
  h.add(time_);
  h.add(flock_.state_hash());
  h.add(exhaust_.state_hash());
  return h.value();
}

}  // namespace lahaut::anim
