// The interactive sandbox: a GLFW window with the scene drawn by SceneRenderer, Dear ImGui
// panels, an orbit camera and a fixed-step simulation decoupled from the frame rate.
#pragma once

#include <string>

#include "physics/backend.hpp"
#include "physics/scene_spec.hpp"
#include "sandbox/compare_view.hpp"

namespace lahaut::sandbox {

struct SandboxOptions {
  SceneSpec spec;            // validated
  std::string scene_source;  // what --scene said, shown in the Scene panel
  std::string backend = backend_names().front();  // the registry's first: custom
  int width = 1280, height = 720;
  // Quit once this many simulated seconds have run (< 0: never). While paused (Space, or a
  // divergence), wall seconds count instead, so an automated run always ends.
  double quit_after = -1.0;
  std::string screenshot_on_exit;  // PNG of the last frame, panels included
  // RunSummary JSON (the keys of `lahaut step --json`) plus "sandbox": the run's frames (fps,
  // frame and draw ms, steps per frame, simulated seconds per wall second).
  std::string stats_on_exit;
  int samples = 4;                 // MSAA of the window (none if the display has no such visual)
  int fps_cap = 120;               // 0: none (vsync still applies)
  float render_scale = 1.0f;       // SandboxState::render_scale at the start
  bool auto_resolution = true;     // SandboxState::auto_resolution at the start
  int shadow_map_size = 2048;      // texels a side (RendererOptions::shadow_map_size)
  bool vsync = true;
  std::string house_mesh, balloon_mesh;  // user meshes for the renderer (empty: the generated ones)
  std::string bird_up_mesh, bird_down_mesh;
  CompareMode compare = CompareMode::kOff;  // both backends side by side or one over the other
};

// Runs until the window closes or quit_after is reached. Returns 0, or 3 (kDiverged) when the
// simulation had diverged at exit. Throws render::RenderError when no window can be opened and
// std::runtime_error when an exit file cannot be written.
int run_sandbox(const SandboxOptions& options);

}  // namespace lahaut::sandbox
