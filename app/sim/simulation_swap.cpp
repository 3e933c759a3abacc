// Simulation::switch_backend: the hot swap. The running world's state (Backend::export_state)
// builds a world on the other backend (Backend::build_from), which takes over; everything the
// Simulation keeps around the backend goes on as it was: the step count and time, the queued
// controls and held thrust, the step records and maxima, and the animation layer (the flock,
// the exhaust), which reads the new backend's snapshot at the next step as it read the old one's.
#include <string>

#include "sim/simulation.hpp"

namespace lahaut {

void Simulation::switch_backend(const std::string& name) {
  if (name == backend_name_) return;
  std::unique_ptr<Backend> next = make_backend(name);  // throws std::invalid_argument
  if (diverged()) {
    // A diverged world has no state worth carrying (non-finite or garbage numbers): Backspace
    // (reset) starts it again, set_backend rebuilds it on the other backend from t = 0.
    const std::string why = backend_->stats().divergence;
    throw SwapError("cannot switch to " + name + ": the world on " + backend_name_ +
                    " diverged" + (why.empty() ? std::string() : " (" + why + ")") +
                    "; reset it first");
  }
  next->build_from(spec_, world_state());
  backend_ = std::move(next);
  backend_name_ = name;
  backend_->snapshot(snapshot_);
}

WorldState Simulation::world_state() const {
  WorldState state = backend_->export_state();
  state.steps = steps_;
  return state;
}

}  // namespace lahaut
