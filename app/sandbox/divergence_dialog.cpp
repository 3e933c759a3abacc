// The dialog a divergence opens (the simulation is paused): which part diverged and at what
// parameters, and the ways back: undo the last parameter change (its parameters and the state
// from just before it), reset the scene, or stay paused to look.
#include <imgui.h>

#include <cstdio>

#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

void draw_divergence_dialog(SandboxState& s) {
  if (s.divergence_popup) {
    ImGui::OpenPopup("The simulation diverged");
    s.divergence_popup = false;
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({display.x * 0.5f, display.y * 0.5f}, ImGuiCond_Appearing, {0.5f, 0.5f});
  if (!ImGui::BeginPopupModal("The simulation diverged", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
    return;
  const StepStats st = s.sim->stats();
  ImGui::TextUnformatted("The backend stopped: its state is no longer finite or sane.");
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
  ImGui::TextColored({1.0f, 0.5f, 0.4f, 1.0f}, "%s",
                     st.divergence.empty() ? "(no detail)" : st.divergence.c_str());
  ImGui::PopTextWrapPos();
  ImGui::TextDisabled("Try a smaller dt, softer springs, or fewer balloons.");
  const bool can_undo = s.before_change.valid();
  ImGui::BeginDisabled(!can_undo);
  if (ImGui::Button("Undo last change", {160.0f, 0.0f}) && restore_checkpoint(s, s.before_change))
    ImGui::CloseCurrentPopup();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    char tip[128];
    if (can_undo)
      std::snprintf(tip, sizeof tip, "The parameters before the last change, and the world at t = %.2f s",
                    s.before_change.time);
    else
      std::snprintf(tip, sizeof tip, "No parameter was changed since the scene was built");
    ImGui::SetTooltip("%s", tip);
  }
  ImGui::SameLine();
  if (ImGui::Button("Reset the scene", {140.0f, 0.0f})) {
    s.request(Action::kReset);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Stay paused", {110.0f, 0.0f})) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace lahaut::sandbox
