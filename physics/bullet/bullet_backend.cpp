// BulletBackend's public face: build the world from a spec, take live parameters, step with
// controls (one Bullet tick per substep), and report.
#include "bullet_backend.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>

#include "bullet_convert.hpp"
#include "bullet_scene.hpp"
#include "forces.hpp"
#include "scene_keys.hpp"
#include "step_clock.hpp"

namespace lahaut {

BulletBackend::BulletBackend() : BulletBackend(bullet::Tuning{}, "bullet") {}

BulletBackend::BulletBackend(const bullet::Tuning& tuning, std::string name)
    : tuning_(tuning), name_(std::move(name)) {}
BulletBackend::~BulletBackend() = default;

std::unique_ptr<bullet::Scene> BulletBackend::new_scene(const SceneSpec& spec) {
  scene_.reset();  // frees the previous world completely before the next one is made
  auto s = std::make_unique<bullet::Scene>();
  s->spec = spec;
  s->tuning = tuning_;
  s->h = spec.dt / std::max(1, spec.substeps);
  s->factory = std::make_unique<BalloonFactory>(s->spec);
  bullet::create_world(*s);
  return s;
}

void BulletBackend::build(const SceneSpec& spec) {
  auto s = new_scene(spec);
  for (const BalloonInit& b : s->factory->initial()) bullet::add_balloon(*s, b);
  bullet::create_curtains(*s);
  bullet::compute_stats(*s);
  scene_ = std::move(s);
  steps_ = 0;
  log_.start(spec);
}

void BulletBackend::update_params(const SceneSpec& spec) {
  if (!scene_) return;
  log_.record_params(spec);
  bullet::Scene& s = *scene_;
  SceneSpec& cur = s.spec;
  // The live keys go into the scene's spec (the balloon factory holds a reference to it: the
  // spawn keys and the palette act on the next add); what Bullet keeps in its own objects
  // (gravity, frictions, materials) is set again from it below.
  scene_keys::copy_live(spec, cur);

  const btVector3 g = bullet::to_bt(cur.gravity);
  s.world->setGravity(g);
  s.world->getWorldInfo().m_gravity = g;
  if (!cur.house.fixed) s.house->setGravity(g);
  for (auto& b : s.balloons) b->body->setGravity(g);
  // Bullet multiplies the frictions of a contact; the house's is 1 (bullet_world.cpp).
  s.ground->setFriction(static_cast<btScalar>(cur.ground.friction));
  bullet::apply_balloon_materials(s);
  for (auto& b : s.balloons) bullet::apply_rope_material(s, *b->rope);
  bullet::apply_curtain_materials(s);
}

void BulletBackend::step(double dt, const Controls& controls) {
  if (!scene_) return;
  log_.record_step(dt, controls);
  ++steps_;
  if (scene_->stats.diverged || !(dt > 0.0)) return;
  bullet::Scene& s = *scene_;
  const StepClock clock;

  const int substeps = std::max(1, s.spec.substeps);
  const double h = dt / substeps;
  if (h != s.h) {  // the soft-body materials are mapped for a tick length
    s.h = h;
    for (auto& b : s.balloons) bullet::apply_rope_material(s, *b->rope);
    bullet::apply_curtain_materials(s);
  }

  s.thrust = forces::cap_thrust(s.spec.thrust, controls.thrust);
  s.pull_impulse = Vec3{0.0};
  if (controls.add_balloons > 0 || controls.release_balloons > 0) s.wake_request = true;
  for (int i = 0; i < controls.release_balloons; ++i) bullet::release_last_attached(s);
  for (int i = 0; i < controls.add_balloons; ++i) {
    if (static_cast<int>(s.balloons.size()) >= s.spec.balloon_capacity()) break;
    std::vector<PlacedSphere> occupied;
    occupied.reserve(2 * s.balloons.size());
    for (const auto& b : s.balloons) {
      const btVector3 c = b->body->getWorldTransform().getOrigin();
      occupied.push_back({bullet::to_vec(c), b->init.radius, b->attached});
      occupied.push_back({bullet::to_vec(c - bullet::balloon_axis(*b) * static_cast<btScalar>(b->init.offset)),
                          b->init.small_radius});
    }
    bullet::add_balloon(s, s.factory->spawn(bullet::house_base(s), occupied, bullet::house_velocity(s)));
  }
  s.gusts.follow(s.spec.air, s.spec.seed);
  bullet::update_sleep(s);  // a control or a new or released balloon wakes them before the tick
  if (s.tuning.one_group_while_awake)
    s.world->getSimulationIslandManager()->setSplitIslands(s.asleep);

  // maxSubSteps = 0 makes stepSimulation take exactly one tick of length h, with gravity
  // applied before it and forces cleared after it.
  for (int k = 0; k < substeps; ++k) {
    s.world->stepSimulation(static_cast<btScalar>(h), 0, static_cast<btScalar>(h));
    bullet::collide_ropes(s);
    s.time += h;
    if (bullet::check_divergence(s)) break;
  }
  bullet::remove_expired_balloons(s);
  bullet::update_sleep(s);
  bullet::compute_stats(s);
  s.stats.house_pull = forces::lift_by_tethers(s.spec)
                           ? s.pull_impulse / dt
                           : forces::house_lift(s.spec, bullet::attached_lift_units(s), bullet::house_base(s).y) +
                                 forces::seed_string_weight(s.spec, bullet::attached_count(s));
  bullet::watch_soundness(s);
  s.stats.step_ms = clock.wall_ms();
  s.stats.step_cpu_ms = clock.thread_cpu_ms();
}

void BulletBackend::snapshot(WorldSnapshot& out) const {
  if (!scene_) {
    out.clear();
    return;
  }
  bullet::fill_snapshot(*scene_, out);
}

StepStats BulletBackend::stats() const { return scene_ ? scene_->stats : StepStats{}; }

uint64_t BulletBackend::state_hash() const { return scene_ ? bullet::hash_state(*scene_) : 0; }

double BulletBackend::time() const { return scene_ ? scene_->time : 0.0; }

}  // namespace lahaut
