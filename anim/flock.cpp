#include "anim/flock.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#if defined(_OPENMP)
#include <omp.h>
#endif

#include "anim/boid_forces.hpp"
#include "anim/flap.hpp"
#include "rng.hpp"
#include "state_hash.hpp"

namespace lahaut::anim {

namespace {
constexpr glm::vec3 kUp{0.0f, 1.0f, 0.0f};

glm::vec3 random_in_ball(Rng& rng) {
  for (;;) {
    const glm::vec3 p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (glm::dot(p, p) <= 1.0f) return p;
  }
}

// Any unit vector across the unit f (used when flight is vertical).
glm::vec3 any_across(const glm::vec3& f) {
  const glm::vec3 a = std::abs(f.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
  return glm::normalize(a - glm::dot(a, f) * f);
}

// See FlockSpec::scale_with_count.
float count_scale(const FlockSpec& s, int n) {
  return s.scale_with_count ? std::max(1.0f, std::cbrt(static_cast<float>(n) / 20.0f)) : 1.0f;
}

glm::quat frame(const glm::vec3& up, const glm::vec3& fwd) {
  return glm::quat_cast(glm::mat3(glm::cross(up, fwd), up, fwd));
}
}  // namespace

void Flock::reset(const FlockSpec& spec, float ground_height) {
  spec_ = spec;
  const int n = std::max(0, spec.count);
  Rng rng(spec.seed);
  pos_.resize(n);
  vel_.resize(n);
  up_.assign(n, kUp);
  lateral_.assign(n, glm::vec3(0.0f));
  orient_.assign(n, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  flap_.resize(n);
  flap_phase_.resize(n);
  flap_rate_.resize(n);
  acc_.assign(n, glm::vec3(0.0f));
  const float radius = spec.spawn_radius * count_scale(spec, n);
  const float floor_y = ground_height + 0.5f;
  const double heading_angle = 2.0 * 3.14159265358979 * rng.uniform();
  const glm::vec3 heading(std::cos(heading_angle), 0.0f, std::sin(heading_angle));
  for (int i = 0; i < n; ++i) {
    glm::vec3 p = spec.centre + radius * random_in_ball(rng);
    if (p.y < floor_y) p.y = floor_y + (floor_y - p.y) * 0.1f;
    pos_[i] = p;
    // A flock sets off together: one heading, each bird within about 30 degrees of it.
    vel_[i] = spec.initial_speed * glm::normalize(heading + 0.5f * random_in_ball(rng));
    flap_phase_[i] = static_cast<float>(rng.uniform());
    flap_rate_[i] =
        static_cast<float>(rng.uniform(1.0 - spec.flap_speed_jitter, 1.0 + spec.flap_speed_jitter));
  }
  time_ = 0.0;
  for (int i = 0; i < n; ++i) {
    const glm::vec3 f = forward(i);
    glm::vec3 u = kUp - glm::dot(kUp, f) * f;
    u = glm::length(u) > 1e-3f ? glm::normalize(u) : any_across(f);
    up_[i] = u;
    orient_[i] = frame(u, f);
    flap_[i] = flap_weight(time_, spec.flap_speed * flap_rate_[i], spec.flap_extrapolation,
                           flap_phase_[i]);
  }
  set_params(spec);
  samples_ = 0;
  headings_.assign(static_cast<size_t>(n) * history_, glm::vec3(0.0f));
  valid_from_.assign(n, 0);
  abrupt_bird_.assign(n, 0);
  abrupt_total_ = 0;
  house_contacts_ = ground_contacts_ = 0;
}

void Flock::set_params(const FlockSpec& spec) {
  const int count = spec_.count;
  const glm::vec3 centre = spec_.centre;
  const uint64_t seed = spec_.seed;
  const int history = history_;
  spec_ = spec;
  spec_.count = count;
  spec_.centre = centre;
  spec_.seed = seed;
  house_distance_ = spec_.house_distance * count_scale(spec_, static_cast<int>(pos_.size()));
  const float interval = std::max(spec_.heading_sample, 1e-3f);
  history_ = static_cast<int>(std::lround(spec_.abrupt_window / interval)) + 1;
  if (history_ != history && !headings_.empty()) {  // the ring changed shape: start it over
    headings_.assign(pos_.size() * history_, glm::vec3(0.0f));
    std::fill(valid_from_.begin(), valid_from_.end(), samples_);
  }
}

void Flock::set_bird(int i, const glm::vec3& p, const glm::vec3& v) {
  pos_[i] = p;
  vel_[i] = v;
  const glm::vec3 f = forward(i);
  glm::vec3 u = kUp - glm::dot(kUp, f) * f;
  u = glm::length(u) > 1e-3f ? glm::normalize(u) : any_across(f);
  up_[i] = u;
  orient_[i] = frame(u, f);
  valid_from_[i] = samples_;
}

glm::vec3 Flock::forward(int i) const {
  const float s = glm::length(vel_[i]);
  if (s > 1e-5f) return vel_[i] / s;
  return glm::mat3_cast(orient_[i])[2];
}

void Flock::prepare(const FlockInputs& in) {
  const size_t n = pos_.size();
  glm::dvec3 c(0.0);
  for (const glm::vec3& p : pos_) c += glm::dvec3(p);
  centre_ = n ? glm::vec3(c / static_cast<double>(n)) : glm::vec3(0.0f);
  // Dense flock: shrink the alignment neighbourhood (never below 1.1 delta: separation always
  // sees every bird closer than delta) so a bird expects about max_neighbours in it.
  const float radius = std::max(spec_.neighbour_radius, 1.1f * spec_.separation_radius);
  // Cells of half the query radius: a query scans 5^3 small cells (15.6 r^3) rather than 3^3
  // big ones (27 r^3) around its ball (4.2 r^3).
  grid_.build(pos_, 0.5f * radius, vel_);
  const double cell = grid_.cell_size(), ratio = radius / cell;
  const double expected = std::min(4.18879 * grid_.mean_cell_occupancy() * ratio * ratio * ratio,
                                   static_cast<double>(pos_.size()) - 1.0);
  neighbour_radius_ = radius;
  if (spec_.max_neighbours > 0.0f && expected > spec_.max_neighbours) {
    const float shrunk = radius * static_cast<float>(std::cbrt(spec_.max_neighbours / expected));
    neighbour_radius_ = std::max(shrunk, 1.1f * spec_.separation_radius);
    if (neighbour_radius_ < radius) grid_.build(pos_, 0.5f * neighbour_radius_, vel_);
  }
  if (spec_.steer_to_avoid)
    canopy_.build(in.balloons, spec_.canopy_cell);
  else
    canopy_.build({}, spec_.canopy_cell);
}

ForceBreakdown Flock::forces_on(int i, const FlockInputs& in) {
  prepare(in);
  return compute(i, in);
}

ForceBreakdown Flock::compute(int i, const FlockInputs& in) const {
  const FlockSpec& s = spec_;
  const glm::vec3 p = pos_[i], v = vel_[i];
  const float speed = glm::length(v);
  const glm::vec3 fwd = forward(i);
  ForceBreakdown f;
  f.cohesion = boids::cohesion(p, centre_, s.cohesion);

  boids::NeighbourSums sums;
  int count = 0;
  const float delta = s.separation_radius, radius = neighbour_radius_, far = s.far_weight;
  grid_.for_each_within_payload(
      p, radius, [&](uint32_t j, float d2, const glm::vec3& pj, const glm::vec3& vj) {
        if (static_cast<int>(j) == i) return;
        const float d = std::sqrt(d2);
        const float w = boids::neighbour_weight(d, delta, radius, far);
        if (w <= 0.0f) return;
        sums.add(w, d, delta, p, v, pj, vj);
        ++count;
      });
  f.neighbours = count;
  f.separation = boids::separation(sums, s.separation);
  f.alignment = boids::alignment(sums, s.alignment);

  const glm::vec3 anchor = in.house_anchor();
  f.house =
      boids::house_attraction(p, anchor, s.house_attraction, house_distance_, s.house_min_distance);
  f.house_alignment = boids::house_alignment(v, in.house_velocity, s.house_alignment);
  f.ground = boids::ground_repulsion(p, in.ground_height, s.ground_repulsion, s.ground_min_height);
  if (s.steer_to_avoid) {
    // Pushes away from an obstacle keep only their part across the flight: they turn the bird,
    // they never brake it to a stop and send it back. The house's, like the look-ahead steering,
    // acts as a turn rate (scaled by speed / max_speed), so a slow bird is not spun around faster.
    const float turn = std::min(1.0f, speed / s.max_speed);
    if (glm::dot(f.house, anchor - p) < 0.0f) f.house = turn * boids::lateral(f.house, fwd);
    f.ground = boids::lateral(f.ground, fwd);
    f.avoid = avoid(i, p, fwd, speed, in);
  }
  return f;
}

glm::vec3 Flock::avoid(int i, const glm::vec3& p, const glm::vec3& fwd, float speed,
                       const FlockInputs& in) const {
  const FlockSpec& s = spec_;
  const float look = s.avoid_distance;
  float best = look, t = 0.0f;
  bool hit = false;
  glm::vec3 away(0.0f);
  if (in.has_house_body()) {
    const Box b = in.house_box().inflated(s.avoid_margin + s.bird_radius);
    if (ray_box(p, fwd, b, best, t)) {
      hit = true;
      best = t;
      away = p + t * fwd - b.centre();
    }
  }
  glm::vec3 c;
  if (canopy_.ray(p, fwd, best, s.avoid_margin, t, c) && (!hit || t < best)) {
    hit = true;
    best = t;
    away = p + t * fwd - c;
  }
  if (fwd.y < -1e-4f) {
    const float plane = in.ground_height + s.ground_avoid_height;
    const float tg = std::max(0.0f, (p.y - plane) / -fwd.y);
    if (tg < best) {
      hit = true;
      best = tg;
      away = kUp;
    }
  }
  if (!hit) return glm::vec3(0.0f);
  // Head-on: turn toward the side the bird is already banked (its left, x, or right).
  const glm::mat3 b = glm::mat3_cast(orient_[i]);
  const glm::vec3 side = glm::dot(lateral_[i], b[0]) >= 0.0f ? b[0] : -b[0];
  return boids::avoid_steer(fwd, speed, best, look, away, side, s.avoid_weight, s.max_speed);
}

void Flock::constrain(glm::vec3& p, glm::vec3& v, const FlockInputs& in) {
  const float floor_y = in.ground_height + spec_.ground_clearance;
  if (in.has_house_body()) {
    const Box b = in.house_box().inflated(spec_.bird_radius);
    if (b.contains(p)) {
      // Out through the nearest face; the bottom only if there is room under the house.
      float best = std::numeric_limits<float>::max();
      int axis = 0;
      float side = 1.0f;
      for (int a = 0; a < 3; ++a) {
        const float lo = p[a] - b.lo[a], hi = b.hi[a] - p[a];
        if (hi < best) best = hi, axis = a, side = 1.0f;
        const bool bottom_blocked = a == 1 && b.lo.y < floor_y;
        if (lo < best && !bottom_blocked) best = lo, axis = a, side = -1.0f;
      }
      p[axis] = side > 0.0f ? b.hi[axis] : b.lo[axis];
      ++house_contacts_;
      const float vh = in.house_velocity[axis] * side;
      if (v[axis] * side < vh) v[axis] = vh * side;
    }
  }
  if (p.y < floor_y) {
    p.y = floor_y;
    ++ground_contacts_;
    v.y = std::max(v.y, 0.0f);
  }
}

void Flock::orient(int i, const glm::vec3& v_old, float dt) {
  const FlockSpec& s = spec_;
  const glm::vec3 f = forward(i);
  const glm::vec3 a = (vel_[i] - v_old) / dt;
  const glm::vec3 a_lat = a - glm::dot(a, f) * f;
  const float k = 1.0f - std::exp(-dt / std::max(s.bank_smoothing, 1e-4f));
  lateral_[i] += (a_lat - lateral_[i]) * k;
  const glm::vec3 l = lateral_[i] - glm::dot(lateral_[i], f) * f;
  glm::vec3 u0 = kUp - f.y * f;
  glm::vec3 up;
  const float len = glm::length(u0);
  if (len > 1e-3f) {
    // Coordinated turn: up leans toward the lateral acceleration, bank = atan(a_r / (g + a_u)).
    u0 /= len;
    const glm::vec3 r0 = glm::cross(f, u0);
    const float bank = std::clamp(std::atan2(glm::dot(l, r0), s.bank_gravity + glm::dot(l, u0)),
                                  -s.max_bank, s.max_bank);
    up = std::cos(bank) * u0 + std::sin(bank) * r0;
  } else {
    up = up_[i] - glm::dot(up_[i], f) * f;  // vertical flight: keep the last up
    up = glm::length(up) > 1e-3f ? glm::normalize(up) : any_across(f);
  }
  up_[i] = up;
  orient_[i] = frame(up, f);
}

void Flock::sample_headings() {
  const int n = size();
  const int64_t m = samples_;
  const int k = history_;
  const float cos_limit = std::cos(spec_.abrupt_angle);
  for (int i = 0; i < n; ++i) {
    const glm::vec3 h = forward(i);
    glm::vec3* ring = headings_.data() + static_cast<size_t>(i) * k;
    bool abrupt = false;
    for (int j = 1; j < k && m - j >= valid_from_[i]; ++j) {
      if (glm::dot(h, ring[(m - j) % k]) < cos_limit) {
        abrupt = true;
        break;
      }
    }
    ring[m % k] = h;
    if (abrupt) {  // one turn counts once: later samples compare only with this one onward
      ++abrupt_bird_[i];
      ++abrupt_total_;
      valid_from_[i] = m;
    }
  }
  ++samples_;
}

void Flock::step(float dt, const FlockInputs& in) {
  if (dt <= 0.0f) return;
  const int n = size();
  prepare(in);
  // In cell order, so neighbouring birds query the same cells one after another.
  const std::span<const uint32_t> order = grid_.order();
  const int threads = spec_.threads > 0 ? spec_.threads : 0;
#if defined(_OPENMP)
  const bool parallel = n >= 2048 && threads != 1;
#pragma omp parallel for schedule(static) if (parallel) \
    num_threads(threads > 0 ? threads : omp_get_max_threads())
#endif
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<int>(order[k]);
    acc_[i] = compute(i, in).total();
  }
  for (int i = 0; i < n; ++i) {
    const glm::vec3 v_old = vel_[i];
    glm::vec3 v = boids::limit_speed(v_old + dt * acc_[i], spec_.min_speed, spec_.max_speed);
    glm::vec3 p = pos_[i] + dt * v;
    constrain(p, v, in);
    pos_[i] = p;
    vel_[i] = v;
    orient(i, v_old, dt);
  }
  time_ += dt;
  for (int i = 0; i < n; ++i)
    flap_[i] = flap_weight(time_, spec_.flap_speed * flap_rate_[i], spec_.flap_extrapolation,
                           flap_phase_[i]);
  const double interval = std::max(spec_.heading_sample, 1e-3f);
  if (time_ + 1e-6 >= static_cast<double>(samples_) * interval) sample_headings();
}

FlockFigures Flock::figures(const FlockInputs& in) const {
  FlockFigures out;
  const int n = size();
  out.birds = n;
  out.abrupt_turns = abrupt_total_;
  if (n == 0) return out;
  const glm::vec3 anchor = in.house_anchor();
  const Box box = in.house_box();
  double sum = 0.0;
  for (const glm::vec3& p : pos_) {
    sum += glm::length(p - anchor);
    if (p.y < in.ground_height) ++out.birds_below_ground;
    if (in.has_house_body() && box.contains(p)) ++out.birds_inside_house;
  }
  out.mean_distance_to_house = sum / n;
  if (n >= 2) {
    // Exact: the closest pair within r is the closest pair overall; widen r until one is found.
    float r = std::max(spec_.neighbour_radius, 1e-3f);
    for (;;) {
      figure_grid_.build(pos_, r);
      float best = std::numeric_limits<float>::max();
      for (int i = 0; i < n; ++i)
        figure_grid_.for_each_within(pos_[i], r, [&](uint32_t j, float d2) {
          if (static_cast<int>(j) != i) best = std::min(best, d2);
        });
      if (best <= r * r) {
        out.min_bird_distance = std::sqrt(best);
        break;
      }
      r *= 4.0f;
    }
  }
  return out;
}

uint64_t Flock::state_hash() const {
  StateHasher h;
  h.add(time_);
  h.add(pos_.size());
  h.add_bytes(pos_.data(), pos_.size() * sizeof(glm::vec3));
  h.add_bytes(vel_.data(), vel_.size() * sizeof(glm::vec3));
  h.add_bytes(up_.data(), up_.size() * sizeof(glm::vec3));
  h.add_bytes(lateral_.data(), lateral_.size() * sizeof(glm::vec3));
  h.add_bytes(flap_.data(), flap_.size() * sizeof(float));
  h.add_bytes(headings_.data(), headings_.size() * sizeof(glm::vec3));
  h.add_bytes(valid_from_.data(), valid_from_.size() * sizeof(int64_t));
  h.add(samples_);
  h.add(abrupt_total_);
  return h.value();
}

}  // namespace lahaut::anim
