// The scene loader's part of docs/robustness.md's "Bad input": a count written as a float says
// how to write it, and a count too large for memory says how much it would need, from the
// per-item costs, before anything is built. (The CLI's view of the same files is
// tests/app/robustness_cli_test.cpp; the loader's other cases are scene_errors_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scene_test_support.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

using test::load_text;
using test::one_line_with;
using test::scene_error_of;
using test::scene_fixture;

TEST(SceneRobustness, AnIntegralFloatForAnIntegerKeySaysHowToWriteIt) {
  EXPECT_TRUE(one_line_with(scene_error_of([] { load_text("[balloons]\ncount = 1e9\n", "f.toml"); }),
                            {"f.toml:2: 'balloons.count' must be an integer, got float 1e+09 (write 1000000000)"}));
  EXPECT_TRUE(one_line_with(scene_error_of([] { load_text("seed = 4.2e1\n", "f.toml"); }),
                            {"f.toml:1: 'seed' must be an integer, got float 42 (write 42)"}));
  // A fraction has no integer to suggest.
  const std::string msg = scene_error_of([] { load_text("[curtains]\nrows = 2.5\n", "f.toml"); });
  EXPECT_TRUE(one_line_with(msg, {"f.toml:2: 'curtains.rows' must be an integer, got float"}));
  EXPECT_EQ(msg.find("(write"), std::string::npos) << msg;
}

// Per balloon with 10 string particles: custom 1600 + 10 x 64 B, Bullet 19000 + 10 x 640 B (the
// costs measured in scene_validate.cpp), both backends unless one is named, times the 1.25 margin.
constexpr double kBothPerBalloon = 1600.0 + 10 * 64.0 + 19000.0 + 10 * 640.0;

TEST(SceneRobustness, ACountTooLargeForMemorySaysWhatItWouldNeed) {
  // A billion balloons (and the 64 spare of the default capacity) need about 1.25 x 27.6 KB x 1e9
  // = 31 TiB; the seed's two 12 x 12 curtains add 256 B a particle on each backend.
  SceneSpec s = seed_scene();
  ASSERT_EQ(s.strings.particles, 10);
  s.balloons.count = 1000000000;
  const double curtains = s.curtains.count * s.curtains.rows * s.curtains.cols * 256.0;
  const double expected = 1.25 * ((1e9 + 64) * kBothPerBalloon + 2 * curtains);
  EXPECT_NEAR(estimate_scene_bytes(s), expected, 1e-9 * expected);
  // One backend needs its own part only.
  EXPECT_NEAR(estimate_scene_bytes(s, "custom"), 1.25 * ((1e9 + 64) * (1600.0 + 640.0) + curtains), 1e-9 * expected);
  EXPECT_NEAR(estimate_scene_bytes(s, "bullet"), 1.25 * ((1e9 + 64) * (19000.0 + 6400.0) + curtains), 1e-9 * expected);
  char tib[32];
  std::snprintf(tib, sizeof tib, "%.0f TiB", expected / std::pow(1024.0, 4));  // 10 and up: no decimal
  EXPECT_STREQ(tib, "31 TiB");
  const std::string file = scene_fixture("huge_count.toml").string();
  EXPECT_TRUE(one_line_with(scene_error_of([&] { load_scene_file(file); }),
                            {file + ":4: balloons.count = 1000000000 needs about " + tib + ", more than the"}));
}

TEST(SceneRobustness, AScenePastTheLimitIsRefusedAndOneBelowItIsNot) {
  // The limit is the machine's memory capped at 16 GiB: a scene just under it validates.
  SceneSpec s = seed_scene();
  const double per_balloon = 1.25 * kBothPerBalloon;
  const double limit = scene_memory_limit_bytes();
  s.balloons.count = static_cast<int>(std::min(2e9, 0.9 * limit / per_balloon) - 64);
  EXPECT_NO_THROW(validate_scene(s, "under"));
  s.balloons.count = static_cast<int>(std::min(2e9, 1.1 * limit / per_balloon));
  EXPECT_TRUE(one_line_with(scene_error_of([&] { validate_scene(s, "over"); }), {"over: balloons.count = "}));
}

}  // namespace
}  // namespace lahaut
