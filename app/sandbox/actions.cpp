// What each sandbox action does to the state: balloons, pause and step, reset, backend switch,
// camera and panel toggles, scene loading.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "physics/backend.hpp"
#include "physics/scene_toml.hpp"
#include "sandbox/sandbox_state.hpp"
#include "sandbox/world_builder.hpp"
#include "sim/scene_files.hpp"

namespace lahaut::sandbox {

namespace {

// After any rebuild: a fresh run for the summary and the motor, the divergence forgotten.
void after_rebuild(SandboxState& s) {
  s.summary = RunSummary{};
  s.thrust.clear();
  if (s.paused_by_divergence) s.paused = false;
  s.paused_by_divergence = false;
  s.divergence_popup = false;
  s.before_change = Checkpoint{};  // the world it undid into is gone
}

}  // namespace

void init_state(SandboxState& s, SceneSpec spec, const std::string& backend,
                const std::string& source) {
  init_state(s, std::make_unique<Simulation>(spec, backend), source);
}

void init_state(SandboxState& s, std::unique_ptr<Simulation> sim, const std::string& source) {
  s.sim = std::move(sim);
  s.tunables.scene = s.sim->spec();
  s.defaults = s.tunables;
  s.defaults.time_scale = 1.0;
  s.scene_source = source;
  s.load_text = source;
  s.stage_changed = s.frame_requested = true;
  after_rebuild(s);
}

void finish_rebuild(SandboxState& s, std::unique_ptr<Simulation> sim, const RebuildRequest& r) {
  s.sim = std::move(sim);
  if (!r.source.empty()) {  // a new scene: its own sliders, defaults and history
    s.tunables.scene = s.sim->spec();
    s.defaults = s.tunables;
    s.defaults.time_scale = 1.0;  // the sandbox's own: a new scene keeps the chosen speed
    s.scene_source = r.source;
    s.load_error.clear();
    s.history.clear();
    s.checkpoint = Checkpoint{};  // of the scene that was
  }
  s.stage_changed = s.frame_requested = true;
  after_rebuild(s);
  s.status = r.done;
}

void fail_rebuild(SandboxState& s, const RebuildRequest& r, const std::string& why) {
  if (r.swap) {
    s.status = "not switched to " + r.backend + ": " + why + " (the running world kept)";
  } else if (!r.source.empty()) {
    s.load_error = why;
    s.status = "scene not loaded: kept " + s.sim->spec().name;
  } else {
    s.status = "not rebuilt on " + r.backend + ": " + why + " (the running world kept)";
  }
}

namespace {

std::string swapped_line(const Simulation& sim) {
  char at[32];
  std::snprintf(at, sizeof at, "%.2f", sim.time());
  return "switched to " + sim.backend_name() + " at t = " + at + " s: the flight goes on";
}

}  // namespace

void finish_swap(SandboxState& s, const RebuildRequest&) { s.status = swapped_line(*s.sim); }

// The hot swap (Simulation::switch_backend): the flight goes on from where it is, so the run's
// summary, the motor, the checkpoints and the stats plot go on too (no after_rebuild). A large
// world is built beside the window as a rebuild is (Bullet builds 2,000 balloons in 0.7 s).
// Refused (a diverged world), the running world stays and the status says why.
void switch_backend(SandboxState& s, const std::string& name) {
  Simulation& sim = *s.sim;
  if (name == sim.backend_name()) return;
  if (builds_beside(sim.spec()) && !sim.diverged()) {
    RebuildRequest r{sim.spec(), name, "", ""};
    r.swap = true;
    s.rebuild_request = std::move(r);
    return;
  }
  try {
    sim.switch_backend(name);
    s.status = swapped_line(sim);
  } catch (const SwapError& e) {
    s.status = e.what();
  } catch (const std::exception& e) {
    s.status = "cannot switch to " + name + ": " + e.what();
  }
}

namespace {

// Adds n balloons, or as many as the scene's capacity still holds, and says so when it is full
// (a backend's add does nothing at capacity: its buffers are sized when the world is built).
void add_balloons(SandboxState& s, int n) {
  Simulation& sim = *s.sim;
  const int alive = static_cast<int>(sim.snapshot().balloons.size()) + sim.controls().add_balloons;
  const int room = std::max(0, sim.spec().balloon_capacity() - alive);
  sim.add_balloons(std::min(n, room));
  if (room < n)
    s.status = "the canopy is full: " + std::to_string(sim.spec().balloon_capacity()) +
               " balloons is this scene's capacity (balloons.capacity in the scene file)";
}

}  // namespace

void perform(SandboxState& s, Action a) {
  Simulation& sim = *s.sim;
  switch (a) {
    case Action::kAddBalloon:
      add_balloons(s, 1);
      break;
    case Action::kReleaseBalloon:
      sim.release_balloons(1);
      break;
    case Action::kAddTen:
      add_balloons(s, 10);
      break;
    case Action::kReleaseTen:
      sim.release_balloons(10);
      break;
    case Action::kTogglePause:
      s.paused = !s.paused;
      s.paused_by_divergence = false;
      s.status = s.paused ? "paused (N steps once)" : "running";
      break;
    case Action::kStepOnce:
      if (s.paused) ++s.steps_requested;
      break;
    case Action::kReset:
      if (builds_beside(sim.spec())) {
        s.rebuild_request =
            RebuildRequest{sim.spec(), sim.backend_name(), "", "reset " + sim.spec().name + " on " + sim.backend_name()};
        break;
      }
      sim.reset();
      after_rebuild(s);
      s.status = "reset " + sim.spec().name + " on " + sim.backend_name();
      break;
    case Action::kSwitchBackend:
      switch_backend(s, other_backend(sim.backend_name()));
      break;
    case Action::kScreenshot:
      s.screenshot_requested = true;
      break;
    case Action::kToggleFollow:
      s.follow = !s.follow;
      s.status = s.follow ? "camera follows the house" : "camera stays put";
      break;
    case Action::kFrameCamera:
      s.frame_requested = true;
      break;
    case Action::kTogglePanels:
      s.show_panels = !s.show_panels;
      break;
  }
}

void perform_pending(SandboxState& s) {
  // perform() may not add to the queue, but a copy keeps that safe if it ever does.
  const std::vector<Action> todo = std::move(s.pending);
  s.pending.clear();
  for (Action a : todo) perform(s, a);
  if (!s.load_requested.empty()) {
    const std::string name = std::move(s.load_requested);
    s.load_requested.clear();
    load_scene_into(s, name);
  }
}

void apply_tunables(SandboxState& s) {
  checkpoint_before_change(s);
  s.sim->apply_live_params(s.tunables.scene);  // the flock and the exhaust too
}

bool load_scene_into(SandboxState& s, const std::string& name_or_path) {
  try {
    SceneSpec spec = resolve_scene(name_or_path);
    validate_scene(spec, "scene " + name_or_path);
    // The files that shape its physics (canopy.shape, the house mesh), read as the commands do;
    // its notices go on the status line after the load's own.
    std::string loaded = "loaded " + spec.name + " (" + std::to_string(spec.balloons.count) + " balloons)";
    for (const std::string& notice : read_scene_files(spec)) loaded += "; notice: " + notice;
    RebuildRequest r{spec, s.sim->backend_name(), name_or_path, loaded};
    if (builds_beside(spec)) {  // the app builds it and calls finish_rebuild or fail_rebuild
      s.load_error.clear();
      s.rebuild_request = std::move(r);
      return true;
    }
    // Built aside first: a scene that fails to build leaves the running one untouched.
    finish_rebuild(s, std::make_unique<Simulation>(spec, r.backend), r);
    return true;
  } catch (const std::exception& e) {
    s.load_error = e.what();
    s.status = "scene not loaded: kept " + s.sim->spec().name;
    return false;
  }
}

}  // namespace lahaut::sandbox
