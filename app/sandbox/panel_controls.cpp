// The Controls section: balloons, pause / step / reset, backend, motor, screenshot. Every
// button names its key (when it fits); the keys themselves are bound in key_bindings.cpp.
#include <imgui.h>

#include <string>

#include "physics/backend.hpp"
#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

namespace {

// One of `per_row` equal buttons across the section: "label [key]", or "label" if that does not
// fit.
bool key_button(const char* label, const char* key, int per_row, const char* tip) {
  const float gap = ImGui::GetStyle().ItemSpacing.x;
  const float row = ImGui::GetWindowContentRegionMax().x - ImGui::GetWindowContentRegionMin().x;
  const float w = (row - (per_row - 1) * gap) / per_row;
  std::string text = std::string(label) + " [" + key + "]";
  if (ImGui::CalcTextSize(text.c_str()).x + 2.0f * ImGui::GetStyle().FramePadding.x > w)
    text = label;
  text += "###";
  text += label;
  const bool pressed = ImGui::Button(text.c_str(), {w, 0.0f});
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("%s (%s)", tip, key);
  return pressed;
}

// An arrow button held like an arrow key: a press (and the repeats while held) is one key event.
void motor_button(SandboxState& s, const char* id, ImGuiDir dir, Arrow arrow, const char* tip) {
  ImGui::PushButtonRepeat(true);
  if (ImGui::ArrowButton(id, dir)) s.thrust.press(arrow, s.tunables.scene.thrust);
  ImGui::PopButtonRepeat();
  if (ImGui::IsItemDeactivated()) s.thrust.release(arrow);
  item_tooltip(tip);
}

}  // namespace

void draw_controls(SandboxState& s) {
  const StepStats st = s.sim->stats();
  ImGui::Text("Balloons: %d attached, %d free", st.balloons_attached, st.balloons_free);
  if (key_button("Add 1", "A", 2, "Spawn one balloon at the chimney, tethered"))
    s.request(Action::kAddBalloon);
  ImGui::SameLine();
  if (key_button("Release 1", "R", 2, "Cut the string of the most recently attached balloon"))
    s.request(Action::kReleaseBalloon);
  if (key_button("Add 10", "Shift+A", 2, "Spawn ten balloons at the chimney"))
    s.request(Action::kAddTen);
  ImGui::SameLine();
  if (key_button("Release 10", "Shift+R", 2, "Release ten balloons"))
    s.request(Action::kReleaseTen);

  if (key_button(s.paused ? "Run" : "Pause", "Space", 3, "Pause or resume the simulation"))
    s.request(Action::kTogglePause);
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.paused);
  if (key_button("Step", "N", 3, "Advance one fixed step of the scene's dt while paused"))
    s.request(Action::kStepOnce);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (key_button("Reset", "Bksp", 3, "Rebuild the scene from its start, keeping the slider values"))
    s.request(Action::kReset);

  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Backend");
  for (const std::string& name : backend_names()) {
    ImGui::SameLine();
    if (ImGui::RadioButton(name.c_str(), s.sim->backend_name() == name)) switch_backend(s, name);
    item_tooltip("Carry the flight over to this solver where it is (Tab switches); Reset starts it again");
  }
  ImGui::SameLine();
  ImGui::TextDisabled("[Tab]");

  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Motor");
  ImGui::SameLine();
  motor_button(s, "##left", ImGuiDir_Left, Arrow::kLeft, "Thrust -x while held (Left arrow)");
  ImGui::SameLine();
  motor_button(s, "##right", ImGuiDir_Right, Arrow::kRight, "Thrust +x while held (Right arrow)");
  ImGui::SameLine();
  motor_button(s, "##up", ImGuiDir_Up, Arrow::kUp, "Thrust -z while held (Up arrow)");
  ImGui::SameLine();
  motor_button(s, "##down", ImGuiDir_Down, Arrow::kDown, "Thrust +z while held (Down arrow)");
  ImGui::SameLine();
  const Vec3 t = s.sim->controls().thrust;
  if (t.x != 0.0 || t.z != 0.0)
    ImGui::TextColored({1.0f, 0.7f, 0.25f, 1.0f}, "x %+.1f  z %+.1f", t.x, t.z);
  else
    ImGui::TextDisabled("off (arrow keys)");

  if (key_button("Screenshot", "F12", 1,
                 "Save the window to lahaut_YYYYmmdd_HHMMSS.png in the current directory"))
    s.request(Action::kScreenshot);
}

}  // namespace lahaut::sandbox
