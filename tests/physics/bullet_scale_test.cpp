// Bullet backend at scale: a 500-balloon canopy (each balloon lifting a 500th of the seed's
// five) stays sane: no divergence, tethers hold, overlaps resolve. Reports the time per step.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "balloon_factory.hpp"
#include "bullet/bullet_backend.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

TEST(BulletScale, FiveHundredBalloonCanopyStaysSane) {
  SceneSpec spec = seed_scene();
  spec.balloons.count = 500;
  spec.balloons.lift = 5.0 / 500;  // the seed's total lift: it settles where the seed does
  spec.strings.anchor_spread = 0.3;
  BalloonFactory factory(spec);
  const std::vector<BalloonInit> inits = factory.initial();
  BulletBackend backend;
  backend.build(spec);

  const int steps = 150;
  double total_ms = 0.0, worst_centre = 0.0, worst_stretch = 0.0;
  WorldSnapshot snap;
  for (int i = 0; i < steps; ++i) {
    backend.step(spec.dt, Controls{});
    const StepStats st = backend.stats();
    ASSERT_FALSE(st.diverged) << st.divergence;
    if (i >= 30) total_ms += st.step_ms;  // past the first steps that untangle the layout
    worst_stretch = std::max(worst_stretch, st.max_string_stretch);
  }
  backend.snapshot(snap);
  for (size_t k = 0; k < snap.balloons.size(); ++k) {
    const double d =
        glm::length(snap.balloons[k].position - (snap.house_position + glm::vec3(inits[k].anchor)));
    worst_centre = std::max(worst_centre, d / inits[k].reach() - 1.0);
  }
  const StepStats st = backend.stats();
  EXPECT_EQ(st.balloons_attached, 500);
  EXPECT_EQ(st.strings_awake, 500);
  EXPECT_GT(st.contacts, 100);               // a packed canopy...
  EXPECT_LT(st.max_penetration_ratio, 0.5);  // ...whose initial overlaps have been pushed apart
  EXPECT_LT(worst_centre, 1e-4);
  EXPECT_LT(worst_stretch, 0.03);
  EXPECT_TRUE(std::isfinite(st.kinetic_energy));
  const double ms = total_ms / (steps - 30);
  std::printf(
      "bullet, 500 balloons: %.2f ms/step, %d contacts, max penetration %.3f (ratio %.3f)\n", ms,
      st.contacts, st.max_penetration, st.max_penetration_ratio);
  RecordProperty("ms_per_step", std::to_string(ms));
}

TEST(BulletScale, SeedSceneStepTime) {
  // The step time it reports is a measurement of the step: positive and finite every step, and
  // in all no more than the wall time the steps took as seen from outside (no speed asserted).
  const SceneSpec spec = seed_scene();
  BulletBackend backend;
  backend.build(spec);
  double total = 0.0;
  const int steps = 600;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    backend.step(spec.dt, Controls{});
    const StepStats st = backend.stats();
    ASSERT_TRUE(std::isfinite(st.step_ms) && st.step_ms > 0.0) << "step " << i << ": " << st.step_ms;
    ASSERT_TRUE(std::isfinite(st.step_cpu_ms) && st.step_cpu_ms >= 0.0) << "step " << i << ": " << st.step_cpu_ms;
    total += st.step_ms;
  }
  const double outside_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LE(total, outside_ms);
  EXPECT_FALSE(backend.stats().diverged);
  std::printf("bullet, seed scene: %.3f ms/step\n", total / steps);
  RecordProperty("ms_per_step", std::to_string(total / steps));
}

}  // namespace
}  // namespace lahaut
