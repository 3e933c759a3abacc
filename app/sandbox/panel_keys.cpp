// The Keys section: the bindings table and the held keys and mouse, for reference.
#include <imgui.h>

#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

void draw_key_help() {
  if (!ImGui::BeginTable("##keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit))
    return;
  const auto row = [](const char* keys, const char* what) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(keys);
    ImGui::TableNextColumn();
    ImGui::TextWrapped("%s", what);
  };
  for (const KeyBinding& b : key_bindings()) row(b.keys, b.what);
  for (const HelpRow& h : extra_help_rows()) row(h.keys, h.what);
  ImGui::EndTable();
}

}  // namespace lahaut::sandbox
