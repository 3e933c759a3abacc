// The custom solver's house: the original's lift model settles at y = H ln(n lift / M g), it
// never goes below the ground, drag, thrust and ground friction match their formulas.
#include <gtest/gtest.h>

#include <cmath>

#include "custom/custom_backend.hpp"
#include "forces.hpp"
#include "physics/test_util.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

SceneSpec seed_with(int balloons) {
  SceneSpec s = seed_scene();
  s.balloons.count = balloons;
  return s;
}

class Equilibrium : public ::testing::TestWithParam<int> {};

TEST_P(Equilibrium, SettlesAtTheAnalyticAltitudeWithin10PercentAfter60s) {
  const int n = GetParam();
  const SceneSpec s = seed_with(n);
  CustomBackend b;
  b.build(s);
  double lowest = 1e9;
  test::run_for(b, 60.0, s.dt, {}, [&](const Backend&) {
    const CustomBackend& cb = b;
    lowest = std::min(lowest, cb.house().p.y);
  });
  const double expected = forces::equilibrium_altitude(s, n);
  const double y = b.house().p.y;
  if (n <= 4) {
    // Four balloons lift exactly the weight (seed: 4 x 1 = 10 x 0.4) at the ground: no take-off.
    EXPECT_DOUBLE_EQ(expected, s.ground.height);
    EXPECT_NEAR(y, s.ground.height, 1e-9);
  } else {
    EXPECT_NEAR(y, expected, 0.1 * expected) << n << " balloons";
  }
  EXPECT_GE(lowest, s.ground.height);
  EXPECT_FALSE(b.stats().diverged) << b.stats().divergence;
}

INSTANTIATE_TEST_SUITE_P(Seed, Equilibrium, ::testing::Values(3, 4, 5, 10));

TEST(CustomHouse, SubstepsAndSmallerStepsReachTheSameEquilibrium) {
  for (const auto& [substeps, dt] : {std::pair{4, 1.0 / 60.0}, std::pair{1, 1.0 / 240.0}}) {
    SceneSpec s = seed_with(5);
    s.substeps = substeps;
    s.dt = dt;
    s.curtains.count = 0;  // not part of this, and the slowest at small dt
    CustomBackend b;
    b.build(s);
    test::run_for(b, 60.0, s.dt);
    const double expected = forces::equilibrium_altitude(s, 5);
    EXPECT_NEAR(b.house().p.y, expected, 0.1 * expected) << substeps << " substeps, dt " << dt;
    EXPECT_LT(b.stats().max_string_stretch, 1e-6);
  }
}

TEST(CustomHouse, SeedNumbersGiveTheOriginalAltitudes) {
  // The formula itself, with the seed's numbers (SEED_NOTES: about 2.2 and 9.2).
  EXPECT_NEAR(forces::equilibrium_altitude(seed_scene(), 5), 10.0 * std::log(5.0 / 4.0), 1e-12);
  EXPECT_NEAR(forces::equilibrium_altitude(seed_scene(), 5), 2.23, 0.01);
  EXPECT_NEAR(forces::equilibrium_altitude(seed_scene(), 10), 9.16, 0.01);
}

TEST(CustomHouse, NeverBelowTheGroundWhenBalloonsAreReleased) {
  SceneSpec s = seed_with(10);
  s.ground.height = 1.5;  // not zero, so the clamp is really tested
  s.house.position.y = 1.5;
  CustomBackend b;
  b.build(s);
  test::run_for(b, 20.0, s.dt);
  ASSERT_GT(b.house().p.y, s.ground.height + 3.0);
  b.step(s.dt, test::release(10));  // all at once: the house falls
  double lowest = 1e9;
  test::run_for(b, 40.0, s.dt, {},
                [&](const Backend&) { lowest = std::min(lowest, b.house().p.y); });
  EXPECT_GE(lowest, s.ground.height);
  EXPECT_DOUBLE_EQ(b.house().p.y, s.ground.height);
  EXPECT_GE(b.house().v.y, 0.0);
}

TEST(CustomHouse, TerminalSpeedUnderThrustIsThrustOverDrag) {
  // In the air at equilibrium, a horizontal thrust T meets the drag -c v: v -> T / c.
  const SceneSpec s = seed_with(5);
  CustomBackend b;
  b.build(s);
  test::run_for(b, 30.0, s.dt);
  const Vec3 thrust{0.4, 0.0, -0.2};
  test::run_for(b, 80.0, s.dt, test::thrust(thrust));  // time constant M / c = 10 s
  EXPECT_NEAR(b.house().v.x, thrust.x / s.house.drag, 0.01 * 0.4);
  EXPECT_NEAR(b.house().v.z, thrust.z / s.house.drag, 0.01 * 0.4);
}

TEST(CustomHouse, WindCarriesItAtTheWindSpeed) {
  SceneSpec s = seed_with(5);
  s.air.wind = {0.5, 0.0, 0.0};
  CustomBackend b;
  b.build(s);
  test::run_for(b, 90.0, s.dt);
  EXPECT_NEAR(b.house().v.x, 0.5, 0.01 * 0.5);
}

TEST(CustomHouse, CoulombFrictionHoldsItOnTheGroundUnderAWeakPush) {
  // No balloons: normal force = weight = 4, mu = 0.8, so a push below 3.2 does not slide it.
  const SceneSpec s = seed_with(0);
  CustomBackend b;
  b.build(s);
  test::run_for(b, 5.0, s.dt, test::thrust({3.0, 0.0, 0.0}));
  EXPECT_EQ(b.house().p.x, s.house.position.x);
  EXPECT_EQ(b.house().v.x, 0.0);
}

TEST(CustomHouse, CoulombFrictionSlowsAStrongPush) {
  // Thrust 5 against friction mu M g = 3.2 and drag -v: M dv/dt = 5 - 3.2 - v.
  const SceneSpec s = seed_with(0);
  CustomBackend b;
  b.build(s);
  const double t = 3.0;
  test::run_for(b, t, s.dt, test::thrust({5.0, 0.0, 0.0}));
  const double a = 1.8, tau = s.house.mass / s.house.drag;  // v(t) = a (1 - e^(-t / tau))
  const double v = a * (1.0 - std::exp(-t / tau));
  const double x = a * (t - tau * (1.0 - std::exp(-t / tau)));
  EXPECT_NEAR(b.house().v.x, v, 0.02 * v);
  EXPECT_NEAR(b.house().p.x - s.house.position.x, x, 0.03 * x);
  EXPECT_EQ(b.house().p.y, s.ground.height);
}

TEST(CustomHouse, FixedHouseNeverMoves) {
  SceneSpec s = seed_with(20);
  s.house.fixed = true;
  s.house.position = {1.0, 2.0, 3.0};
  s.ground.height = 0.0;
  CustomBackend b;
  b.build(s);
  test::run_for(b, 5.0, s.dt, test::thrust({1.0, 1.0, 1.0}));
  EXPECT_EQ(b.house().p, s.house.position);
  EXPECT_EQ(b.house().v, Vec3(0.0));
}

}  // namespace
}  // namespace lahaut
