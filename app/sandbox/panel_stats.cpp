// The Stats corner: frame rate, physics cost, balloons, the house's altitude and speed, the
// worst string stretch and balloon penetration, each with a plot of the last ~10 s.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "sandbox/panels.hpp"

namespace lahaut::sandbox {

namespace {

void plot(const Series& series, const char* id, float floor_max) {
  const float hi = std::max(series.max() * 1.1f, floor_max);
  const float lo = std::min(0.0f, series.min());
  ImGui::PlotLines(id, series.data(), series.plot_count(), series.plot_offset(), nullptr, lo, hi,
                   {ImGui::GetContentRegionAvail().x, 26.0f});
}

}  // namespace

void draw_stats(SandboxState& s) {
  using H = StatsHistory;
  const auto& h = s.history.series;
  const StepStats st = s.sim->stats();
  const WorldSnapshot& w = s.sim->snapshot();

  ImGui::Text("%.0f fps", s.fps);
  ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::Text("%.2f ms/step", s.physics_ms);
  item_tooltip("Wall time of one physics step (mean over this frame's steps)");
  ImGui::TextDisabled("%d step%s this frame, t = %.2f s", s.steps_last_frame, s.steps_last_frame == 1 ? "" : "s",
                      s.sim->time());
  plot(h[H::kFps], "##fps", 30.0f);
  plot(h[H::kStepMs], "##ms", 1.0f);

  ImGui::Separator();
  ImGui::Text("balloons %d attached, %d free", st.balloons_attached, st.balloons_free);
  plot(h[H::kAttached], "##attached", 1.0f);

  ImGui::Separator();
  ImGui::Text("altitude %.2f", w.house_position.y);
  ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
  const glm::vec3 v = w.house_velocity;
  ImGui::Text("speed %.2f", std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z));
  plot(h[H::kAltitude], "##alt", 1.0f);
  plot(h[H::kSpeed], "##speed", 0.5f);

  ImGui::Separator();
  ImGui::Text("stretch %.2f %%", 100.0 * st.max_string_stretch);
  item_tooltip("Worst attached string: |knot - anchor| / length - 1");
  ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::Text("penetr. %.3f", st.max_penetration);
  item_tooltip("Deepest balloon-balloon overlap after the last step (scene units)");
  plot(h[H::kStretch], "##stretch", 1.0f);
  plot(h[H::kPenetration], "##pen", 0.01f);
  ImGui::TextDisabled("plots: last %.0f s", StatsHistory::kSamples * StatsHistory::kPeriod);
}

}  // namespace lahaut::sandbox
