// The status bar along the bottom (scene, backend, time, state, the last message: a saved
// screenshot, a load error), and the progress line in its place while the world is built.
#include <imgui.h>

#include <string>

#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

void draw_status_bar(SandboxState& s, const Layout& l) {
  ImGui::SetNextWindowPos({0.0f, l.height - l.status_height}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({l.width, l.status_height}, ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8.0f, 3.0f});
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  const ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
      ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##status", nullptr, flags)) {
    const Simulation& sim = *s.sim;
    const char* state = sim.diverged() ? "DIVERGED" : s.paused ? "paused" : "running";
    const ImVec4 colour = sim.diverged() ? ImVec4{1.0f, 0.4f, 0.35f, 1.0f}
                          : s.paused     ? ImVec4{1.0f, 0.8f, 0.3f, 1.0f}
                                         : ImVec4{0.55f, 0.9f, 0.55f, 1.0f};
    ImGui::AlignTextToFramePadding();
    ImGui::Text("%s on %s  |  t = %.2f s  |", sim.spec().name.c_str(), sim.backend_name().c_str(),
                sim.time());
    ImGui::SameLine();
    ImGui::TextColored(colour, "%s", state);
    if (s.tunables.time_scale != 1.0) {
      ImGui::SameLine();
      ImGui::Text("x%.2f", s.tunables.time_scale);
    }
    if (!s.status.empty()) {
      ImGui::SameLine();
      ImGui::TextUnformatted("|");
      ImGui::SameLine();
      ImGui::TextUnformatted(s.status.c_str());
    }
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
}

void draw_progress_line(const std::string& line) {
  // Where the status bar will be, and in its style: the world is not built yet, so this is all
  // there is to draw.
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float height = ImGui::GetFrameHeight() + 6.0f;
  ImGui::SetNextWindowPos({vp->Pos.x, vp->Pos.y + vp->Size.y - height}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({vp->Size.x, height}, ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8.0f, 3.0f});
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoInputs;
  if (ImGui::Begin("##building", nullptr, flags)) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(line.c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
}

}  // namespace lahaut::sandbox
