// The wing-beat blend weight against the original's formula, alpha = -e + (1 + 2e)|2(frac(t)^3 -
// 0.5)|.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "anim/flap.hpp"
#include "anim/flock.hpp"

namespace lahaut::anim {
namespace {

double formula(double t, double e) {
  const double f = t - std::floor(t);
  return -e + (1 + 2 * e) * std::abs(2 * (f * f * f - 0.5));
}

TEST(Flap, MatchesTheFormulaAtChosenTimes) {
  const double e = 0.5;
  // Hand values: frac 0 -> 1 + e; frac 0.5 -> -0.5 + 2 * |2 (0.125 - 0.5)| = 1; frac^3 = 0.5 -> -e;
  // frac 0.9 -> -0.5 + 2 * 2 * (0.729 - 0.5) = 0.416.
  EXPECT_NEAR(flap_alpha(0.0, e), 1.5, 1e-6);
  EXPECT_NEAR(flap_alpha(0.5, e), 1.0, 1e-6);
  EXPECT_NEAR(flap_alpha(std::cbrt(0.5), e), -0.5, 1e-6);
  EXPECT_NEAR(flap_alpha(0.9, e), 0.416, 1e-6);
  EXPECT_NEAR(flap_alpha(3.9, e), 0.416, 1e-5);   // periodic
  EXPECT_NEAR(flap_alpha(-0.1, e), 0.416, 1e-5);  // frac(-0.1) = 0.9
  for (double t : {0.0, 0.13, 0.37, 0.61, 0.79, 0.999, 2.3, 17.77})
    EXPECT_NEAR(flap_alpha(t, e), formula(t, e), 1e-6) << t;
}

TEST(Flap, SpeedScalesTimeAndPhaseShiftsIt) {
  // The original's t = 2 * time: at time 0.25 with speed 2 the parameter is 0.5.
  EXPECT_NEAR(flap_weight(0.25, 2.0, 0.5), 1.0, 1e-6);
  EXPECT_NEAR(flap_weight(1.25, 2.0, 0.5), 1.0, 1e-6);
  EXPECT_NEAR(flap_weight(0.0, 2.0, 0.5, 0.5), 1.0, 1e-6);
  for (double t : {0.1, 0.7, 3.3})
    EXPECT_NEAR(flap_weight(t, 2.0, 0.3, 0.2), formula(2 * t + 0.2, 0.3), 1e-6);
}

TEST(Flap, ExtrapolatesBeyondZeroOneBySpecifiedAmount) {
  for (double e : {0.0, 0.25, 0.5}) {
    float lo = 1e9f, hi = -1e9f;
    for (int k = 0; k < 100000; ++k) {
      const float a = flap_weight(k * 1e-5, 2.0, e);
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    EXPECT_NEAR(lo, -e, 1e-3) << e;     // alpha min = -e
    EXPECT_NEAR(hi, 1 + e, 1e-6) << e;  // alpha max = 1 + e
  }
}

TEST(Flap, EachBirdHasItsOwnPhaseWithinTheRange) {
  FlockSpec spec;
  Flock flock(spec);
  FlockInputs in;
  in.house_position = {0, 8, 0};
  in.house_size = {4.4f, 2.4f, 3.0f};
  for (int s = 0; s < 30; ++s) flock.step(1.0f / 60, in);
  const auto w = flock.flap_weights();
  ASSERT_EQ(static_cast<int>(w.size()), spec.count);
  float lo = 1e9f, hi = -1e9f;
  for (float a : w) {
    EXPECT_GE(a, -spec.flap_extrapolation - 1e-6f);
    EXPECT_LE(a, 1 + spec.flap_extrapolation + 1e-6f);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  EXPECT_GT(hi - lo, 0.5f);  // not all birds in step
}

}  // namespace
}  // namespace lahaut::anim
