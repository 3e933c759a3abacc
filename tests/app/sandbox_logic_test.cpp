// The sandbox's GL-free parts, included straight from app/sandbox: the motor's key-event rule,
// the slider table (every row moves the scene key it names, and its whole range is a valid
// scene), the per-panel reset, and the plots' ring buffers.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "app/sandbox/param_table.hpp"
#include "app/sandbox/stats_history.hpp"
#include "app/sandbox/thrust_control.hpp"
#include "app/sandbox/resolution_control.hpp"
#include "app/sandbox/view_defaults.hpp"
#include "physics/scene_error.hpp"
#include "physics/scene_keys.hpp"
#include "physics/scene_toml.hpp"

namespace {

using namespace lahaut;
using namespace lahaut::sandbox;

TEST(SandboxView, FullQualityUnlessACrowdOrAsked) {
  const ViewDefaults small = view_defaults(std::nullopt, std::nullopt, kCrowdBalloons);
  EXPECT_EQ(small.samples, 4);
  EXPECT_EQ(small.render_scale, 1.0);
  EXPECT_EQ(small.shadow_map_size, 2048);
  const ViewDefaults film = view_defaults(std::nullopt, std::nullopt, 10297);
  EXPECT_EQ(film.samples, 0);
  EXPECT_EQ(film.render_scale, 0.5);
  EXPECT_EQ(film.shadow_map_size, 1024);
  const ViewDefaults asked = view_defaults(8, 0.75, 10297);  // the command line wins
  EXPECT_EQ(asked.samples, 8);
  EXPECT_EQ(asked.render_scale, 0.75);
  EXPECT_EQ(view_defaults(0, 1.0, 5).samples, 0);
}

TEST(SandboxView, AutoResolutionStepsTowardsFifteenFpsAndStaysInItsRange) {
  EXPECT_EQ(next_render_scale(1.0f, 200.0), 0.875f);  // 5 fps: an eighth down
  EXPECT_EQ(next_render_scale(0.5f, 200.0), 0.5f);    // not below half
  EXPECT_EQ(next_render_scale(0.75f, 20.0), 0.875f);  // 50 fps: an eighth up
  EXPECT_EQ(next_render_scale(1.0f, 10.0), 1.0f);     // not above full
  EXPECT_EQ(next_render_scale(0.75f, kTargetFrameMs), 0.75f);  // at the target: stays
  // A run at 200 ms a frame settles at the lowest scale in four half seconds.
  float scale = 1.0f;
  for (int i = 0; i < 4; ++i) scale = next_render_scale(scale, 200.0);
  EXPECT_EQ(scale, kMinAutoScale);
}

TEST(SandboxThrust, EachKeyEventAddsPerEventUpToTheCap) {
  ThrustSpec t;  // 0.4 per event, 1.2 at most
  ThrustControl c;
  c.press(Arrow::kRight, t);
  EXPECT_DOUBLE_EQ(c.thrust().x, 0.4);
  c.press(Arrow::kRight, t);  // a key repeat
  c.press(Arrow::kRight, t);
  c.press(Arrow::kRight, t);
  EXPECT_DOUBLE_EQ(c.thrust().x, 1.2);
  EXPECT_DOUBLE_EQ(c.thrust().z, 0.0);
  c.press(Arrow::kUp, t);
  EXPECT_DOUBLE_EQ(c.thrust().z, -0.4);
  c.press(Arrow::kDown, t);  // the opposite arrow takes it back
  EXPECT_DOUBLE_EQ(c.thrust().z, 0.0);
  c.press(Arrow::kDown, t);
  EXPECT_DOUBLE_EQ(c.thrust().z, 0.4);
  EXPECT_TRUE(c.firing());
}

TEST(SandboxThrust, AnAxisDropsToZeroWhenNoneOfItsArrowsIsHeld) {
  ThrustSpec t;
  ThrustControl c;
  c.press(Arrow::kLeft, t);
  c.press(Arrow::kRight, t);
  c.press(Arrow::kRight, t);
  c.press(Arrow::kDown, t);
  c.release(Arrow::kLeft);
  EXPECT_DOUBLE_EQ(c.thrust().x, 0.4);  // right still held
  c.release(Arrow::kRight);
  EXPECT_DOUBLE_EQ(c.thrust().x, 0.0);
  EXPECT_DOUBLE_EQ(c.thrust().z, 0.4);  // the other axis is untouched
  c.release(Arrow::kDown);
  EXPECT_FALSE(c.firing());
  c.press(Arrow::kUp, t);
  c.clear();
  EXPECT_FALSE(c.firing());
  EXPECT_FALSE(c.held(Arrow::kUp));
}

TEST(SandboxParams, EveryPanelHasRowsAndEveryRowAPanel) {
  std::set<std::string_view> panels(param_panels().begin(), param_panels().end());
  for (std::string_view p : {"House", "Balloons", "Strings", "Air", "Curtains", "Thrust", "Time"})
    EXPECT_TRUE(panels.count(p)) << p;
  std::set<std::string_view> used;
  for (const ParamRow& r : param_rows()) {
    EXPECT_TRUE(panels.count(r.panel)) << r.label;
    EXPECT_LT(r.min, r.max) << r.label;
    EXPECT_NE(std::string(r.tooltip), "") << r.label;
    used.insert(r.panel);
  }
  EXPECT_EQ(used, panels);
}

// The rows are generated from the key table: each moves its own key's member (the right
// component of an [x, y, z]) and nothing else of the scene, and every key with slider hints has
// its rows.
TEST(SandboxParams, EveryRowMovesTheSceneKeyItNamesAndNothingElse) {
  size_t with_panel = 0, rows_with_key = 0;
  for (const auto& k : scene_keys::table())
    if (k.has_panel()) with_panel += k.kind() == scene_keys::Kind::Vec3 ? 3 : 1;
  for (const ParamRow& r : param_rows()) {
    if (!r.key) continue;
    ++rows_with_key;
    EXPECT_TRUE(r.key->live) << r.key_name() << " has a slider but is not live";
    Tunables t;
    const double before = r.get(t);
    const double moved = r.widget == Widget::Slider ? before + 0.125 : (before != 0.0 ? 0.0 : 1.0);
    r.set(t, moved);
    EXPECT_FLOAT_EQ(r.get(t), moved) << r.label;  // a float key holds it to float precision
    const SceneSpec base;
    for (const auto& other : scene_keys::table()) {
      const bool same = other.visit_pair(base, t.scene, [](const auto& a, const auto& b) { return a == b; });
      EXPECT_EQ(same, &other != r.key) << r.label << " vs " << other.full_name();
    }
    if (r.component >= 0) {  // only its own component moved
      Vec3 was{}, now{};
      r.key->visit(base, [&](const auto& x) {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, Vec3>) was = x;
      });
      r.key->visit(t.scene, [&](const auto& x) {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, Vec3>) now = x;
      });
      for (int c = 0; c < 3; ++c) EXPECT_EQ(now[c] != was[c], c == r.component) << r.label << " " << c;
    }
  }
  EXPECT_EQ(rows_with_key, with_panel);
}

