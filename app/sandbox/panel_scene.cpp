// The Scene section: what runs, "Load scene..." (a name or a .toml file) and the named scenes.
// A scene that does not load leaves the running one alone and shows the SceneError here.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "physics/scenes/scene_registry.hpp"
#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

void draw_scene_loader(SandboxState& s) {
  const SceneSpec& spec = s.sim->spec();
  ImGui::TextWrapped("%s: %s", spec.name.c_str(),
                     spec.description.empty() ? "(no description)" : spec.description.c_str());
  ImGui::TextDisabled("dt %.4g s, %d substeps, seed %llu", spec.dt, spec.substeps,
                      static_cast<unsigned long long>(spec.seed));

  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 60.0f);
  const bool enter = ImGui::InputTextWithHint("##scene", "name or file.toml", &s.load_text,
                                              ImGuiInputTextFlags_EnterReturnsTrue);
  item_tooltip("A named scene (up, seed, balloon, curtain, ...) or a path to a .toml scene file");
  ImGui::SameLine();
  // Loaded before the next step, not now: the panels below still read the running scene.
  if (ImGui::Button("Load", {-1.0f, 0.0f}) || enter) {
    if (s.load_text.empty())
      s.load_error = "give a scene name (up, seed, ...) or a .toml file";
    else
      s.load_requested = s.load_text;
  }
  item_tooltip("Load it; if it is bad, the running scene goes on and the error shows below");

  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::BeginCombo("##named", "named scenes...")) {
    for (const SceneEntry& e : scene_registry()) {
      if (ImGui::Selectable(e.name.c_str(), e.name == spec.name)) {
        s.load_text = e.name;
        s.load_requested = e.name;
      }
      item_tooltip(e.description.c_str());
    }
    ImGui::EndCombo();
  }
  if (!s.load_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1.0f, 0.45f, 0.4f, 1.0f});
    ImGui::TextWrapped("%s", s.load_error.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace lahaut::sandbox
