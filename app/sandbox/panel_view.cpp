// The View section: show / hide each part of the scene, the backend comparison (off, split,
// ghost: compare_view.hpp), and the camera's follow mode.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

void draw_view_toggles(SandboxState& s) {
  ViewToggles& v = s.view;
  if (ImGui::BeginTable("##view", 3)) {
    ImGui::TableNextColumn();
    ImGui::Checkbox("house", &v.house);
    item_tooltip("Draw the house and its shadow (it flies either way; the curtains and pipes have their own)");
    ImGui::TableNextColumn();
    ImGui::Checkbox("balloons", &v.balloons);
    item_tooltip("Draw the balloons (they are simulated either way)");
    ImGui::TableNextColumn();
    ImGui::Checkbox("strings", &v.strings);
    item_tooltip("Draw the strings");
    ImGui::TableNextColumn();
    ImGui::Checkbox("curtains", &v.curtains);
    item_tooltip("Draw the curtains");
    ImGui::TableNextColumn();
    ImGui::Checkbox("ground", &v.ground);
    item_tooltip("Draw the lawn");
    ImGui::TableNextColumn();
    ImGui::Checkbox("sky", &v.sky);
    item_tooltip("Draw the sky box (off: the plain fog colour behind the scene)");
    ImGui::TableNextColumn();
    if (ImGui::Checkbox("shadows", &v.shadows)) s.shadows_changed = true;
    item_tooltip("Sun shadows of the house and the canopy (rebuilds the renderer)");
    ImGui::TableNextColumn();
    ImGui::Checkbox("birds", &v.birds);
    item_tooltip("Draw the flock (it flies either way)");
    ImGui::TableNextColumn();
    ImGui::Checkbox("pipes", &v.pipes);
    item_tooltip("Draw the two exhaust pipes at the back of the house");
    ImGui::TableNextColumn();
    ImGui::Checkbox("smoke", &v.smoke);
    item_tooltip("Draw the idle smoke puffs");
    ImGui::TableNextColumn();
    ImGui::Checkbox("flames", &v.flames);
    item_tooltip("Draw the boost flames (arrow keys fire the motor)");
    ImGui::EndTable();
  }
  int percent = static_cast<int>(std::lround(100.0f * s.render_scale));
  ImGui::SetNextItemWidth(140.0f);
  if (ImGui::SliderInt("resolution", &percent, 25, 100, "%d%%")) {
    s.render_scale = std::clamp(percent, 25, 100) / 100.0f;
    s.auto_resolution = false;  // a scale set by hand stays
  }
  item_tooltip("Draw the scene at this share of the viewport's pixels, stretched over it (--render-scale):\n"
               "a software renderer's cost is mostly per pixel. Big scenes start at 50%");
  ImGui::SameLine();
  ImGui::Checkbox("auto", &s.auto_resolution);
  item_tooltip("Follow the frame rate: lower the resolution (to 50%) while frames take over 1/15 s,\n"
               "raise it again when they are quick");
  ImGui::Checkbox("cull hidden balloons", &v.cull_hidden);
  item_tooltip("Leave out of the drawing the balloons and string segments that other balloons hide\n"
               "(from the camera, and from the sun for the shadow map): the same picture, faster.\n"
               "The Stats panel shows how many; switch off to see what it saves");
  // The comparison: the other backend runs the same scene with the same controls.
  int mode = static_cast<int>(s.compare.mode);
  ImGui::TextUnformatted("compare backends");
  item_tooltip("Run the other backend beside this one, stepped in lockstep with the same controls "
               "(--compare split|ghost); the Stats panel shows both");
  ImGui::SameLine();
  ImGui::RadioButton("off", &mode, static_cast<int>(CompareMode::kOff));
  ImGui::SameLine();
  ImGui::RadioButton("split", &mode, static_cast<int>(CompareMode::kSplit));
  item_tooltip("Split screen: custom left, bullet right, one camera");
  ImGui::SameLine();
  ImGui::RadioButton("ghost", &mode, static_cast<int>(CompareMode::kGhost));
  item_tooltip("The other backend's balloons and strings drawn translucent over this one");
  if (mode != static_cast<int>(s.compare.mode)) {
    s.compare.mode = static_cast<CompareMode>(mode);
    s.frame_requested = true;  // the split view frames for half the width
    s.status = std::string("compare: ") + compare_mode_name(s.compare.mode) +
               (s.compare.mode == CompareMode::kOff ? "" : " (the other backend starts from the scene's start)");
  }
  if (ImGui::Checkbox("follow the house [F]", &s.follow))
    s.status = s.follow ? "camera follows the house" : "camera stays put";
  item_tooltip("Keep the camera's orbit target on the house and its canopy (F)");
  ImGui::SameLine();
  if (ImGui::Button("Frame [C]", {-1.0f, 0.0f})) s.request(Action::kFrameCamera);
  item_tooltip("Back to the default three-quarter view of the house and the canopy (C)");
}

}  // namespace lahaut::sandbox
