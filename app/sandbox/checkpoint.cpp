#include "sandbox/checkpoint.hpp"

#include <cstdio>
#include <exception>

#include "sandbox/sandbox_state.hpp"

namespace lahaut::sandbox {

Checkpoint take_checkpoint(const SandboxState& s) {
  Checkpoint c;
  c.state = s.sim->save_state();
  if (s.sim->backend().restore_replays()) c.world = s.sim->world_state();
  c.tunables = s.tunables;
  c.tunables.scene = s.sim->spec();  // the flock's and exhaust's parameters with it
  c.time = s.sim->time();
  return c;
}

bool restore_checkpoint(SandboxState& s, const Checkpoint& c) {
  if (!c.valid()) {
    s.status = "no checkpoint to go back to";
    return false;
  }
  try {
    s.sim->restore_state(c.state, c.world ? &*c.world : nullptr);
  } catch (const std::exception& e) {
    s.status = std::string("checkpoint not restored: ") + e.what();
    return false;
  }
  s.tunables = c.tunables;  // restore_state brought the flock's parameters back with the scene
  s.thrust.clear();
  if (s.paused_by_divergence) s.paused = false;
  s.paused_by_divergence = false;
  s.divergence_popup = false;
  s.stage_changed = true;
  char buf[96];
  std::snprintf(buf, sizeof buf, "back to t = %.2f s on %s", c.time, s.sim->backend_name().c_str());
  s.status = buf;
  return true;
}

void checkpoint_before_change(SandboxState& s) {
  if (s.editing) return;  // the same drag: the state before its first step is kept
  s.before_change = take_checkpoint(s);
  s.editing = true;
}

}  // namespace lahaut::sandbox
