// The Controls section: balloons, pause / step / reset, backend, motor, screenshot. Every
// button names its key; the keys themselves are bound in key_bindings.cpp.
#include <imgui.h>

#include <cstdio>

#include "physics/backend.hpp"
#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

namespace {

bool half_button(const char* label) {
  const float w = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
  return ImGui::Button(label, {w, 0.0f});
}

bool third_button(const char* label) {
  const float w = (ImGui::GetContentRegionAvail().x - 2.0f * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  return ImGui::Button(label, {w, 0.0f});
}

// An arrow button held like an arrow key: a press (and the repeats while held) is one key event.
void motor_button(SandboxState& s, const char* id, ImGuiDir dir, Arrow arrow) {
  ImGui::PushButtonRepeat(true);
  if (ImGui::ArrowButton(id, dir)) s.thrust.press(arrow, s.tunables.scene.thrust);
  ImGui::PopButtonRepeat();
  if (ImGui::IsItemDeactivated()) s.thrust.release(arrow);
}

}  // namespace

void draw_controls(SandboxState& s) {
  const StepStats st = s.sim->stats();
  ImGui::Text("Balloons: %d attached, %d free", st.balloons_attached, st.balloons_free);
  if (half_button("Add 1  [A]")) s.request(Action::kAddBalloon);
  item_tooltip("Spawn one balloon at the chimney, tethered (A)");
  ImGui::SameLine();
  if (half_button("Release 1  [R]")) s.request(Action::kReleaseBalloon);
  item_tooltip("Cut the string of the most recently attached balloon (R)");
  if (half_button("Add 10  [Shift+A]")) s.request(Action::kAddTen);
  item_tooltip("Spawn ten balloons at the chimney (Shift+A)");
  ImGui::SameLine();
  if (half_button("Release 10  [Shift+R]")) s.request(Action::kReleaseTen);
  item_tooltip("Release ten balloons (Shift+R)");

  if (third_button(s.paused ? "Run [Space]" : "Pause [Space]")) s.request(Action::kTogglePause);
  item_tooltip("Pause or resume the simulation (Space)");
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.paused);
  if (third_button("Step [N]")) s.request(Action::kStepOnce);
  item_tooltip("Advance one fixed step of the scene's dt while paused (N)");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (third_button("Reset [Bksp]")) s.request(Action::kReset);
  item_tooltip("Rebuild the scene from its start, keeping the slider values (Backspace)");

  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Backend");
  for (const std::string& name : backend_names()) {
    ImGui::SameLine();
    if (ImGui::RadioButton(name.c_str(), s.sim->backend_name() == name)) switch_backend(s, name);
  }
  ImGui::SameLine();
  ImGui::TextDisabled("[Tab]");
  item_tooltip("Run the same scene on the other solver (Tab): it is rebuilt from its start");

  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Motor");
  ImGui::SameLine();
  motor_button(s, "##left", ImGuiDir_Left, Arrow::kLeft);
  item_tooltip("Thrust -x while held (Left arrow)");
  ImGui::SameLine();
  motor_button(s, "##right", ImGuiDir_Right, Arrow::kRight);
  item_tooltip("Thrust +x while held (Right arrow)");
  ImGui::SameLine();
  motor_button(s, "##up", ImGuiDir_Up, Arrow::kUp);
  item_tooltip("Thrust -z while held (Up arrow)");
  ImGui::SameLine();
  motor_button(s, "##down", ImGuiDir_Down, Arrow::kDown);
  item_tooltip("Thrust +z while held (Down arrow)");
  ImGui::SameLine();
  const Vec3 t = s.sim->controls().thrust;
  if (t.x != 0.0 || t.z != 0.0)
    ImGui::TextColored({1.0f, 0.7f, 0.25f, 1.0f}, "x %+.1f z %+.1f", t.x, t.z);
  else
    ImGui::TextDisabled("off");

  if (ImGui::Button("Screenshot [F12]", {-1.0f, 0.0f})) s.request(Action::kScreenshot);
  item_tooltip("Save the window to lahaut_YYYYmmdd_HHMMSS.png in the current directory (F12)");
}

}  // namespace lahaut::sandbox
