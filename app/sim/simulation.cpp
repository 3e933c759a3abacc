#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "physics/forces.hpp"

namespace lahaut {

Simulation::Simulation(SceneSpec spec, const std::string& backend_name)
    : spec_(std::move(spec)), backend_name_(backend_name) {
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
  spec_ = spec;
  backend_->update_params(spec_);
}

void Simulation::set_thrust(const Vec3& thrust) { pending_.thrust = forces::cap_thrust(spec_.thrust, thrust); }

void Simulation::step() {
  if (diverged()) return;
  backend_->step(spec_.dt, pending_);
  pending_.add_balloons = pending_.release_balloons = 0;
  backend_->snapshot(snapshot_);
  step_ms_.push_back(backend_->stats().step_ms);
  ++steps_;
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
