// The Stats corner: frame rate, physics cost, balloons, the house's altitude and speed, the
// worst string stretch and balloon penetration, each with a plot of the last ~10 s. Two
// columns, small plots: it overlays the scene and should hide little of it.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

namespace {

constexpr float kPlotHeight = 22.0f;

void plot(const Series& series, const char* id, float floor_max, ImVec4 colour) {
  const float hi = std::max(series.max() * 1.1f, floor_max);
  const float lo = std::min(0.0f, series.min());
  ImGui::PushStyleColor(ImGuiCol_PlotLines, colour);
  ImGui::PlotLines(id, series.data(), series.plot_count(), series.plot_offset(), nullptr, lo, hi,
                   {ImGui::GetContentRegionAvail().x, kPlotHeight});
  ImGui::PopStyleColor();
}

// One cell: a line of text, its tooltip, the plot under it.
template <class... Args>
void cell(const Series& series, const char* id, float floor_max, ImVec4 colour, const char* tip,
          const char* fmt, Args... args) {
  ImGui::TableNextColumn();
  ImGui::Text(fmt, args...);
  item_tooltip(tip);
  plot(series, id, floor_max, colour);
}

}  // namespace

void draw_stats(SandboxState& s) {
  using H = StatsHistory;
  const auto& h = s.history.series;
  const StepStats st = s.sim->stats();
  const WorldSnapshot& w = s.sim->snapshot();
  const glm::vec3 v = w.house_velocity;
  const float speed = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  const ImVec4 green{0.45f, 0.85f, 0.45f, 1.0f}, amber{1.0f, 0.75f, 0.3f, 1.0f},
      blue{0.45f, 0.7f, 1.0f, 1.0f}, red{1.0f, 0.45f, 0.4f, 1.0f};

  if (!ImGui::BeginTable("##stats", 2, ImGuiTableFlags_SizingStretchSame)) return;
  cell(h[H::kFps], "##fps", 30.0f, green, "Frames drawn per wall second", "%.0f fps", s.fps);
  cell(h[H::kStepMs], "##ms", 0.5f, amber,
       "Wall time of one physics step (mean over the last frame's steps)", "%.2f ms/step",
       s.physics_ms);
  cell(h[H::kAttached], "##att", 1.0f, blue,
       "Balloons tethered to the house, and released ones still flying", "%d on, %d free",
       st.balloons_attached, st.balloons_free);
  cell(h[H::kAltitude], "##alt", 1.0f, blue, "Height of the house's base", "altitude %.2f",
       w.house_position.y);
  cell(h[H::kSpeed], "##speed", 0.5f, blue, "Speed of the house", "speed %.2f", speed);
  cell(h[H::kStretch], "##str", 1.0f, red,
       "Worst attached string: |knot - anchor| / length - 1, in %", "stretch %.2f%%",
       100.0 * st.max_string_stretch);
  cell(h[H::kPenetration], "##pen", 0.01f, red,
       "Deepest balloon-balloon overlap after the last step (scene units)", "overlap %.3f",
       st.max_penetration);
  ImGui::TableNextColumn();
  ImGui::TextDisabled("t %.2f s", s.sim->time());
  ImGui::TextDisabled("%d step%s/frame", s.steps_last_frame, s.steps_last_frame == 1 ? "" : "s");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Fixed steps of %.4g s taken this frame; plots cover the last %.0f s",
                      s.sim->spec().dt, StatsHistory::kSamples * StatsHistory::kPeriod);
  ImGui::EndTable();
}

}  // namespace lahaut::sandbox
