// The Stats corner: frame rate, physics cost, balloons, the house's altitude and speed, the
// worst string stretch and balloon penetration, each with a plot of the last ~10 s; the
// renderer's and the frame's milliseconds; with the comparison on, both backends side by side. Two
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

// Both backends of the comparison, one column each (custom, then bullet).
void draw_compare_stats(const SandboxState& s) {
  const Simulation& twin = *s.compare.twin.sim();
  const SplitSides sides = split_sides(*s.sim, twin);
  const Simulation* sims[2] = {sides.left, sides.right};
  double ms[2];
  for (int k = 0; k < 2; ++k) ms[k] = sims[k] == s.sim.get() ? s.physics_ms : s.compare.twin.physics_ms();
  ImGui::Separator();
  if (!ImGui::BeginTable("##compare", 3, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) return;
  ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed);
  for (const Simulation* sim : sims) ImGui::TableSetupColumn(sim->backend_name().c_str());
  ImGui::TableHeadersRow();
  const auto row = [](const char* name, const char* tip) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    item_tooltip(tip);
  };
  StepStats st[2] = {sims[0]->stats(), sims[1]->stats()};
  row("ms/step", "Wall time of one physics step (mean over the last frame's steps)");
  for (int k = 0; k < 2; ++k) ImGui::TableNextColumn(), ImGui::Text("%.2f", ms[k]);
  row("altitude", "Height of the house's base");
  for (int k = 0; k < 2; ++k) ImGui::TableNextColumn(), ImGui::Text("%.2f", sims[k]->snapshot().house_position.y);
  row("stretch", "Worst attached string after the last step: |knot - anchor| / length - 1");
  for (int k = 0; k < 2; ++k) ImGui::TableNextColumn(), ImGui::Text("%.2f%%", 100.0 * st[k].max_string_stretch);
  row("overlap", "Deepest balloon-balloon overlap after the last step (scene units)");
  for (int k = 0; k < 2; ++k) ImGui::TableNextColumn(), ImGui::Text("%.3f", st[k].max_penetration);
  row("contacts", "Balloon-balloon sphere pairs in contact");
  for (int k = 0; k < 2; ++k) ImGui::TableNextColumn(), ImGui::Text("%d", st[k].contacts);
  row("diverged", "Whether the backend has diverged (its view then keeps the last sane state)");
  for (int k = 0; k < 2; ++k) {
    ImGui::TableNextColumn();
    if (st[k].diverged) ImGui::TextColored({1.0f, 0.45f, 0.4f, 1.0f}, "DIVERGED");
    else ImGui::TextDisabled("no");
    if (st[k].diverged) item_tooltip(st[k].divergence.c_str());
  }
  ImGui::EndTable();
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
  cell(h[H::kFps], "##fps", 30.0f, green, "Frames drawn per wall second",
       s.fps < 10.0 ? "%.1f fps" : "%.0f fps", s.fps);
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
  ImGui::Text("draw %.1f ms", s.draw_ms);
  item_tooltip("CPU time of the renderer's calls this frame (the GL may still be working after them)");
  ImGui::Text("frame %.1f ms", s.frame_ms);
  item_tooltip("Wall time of the last frame: events, physics steps, panels, drawing and the buffer swap");
  if (s.view.cull_hidden && s.sim->stats().balloons_attached + s.sim->stats().balloons_free > 0) {
    ImGui::TextDisabled("culled %d", s.balloons_culled);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Balloons hidden behind others, left out of the drawing (View: cull hidden balloons):\n"
                        "%d from the camera, %d from the sun (the shadow map)",
                        s.balloons_culled, s.shadow_balloons_culled);
  }
  ImGui::TableNextColumn();
  ImGui::TextDisabled("t %.2f s", s.sim->time());
  ImGui::TextDisabled("%d step%s/frame", s.steps_last_frame, s.steps_last_frame == 1 ? "" : "s");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Fixed steps of %.4g s taken this frame (at most %.0f ms of them: a heavy scene\n"
                      "slows down rather than its frames); plots cover the last %.0f s",
                      s.sim->spec().dt, kPhysicsBudgetMs, StatsHistory::kSamples * StatsHistory::kPeriod);
  ImGui::TextDisabled("sim x%.2f", s.sim_speed);
  item_tooltip("Simulated seconds per wall second over the last half second (1: real time, times the\n"
               "time scale; less when the physics' budget per frame cannot keep up)");
  ImGui::TextDisabled("strings %.0f%% r deep", 100.0 * st.max_string_penetration);
  item_tooltip("Deepest string segment inside another balloon, in string radii (strings.collide:\n"
               "\"none\" lets strings pass through and measures a 120th of them a step, over the\n"
               "last 2 s; \"balloons\" and \"all\" push them out and measure every string)");
  ImGui::EndTable();
  if (s.compare.mode != CompareMode::kOff && s.compare.twin.sim() != nullptr) draw_compare_stats(s);
}

}  // namespace lahaut::sandbox
