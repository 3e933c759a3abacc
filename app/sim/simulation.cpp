#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "physics/forces.hpp"
#include "physics/scene_keys.hpp"
#include "physics/state_hash.hpp"
#include "sim/bounded_record.hpp"

namespace lahaut {

anim::AnimSpec anim_spec_for_scene(const SceneSpec& spec) {
  anim::AnimSpec a;
  a.flock = spec.flock;
  a.flock.count = std::max(0, spec.birds.count);
  a.flock.centre = glm::vec3(spec.house.position) + spec.flock.centre;  // relative in the scene
  a.flock.seed = spec.seed;
  a.exhaust = spec.exhaust;
  a.exhaust.pipes.clear();
  const float back = -0.5f * static_cast<float>(spec.house.size.z);
  const std::vector<Vec3>& at = spec.exhaust_pipes.at;
  for (size_t i = 0; i < at.size(); ++i) {
    anim::PipeSpec p;
    p.base = {static_cast<float>(at[i].x), static_cast<float>(at[i].y),
              back + static_cast<float>(at[i].z)};
    p.direction = {0.0f, 0.0f, -1.0f};
    p.radius = static_cast<float>(spec.exhaust_pipes.radius);
    p.length = static_cast<float>(spec.exhaust_pipes.length);
    p.phase = static_cast<float>(i) / static_cast<float>(at.size());
    a.exhaust.pipes.push_back(p);
  }
  a.exhaust.seed = spec.seed + 6;
  return a;
}

bool is_anim_key(const scene_keys::Key& key) {
  return key.table == "birds" || key.table == "flock" || key.table == "exhaust";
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
  anim_spec_ = anim_spec_for_scene(spec_);
  anim_.reset(anim_spec_, static_cast<float>(spec_.ground.height));
  anim_.snapshot(anim_snapshot_);
}

void Simulation::reset() { rebuild(); }

void Simulation::set_backend(const std::string& name) {
  backend_name_ = name;
  rebuild();
}

void Simulation::set_spec(SceneSpec spec) {
  spec_ = std::move(spec);
  rebuild();
}

void Simulation::apply_live_params(const SceneSpec& spec) {
  scene_keys::copy_live(spec, spec_);  // only the live keys: spec_ stays the scene that runs
  backend_->update_params(spec_);
  // The flock and the exhaust take their live keys too; a new bird count re-spawns the flock.
  anim::AnimSpec next = anim_spec_for_scene(spec_);
  const bool respawn = next.flock.count != anim_spec_.flock.count ||
                       next.exhaust.pipes.size() != anim_spec_.exhaust.pipes.size();
  anim_spec_ = std::move(next);
  if (respawn)
    anim_.reset(anim_spec_, static_cast<float>(spec_.ground.height));
  else
    anim_.set_params(anim_spec_);
  anim_.snapshot(anim_snapshot_);
}

void Simulation::hand_over_snapshots(WorldSnapshot& world, AnimSnapshot& anim) {
  world = std::move(snapshot_);
  anim = std::move(anim_snapshot_);
  snapshot_ = world;  // a copy: the backend and the flock are not asked again
  anim_snapshot_ = anim;
}

uint64_t Simulation::state_hash() const {
  StateHasher h;
  h.add(backend_->state_hash());
  for (const scene_keys::Key& key : scene_keys::table()) {
    if (!is_anim_key(key)) continue;
    const std::string text = key.full_name() + "=" + scene_keys::value_text(key, spec_);
    h.add_bytes(text.data(), text.size());
  }
  return h.value();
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
