// The sandbox's ImGui panels. A side window on the left holds the collapsing sections
// (controls, scene, view, one per part of the scene, keys); the stats sit in the bottom-right
// corner; a status bar runs along the bottom. Each draw_* is one file's job.
#pragma once

#include "sandbox/sandbox_state.hpp"

namespace lahaut::sandbox {

// Where the panels go, in window pixels (ImGui's coordinates).
struct Layout {
  float width = 1280.0f, height = 720.0f;  // the window
  float side_width = 0.0f;                 // 0 when the panels are hidden
  float status_height = 0.0f;
};
Layout compute_layout(float window_width, float window_height, bool show_panels);

void draw_panels(SandboxState& state, const Layout& layout);  // all of the below, placed

void draw_controls(SandboxState& state);  // balloons, pause/step/reset, backend, motor, screenshot
void draw_scene_loader(SandboxState& state);  // "Load scene..." field and the named scenes
void draw_view_toggles(SandboxState& state);  // show/hide per part, camera follow
void draw_param_panels(SandboxState& state);  // House, ..., Flock, Exhaust, Time: from param_table
void draw_key_help();
void draw_stats(SandboxState& state);  // numbers and plots of the last ~10 s
void draw_status_bar(SandboxState& state, const Layout& layout);
// The line shown along the bottom while the world is being built (world_builder.hpp).
void draw_progress_line(const std::string& line);
void draw_divergence_dialog(SandboxState& state);  // what diverged; reset or undo the change
void draw_checkpoint_panel(SandboxState& state);   // save / restore a checkpoint
void draw_export_panel(SandboxState& state);       // a glTF export of the run, with a progress bar
void poll_export(SandboxState& state);             // a finished export's message to the status line

// The tooltip of the last item (ImGui 1.86 has no SetItemTooltip).
void item_tooltip(const char* text);

}  // namespace lahaut::sandbox
