// The Checkpoint section: save the whole simulation (world and parameters) and go back to it
// later. On Bullet going back rebuilds the scene and replays its steps (docs/robustness.md), so
// it takes about as long as those steps took.
#include <imgui.h>

#include <cstdio>

#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

void draw_checkpoint_panel(SandboxState& s) {
  const float w = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
  if (ImGui::Button("Save checkpoint", {w, 0.0f})) {
    s.checkpoint = take_checkpoint(s);
    char buf[64];
    std::snprintf(buf, sizeof buf, "checkpoint saved at t = %.2f s", s.checkpoint.time);
    s.status = buf;
  }
  item_tooltip("Keep the world and the parameters as they are now");
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.checkpoint.valid());
  if (ImGui::Button("Restore", {w, 0.0f})) restore_checkpoint(s, s.checkpoint);
  ImGui::EndDisabled();
  item_tooltip("Go back to the saved world and parameters");
  if (s.checkpoint.valid())
    ImGui::TextDisabled("saved: t = %.2f s, %zu KiB", s.checkpoint.time, s.checkpoint.state.size() / 1024);
  else
    ImGui::TextDisabled("no checkpoint saved");
}

}  // namespace lahaut::sandbox
