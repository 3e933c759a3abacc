// The Export section: bakes the running scene's flight into a glTF 2.0 file as `lahaut export`
// does (docs/export.md), from the scene's start or from the checkpoint saved by hand, on a thread
// of its own (export_job.hpp) while the sandbox goes on; a progress bar while it records.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

void poll_export(SandboxState& s) {
  std::string message;
  if (s.export_job->poll(message)) s.status = message;
}

void draw_export_panel(SandboxState& s) {
  ExportSettings& e = s.export_settings;
  ImGuiInputTextFlags none = 0;
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputTextWithHint("##export_path", "FILE.glb or FILE.gltf", &e.path, none);
  item_tooltip("Where the glTF file goes: .glb (binary) or .gltf (JSON, everything embedded)");
  float seconds = static_cast<float>(e.seconds), fps = static_cast<float>(e.fps);
  ImGui::SetNextItemWidth(-90.0f);
  if (ImGui::DragFloat("length (s)", &seconds, 0.1f, 0.1f, 600.0f, "%.1f")) e.seconds = seconds;
  ImGui::SetNextItemWidth(-90.0f);
  if (ImGui::DragFloat("fps", &fps, 0.5f, 1.0f, 240.0f, "%.0f")) e.fps = fps;
  ImGui::BeginDisabled(!s.checkpoint.valid());
  ImGui::Checkbox("from the checkpoint", &e.from_checkpoint);
  ImGui::EndDisabled();
  item_tooltip("Start the flight at the checkpoint saved in the Checkpoint section, not at the scene's start");
  ImGui::Checkbox("scripted flight", &e.script);
  item_tooltip("compare's flight: lift-off, a boost from 1/3, a third of the balloons released at 2/3");
  bool strings = e.strings != 0;
  if (ImGui::Checkbox("strings", &strings)) e.strings = strings ? -1 : 0;
  if (s.export_job->running()) {
    ImGui::ProgressBar(static_cast<float>(s.export_job->progress()), {-60.0f, 0.0f});
    ImGui::SameLine();
    if (ImGui::Button("Cancel", {-1.0f, 0.0f})) s.export_job->cancel();
    return;
  }
  if (ImGui::Button("Export glTF", {-1.0f, 0.0f})) {
    const bool checkpoint = e.from_checkpoint && s.checkpoint.valid();
    const std::string why = s.export_job->start(s.sim->spec(), s.sim->backend_name(),
                                                checkpoint ? s.checkpoint.state : std::vector<uint8_t>{}, e);
    s.status = why.empty() ? "exporting " + e.path + "..." : "export not started: " + why;
  }
  item_tooltip("Fly the scene (its live parameters) again on its own, and write the file; the sandbox runs on");
}

}  // namespace lahaut::sandbox
