// Placement of the sandbox's windows: the side window, the stats corner, the status bar, the
// divergence dialog.
#include <imgui.h>

#include <algorithm>

#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

Layout compute_layout(float w, float h, bool show_panels) {
  Layout l;
  l.width = w;
  l.height = h;
  l.status_height = ImGui::GetFrameHeight() + 6.0f;
  l.side_width = show_panels ? std::clamp(w * 0.28f, 250.0f, 360.0f) : 0.0f;
  if (show_panels && w < 700.0f) l.side_width = std::max(0.0f, w * 0.4f);
  return l;
}

void item_tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

void draw_panels(SandboxState& s, const Layout& l) {
  poll_export(s);
  if (l.side_width > 0.0f) {
    ImGui::SetNextWindowPos({0.0f, 0.0f}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({l.side_width, l.height - l.status_height}, ImGuiCond_Always);
    const ImGuiWindowFlags side = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                  ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
    if (ImGui::Begin("Lahaut sandbox", nullptr, side)) {
      if (ImGui::CollapsingHeader("Controls", ImGuiTreeNodeFlags_DefaultOpen)) draw_controls(s);
      if (ImGui::CollapsingHeader("Checkpoint")) draw_checkpoint_panel(s);
      if (ImGui::CollapsingHeader("Export")) draw_export_panel(s);
      if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) draw_view_toggles(s);
      if (ImGui::CollapsingHeader("Scene"))
        draw_scene_loader(s);
      else if (!s.load_error.empty())
        ImGui::TextColored({1.0f, 0.45f, 0.4f, 1.0f}, "scene error (open Scene)");
      ImGui::Spacing();
      ImGui::TextDisabled("Parameters");
      draw_param_panels(s);
      ImGui::Spacing();
      if (ImGui::CollapsingHeader("Keys")) draw_key_help();
    }
    ImGui::End();

    // Bottom right, over the lawn: the default view puts the canopy in the top half.
    const float stats_width = std::min(250.0f, std::max(200.0f, (l.width - l.side_width) * 0.27f));
    ImGui::SetNextWindowPos({l.width - 8.0f, l.height - l.status_height - 8.0f}, ImGuiCond_Always,
                            {1.0f, 1.0f});
    ImGui::SetNextWindowSize({stats_width, 0.0f}, ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.62f);
    const ImGuiWindowFlags corner = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                    ImGuiWindowFlags_NoSavedSettings |
                                    ImGuiWindowFlags_NoFocusOnAppearing;
    if (ImGui::Begin("Stats", nullptr, corner)) draw_stats(s);
    ImGui::End();
  }
  draw_status_bar(s, l);
  draw_divergence_dialog(s);
  // A drag (or a typed value) ends when nothing is held: the next change is a new one.
  if (!ImGui::IsAnyItemActive()) s.editing = false;
}

}  // namespace lahaut::sandbox
