// Bullet backend: the house rises to the original model's equilibrium y = H ln(n lift / M g)
// and never sinks below the ground.
#include <gtest/gtest.h>

#include <cmath>

#include "bullet/bullet_backend.hpp"
#include "forces.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

struct Flight {
  double final_y = 0.0;
  double lowest_y = 1e9;
  bool diverged = false;
};

Flight settle(int balloons, double seconds) {
  SceneSpec spec = seed_scene();
  spec.balloons.count = balloons;
  BulletBackend backend;
  backend.build(spec);
  Flight run;
  WorldSnapshot snap;
  const int steps = static_cast<int>(std::lround(seconds / spec.dt));
  for (int i = 0; i < steps; ++i) {
    backend.step(spec.dt, Controls{});
    backend.snapshot(snap);
    run.lowest_y = std::min(run.lowest_y, static_cast<double>(snap.house_position.y));
  }
  run.final_y = snap.house_position.y;
  run.diverged = backend.stats().diverged;
  return run;
}

TEST(BulletEquilibrium, FourBalloonsStayOnTheGround) {
  const Flight run = settle(4, 60.0);
  EXPECT_FALSE(run.diverged);
  EXPECT_NEAR(run.final_y, 0.0, 0.02);
  EXPECT_GE(run.lowest_y, 0.0);
}

TEST(BulletEquilibrium, FiveBalloonsSettleAtTheSeedAltitude) {
  const SceneSpec spec = seed_scene();
  const double expected = forces::equilibrium_altitude(spec, 5);
  ASSERT_NEAR(expected, 2.23, 0.01);
  const Flight run = settle(5, 60.0);
  EXPECT_FALSE(run.diverged);
  EXPECT_NEAR(run.final_y, expected, 0.1 * expected);
  EXPECT_GE(run.lowest_y, 0.0);
  RecordProperty("altitude_5", std::to_string(run.final_y));
}

TEST(BulletEquilibrium, TenBalloonsSettleHigher) {
  const SceneSpec spec = seed_scene();
  const double expected = forces::equilibrium_altitude(spec, 10);
  ASSERT_NEAR(expected, 9.16, 0.01);
  const Flight run = settle(10, 60.0);
  EXPECT_FALSE(run.diverged);
  EXPECT_NEAR(run.final_y, expected, 0.1 * expected);
  EXPECT_GE(run.lowest_y, 0.0);
  RecordProperty("altitude_10", std::to_string(run.final_y));
}

TEST(BulletEquilibrium, HouseNeverBelowGroundWhenPushedDown) {
  SceneSpec spec = seed_scene();
  spec.balloons.count = 3;
  BulletBackend backend;
  backend.build(spec);
  WorldSnapshot snap;
  Controls down;
  down.thrust = {0.0, -spec.thrust.max, 0.0};
  for (int i = 0; i < 600; ++i) {
    backend.step(spec.dt, down);
    backend.snapshot(snap);
    ASSERT_GE(snap.house_position.y, spec.ground.height) << "step " << i;
  }
}

}  // namespace
}  // namespace lahaut
