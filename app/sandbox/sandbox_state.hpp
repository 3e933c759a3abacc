// SandboxState: what the sandbox's panels read and change: the simulation, the live parameters
// and their defaults (the scene as loaded), the view toggles, pause and step, the motor, the
// messages for the status line. Panels and keys ask for actions; perform() carries them out.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sandbox/checkpoint.hpp"
#include "sandbox/compare_view.hpp"
#include "sandbox/export_job.hpp"
#include "sandbox/key_bindings.hpp"
#include "sandbox/param_table.hpp"
#include "sandbox/stats_history.hpp"
#include "sandbox/thrust_control.hpp"
#include "sandbox/view_filter.hpp"
#include "sim/run_summary.hpp"
#include "sim/simulation.hpp"

namespace lahaut::sandbox {

// The physics' share of a frame: the sandbox takes no more steps a frame than fit in this
// many milliseconds at the last frame's cost per step (at least one).
inline constexpr double kPhysicsBudgetMs = 30.0;

// A rebuild of a large world (builds_beside, world_builder.hpp): perform() asks for it, the app
// builds it beside the window (its progress line showing) and hands it to finish_rebuild. Smaller
// worlds are rebuilt at once.
struct RebuildRequest {
  SceneSpec spec;
  std::string backend;
  std::string source;  // a new scene's name or file; empty: the running scene again
  std::string done;    // the status line once it is there
  // A hot swap (Simulation::switch_backend) of the running world to `backend`, not a rebuild:
  // the app runs it beside the window on the running Simulation (WorldBuilder::start_swap),
  // which takes no step meanwhile, then calls finish_swap.
  bool swap = false;
};

struct SandboxState {
  std::unique_ptr<Simulation> sim;
  std::string scene_source;  // the --scene argument or the last file/name loaded
  Tunables tunables;         // what the sliders show; tunables.scene is the spec the sim runs
  Tunables defaults;         // the scene as loaded: what "reset" goes back to

  ViewToggles view;
  ThrustControl thrust;
  bool paused = false;
  bool paused_by_divergence = false;
  bool divergence_popup = false;  // open the "diverged" dialog next frame
  int steps_requested = 0;        // single steps asked while paused
  bool show_panels = true;
  bool follow = true;
  bool frame_requested = true;  // refit the camera on the next frame
  bool screenshot_requested = false;
  bool shadows_changed = false;  // the renderer must be rebuilt
  bool stage_changed = true;     // the renderer's stage (ground) must be set again

  std::string load_text;   // the "Load scene" field
  std::string load_error;  // the last SceneError of a load, shown under the field
  std::string param_error;  // a typed slider value refused or clamped (param_edit.hpp), shown in red
  std::string status;      // the status line's message (last action, screenshot file, ...)

  RunSummary summary;  // since the last rebuild, for --stats-on-exit
  Checkpoint checkpoint;     // saved by hand (the Checkpoint section)
  Checkpoint before_change;  // before the last parameter change ("Undo last change")
  bool editing = false;      // a parameter is being changed (one drag is one change)
  StatsHistory history;
  double fps = 0.0;
  double physics_ms = 0.0;  // mean wall ms per step over the last frame's steps
  double draw_ms = 0.0;     // CPU ms of the renderer's draw calls this frame (SceneRenderer::stats)
  int balloons_culled = 0, shadow_balloons_culled = 0;  // this frame's (render/frame_stats.hpp)
  // The scene is drawn at this fraction of the viewport's pixels and stretched over it
  // (render/scaled_view.hpp; View panel, --render-scale); 1: drawn straight into the window.
  float render_scale = 1.0f;
  bool auto_resolution = true;  // render_scale follows the frame rate (resolution_control.hpp)
  double frame_ms = 0.0;    // wall ms of the last frame: events, steps, panels, drawing, swap
  CompareState compare;     // the other backend beside this one (compare_view.hpp)
  int steps_last_frame = 0;
  // Simulated seconds per wall second over the last half second of running: under 1 (times the
  // time scale) when the physics' budget per frame cannot keep up (sandbox_app.cpp).
  double sim_speed = 1.0;

  ExportSettings export_settings;  // the Export section's fields
  std::unique_ptr<ExportJob> export_job = std::make_unique<ExportJob>();  // its thread, when running

  std::vector<Action> pending;  // asked by panels and keys, done by perform() before the next step
  std::string load_requested;   // a scene to load before the next step (it replaces `sim`)
  std::optional<RebuildRequest> rebuild_request;  // a large world to build beside the window
  void request(Action a) { pending.push_back(a); }
};

// Builds the state around a scene already validated.
void init_state(SandboxState& state, SceneSpec spec, const std::string& backend,
                const std::string& source);
// The same around a Simulation built already (by a WorldBuilder: world_builder.hpp).
void init_state(SandboxState& state, std::unique_ptr<Simulation> sim, const std::string& source);
// A requested rebuild is there: it replaces the running world. Or it failed: the running world
// stays and the status line (a scene's load error) says why.
void finish_rebuild(SandboxState& state, std::unique_ptr<Simulation> sim, const RebuildRequest& request);
void fail_rebuild(SandboxState& state, const RebuildRequest& request, const std::string& why);
// A requested hot swap is done (the Simulation runs on request.backend now).
void finish_swap(SandboxState& state, const RebuildRequest& request);
void perform(SandboxState& state, Action action);
void perform_pending(SandboxState& state);
// After a slider moved: hands tunables.scene to the simulation (no rebuild).
void apply_tunables(SandboxState& state);
// "Load scene...": a registered name or a .toml file. On failure the running scene is kept and
// the error goes to load_error; returns whether it loaded.
bool load_scene_into(SandboxState& state, const std::string& name_or_path);
// Carries the running flight over to another backend (a hot swap): at once, or for a large world
// (builds_beside) asked of the app as a RebuildRequest with swap set. A diverged world is refused
// with a status line.
void switch_backend(SandboxState& state, const std::string& name);

}  // namespace lahaut::sandbox
