// The parameter panels (House, Balloons, Strings, Air, Curtains, Thrust, Flock, Exhaust, Time),
// drawn from param_table's rows (the scene key table's slider hints): one slider (a checkbox for
// a boolean) per row, its tooltip, and a reset to the scene as loaded per panel. A change goes
// to the simulation at once through set_param (param_edit.hpp: a typed value that is not finite
// is refused, one out of range clamped, and the reason shown in red above the panels); no
// rebuild, the bird count re-spawns the flock.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "sandbox/panels.hpp"
#include "sandbox/param_edit.hpp"

namespace lahaut::sandbox {

namespace {

// A slider edits a copy; set_param checks it (a typed nan, inf or absurd value never reaches
// the simulation) and hands it on.
void slider(const ParamRow& r, SandboxState& s) {
  double v = r.get(s.tunables);
  const double def = r.get(s.defaults);
  const double lo = slider_low(r, s.defaults), hi = slider_high(r, s.defaults);
  ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp;
  if (r.logarithmic) flags |= ImGuiSliderFlags_Logarithmic;
  const char* inert = inert_reason(r, s.tunables.scene);
  ImGui::BeginDisabled(inert != nullptr);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.62f);
  bool changed = false;
  switch (r.widget) {
    case Widget::Checkbox: {
      bool on = v != 0.0;
      changed = ImGui::Checkbox(r.label.c_str(), &on);
      v = on ? 1.0 : 0.0;
      break;
    }
    case Widget::IntSlider: {
      int n = static_cast<int>(v);
      changed = ImGui::SliderInt(r.label.c_str(), &n, static_cast<int>(lo), static_cast<int>(hi),
                                 "%d", flags);
      v = n;
      break;
    }
    case Widget::Slider:
      changed = ImGui::SliderScalar(r.label.c_str(), ImGuiDataType_Double, &v, &lo, &hi, r.format,
                                    flags);
      break;
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    const std::string where =
        r.key ? "scene key " + r.key_name() : std::string("sandbox setting");
    ImGui::SetTooltip("%s\n\n%s, scene value %g. Ctrl+click to type a value.%s%s", r.tooltip,
                      where.c_str(), def, inert ? "\n\n" : "", inert ? inert : "");
  }
  if (changed) set_param(s, r, v);
}

}  // namespace

void draw_param_panels(SandboxState& s) {
  bool changed = false;
  if (!s.param_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1.0f, 0.45f, 0.4f, 1.0f});
    ImGui::TextWrapped("%s", s.param_error.c_str());
    ImGui::PopStyleColor();
  }
  for (std::string_view panel : param_panels()) {
    const std::string name(panel);
    const bool modified = panel_changed(panel, s.tunables, s.defaults);
    // "###" keeps the header's id when its label gains the "modified" mark.
    const std::string header = name + (modified ? "  *###" : "###") + name;
    if (!ImGui::CollapsingHeader(header.c_str())) continue;
    ImGui::PushID(name.c_str());
    for (const ParamRow& r : param_rows())
      if (r.panel == panel) slider(r, s);
    ImGui::BeginDisabled(!modified);
    if (ImGui::Button("reset to scene values")) {
      reset_panel(panel, s.tunables, s.defaults);
      changed = true;
    }
    ImGui::EndDisabled();
    item_tooltip("Put this panel's sliders back to the scene as it was loaded");
    ImGui::PopID();
  }
  if (changed) apply_tunables(s);
}

}  // namespace lahaut::sandbox
