// Checkpoints of the sandbox: the whole simulation (Simulation::save_state) and the sliders as
// they were. The Checkpoint section saves and restores one by hand; another is kept before every
// parameter change (one slider drag is one change), so that the divergence dialog can undo the
// change that blew the world up: the parameters before it and the state from just before it.
// Restoring is instant on every backend: where the exact restore replays the run (Bullet), the
// world is built from its state instead (Simulation::restore_state's `instant`), continuing from
// the same positions and velocities within a hot swap's jump rather than bit for bit.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "physics/world_state.hpp"

#include "sandbox/param_table.hpp"

namespace lahaut::sandbox {

struct SandboxState;

struct Checkpoint {
  std::vector<uint8_t> state;  // Simulation::save_state
  std::optional<WorldState> world;  // where restoring `state` replays (Backend::restore_replays)
  Tunables tunables;           // what the sliders showed (the parameters the world ran with)
  double time = 0.0;           // simulated seconds when it was taken
  bool valid() const { return !state.empty(); }
};

// The simulation and its parameters as they are now (before a pending slider change is applied:
// the simulation's own spec, not the sliders').
Checkpoint take_checkpoint(const SandboxState& state);
// Back to a checkpoint: the sliders and the world, the divergence forgotten. On failure the
// running world is kept and the status line says why; returns whether it restored.
bool restore_checkpoint(SandboxState& state, const Checkpoint& checkpoint);
// Called before a parameter change is applied: keeps state.before_change, once per change.
void checkpoint_before_change(SandboxState& state);

}  // namespace lahaut::sandbox
