#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "physics/forces.hpp"
#include "physics/scene_keys.hpp"
#include "sim/bounded_record.hpp"

namespace lahaut {

anim::AnimSpec anim_spec_for_scene(const SceneSpec& spec) {
  anim::AnimSpec a;
  a.flock.count = std::max(0, spec.birds.count);
  a.flock.centre = glm::vec3(spec.house.position) + a.flock.centre;  // 10 above the house
  a.flock.seed = spec.seed;
  const float back = -0.5f * static_cast<float>(spec.house.size.z);
  a.exhaust.pipes = {{{-0.9f, 0.4f, back}, {0.0f, 0.0f, -1.0f}, 0.07f, 0.5f, 0.0f},
                     {{0.9f, 0.4f, back}, {0.0f, 0.0f, -1.0f}, 0.07f, 0.5f, 0.5f}};
  // Particles sized for that pipe (the anim defaults suit the original's 0.04 pipe).
  a.exhaust.smoke_size0 = 0.12f;
  a.exhaust.smoke_size1 = 1.1f;
  a.exhaust.smoke_lifetime = 3.0f;
  a.exhaust.smoke_speed = 0.8f;
  a.exhaust.smoke_per_puff = 8;
  a.exhaust.smoke_alpha = 0.85f;  // the original's 0.5 fades to nothing on puffs this big
  a.exhaust.smoke_color = {0.42f, 0.42f, 0.44f};
  a.exhaust.flame_size0 = 0.14f;
  a.exhaust.flame_size1 = 0.45f;
  a.exhaust.flame_rate = 120.0f;
  a.exhaust.flame_alpha = 0.9f;
  a.exhaust.flame_speed = 4.0f;
  a.exhaust.seed = spec.seed + 6;
  return a;
}

Simulation::Simulation(SceneSpec spec, const std::string& backend_name)
    : spec_(std::move(spec)), backend_name_(backend_name), anim_spec_(anim_spec_for_scene(spec_)) {
  rebuild();
}

void Simulation::rebuild() {
  backend_ = make_backend(backend_name_);
  backend_->build(spec_);
  backend_->snapshot(snapshot_);
  accumulator_ = 0.0;
  pending_ = Controls{};
  steps_ = 0;
  step_ms_.clear();
  maxima_ = RunMaxima{};
  rebuild_anim();
}

void Simulation::rebuild_anim() {
  anim_spec_.flock.count = std::max(0, spec_.birds.count);
  anim_.reset(anim_spec_, static_cast<float>(spec_.ground.height));
  anim_.snapshot(anim_snapshot_);
}

void Simulation::set_anim_params(const anim::AnimSpec& spec) {
  const bool respawn = spec.flock.count != anim_spec_.flock.count ||
                       spec.exhaust.pipes.size() != anim_spec_.exhaust.pipes.size();
  anim_spec_ = spec;
  if (respawn) {
    spec_.birds.count = spec.flock.count;
    anim_.reset(anim_spec_, static_cast<float>(spec_.ground.height));
  } else {
    anim_.set_params(anim_spec_);
  }
  anim_.snapshot(anim_snapshot_);
}

void Simulation::reset() { rebuild(); }

void Simulation::set_backend(const std::string& name) {
  backend_name_ = name;
  rebuild();
}

void Simulation::set_spec(SceneSpec spec) {
  spec_ = std::move(spec);
  anim_spec_ = anim_spec_for_scene(spec_);
  rebuild();
}

void Simulation::apply_live_params(const SceneSpec& spec) {
  scene_keys::copy_live(spec, spec_);  // only what the backend takes live: spec_ stays its scene
  backend_->update_params(spec_);
}

void Simulation::set_thrust(const Vec3& thrust) { pending_.thrust = forces::cap_thrust(spec_.thrust, thrust); }

void Simulation::step() {
  if (diverged()) return;
  backend_->step(spec_.dt, pending_);
  pending_.add_balloons = pending_.release_balloons = 0;
  backend_->snapshot(snapshot_);
  const StepStats st = backend_->stats();
  append_bounded(step_ms_, st.step_ms, kStepRecords);
  maxima_.observe(st);
  ++steps_;
  const auto t0 = std::chrono::steady_clock::now();
  anim_.step(spec_.dt, snapshot_);
  anim_.snapshot(anim_snapshot_);
  anim_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int Simulation::advance(double wall_seconds, double time_scale, int max_steps) {
  accumulator_ += std::max(0.0, wall_seconds) * std::max(0.0, time_scale);
  int n = 0;
  while (accumulator_ >= spec_.dt && n < max_steps) {
    step();
    accumulator_ -= spec_.dt;
    ++n;
  }
  if (n == max_steps) accumulator_ = std::min(accumulator_, spec_.dt);  // drop the backlog
  return n;
}

double median(std::vector<double> values) { return percentile(std::move(values), 0.5); }

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double idx = std::clamp(p, 0.0, 1.0) * (values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(idx));
  const size_t hi = std::min(values.size() - 1, lo + 1);
  return values[lo] + (values[hi] - values[lo]) * (idx - lo);
}

}  // namespace lahaut