TEST(SandboxParams, EverySliderEndIsAValidScene) {
  for (const char* scene : {"seed", "up"}) {
    const SceneSpec base = resolve_scene(scene);
    for (const ParamRow& r : param_rows()) {
      for (double v : {r.min, r.max}) {
        Tunables t;
        t.scene = base;
        r.set(t, v);
        EXPECT_NO_THROW(validate_scene(t.scene, "test")) << scene << ": " << r.label << " = " << v;
      }
    }
  }
}

TEST(SandboxParams, ResetPanelRestoresOnlyThatPanel) {
  Tunables defaults;
  defaults.scene = resolve_scene("seed");
  Tunables t = defaults;
  t.scene.balloons.lift = 3.0;
  t.scene.air.wind.x = 2.0;
  t.time_scale = 2.0;
  EXPECT_TRUE(panel_changed("Balloons", t, defaults));
  EXPECT_TRUE(panel_changed("Air", t, defaults));
  EXPECT_FALSE(panel_changed("House", t, defaults));
  reset_panel("Balloons", t, defaults);
  EXPECT_DOUBLE_EQ(t.scene.balloons.lift, defaults.scene.balloons.lift);
  EXPECT_DOUBLE_EQ(t.scene.air.wind.x, 2.0);
  reset_panel("Time", t, defaults);
  EXPECT_DOUBLE_EQ(t.time_scale, 1.0);
  EXPECT_FALSE(panel_changed("Balloons", t, defaults));
}

TEST(SandboxStats, SeriesKeepsTheLastSamplesOldestFirst) {
  Series s(4);
  EXPECT_EQ(s.plot_count(), 0);
  s.push(1);
  s.push(2);
  EXPECT_EQ(s.plot_count(), 2);
  EXPECT_EQ(s.plot_offset(), 0);
  for (float v : {3.0f, 4.0f, 5.0f, 6.0f}) s.push(v);
  EXPECT_EQ(s.plot_count(), 4);
  // Oldest first from the offset: 3, 4, 5, 6.
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(s.data()[(s.plot_offset() + i) % 4], 3.0f + i);
  EXPECT_FLOAT_EQ(s.latest(), 6.0f);
  EXPECT_FLOAT_EQ(s.min(), 3.0f);
  EXPECT_FLOAT_EQ(s.max(), 6.0f);
}

TEST(SandboxStats, HistorySamplesAtItsPeriodWhateverTheFrameRate) {
  for (double fps : {20.0, 60.0, 240.0}) {
    StatsHistory h;
    std::array<float, StatsHistory::kCount> now{};
    for (int i = 0; i < static_cast<int>(5.0 * fps); ++i) h.tick(1.0 / fps, now);  // 5 s of frames
    const double expected = 5.0 / StatsHistory::kPeriod;
    // At 20 fps a frame is longer than the period: one sample a frame, no catching up.
    const double got = h.series[0].size();
    if (fps >= 1.0 / StatsHistory::kPeriod)
      EXPECT_NEAR(got, expected, 2.0) << fps;
    else
      EXPECT_NEAR(got, 5.0 * fps, 1.0) << fps;
  }
}

}  // namespace
