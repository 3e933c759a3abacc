// The custom solver's balloons: their forces observed through motion (terminal velocity, neutral
// buoyancy altitude, drift with the wind), the tether, release and add.
#include <gtest/gtest.h>

#include <cmath>

#include "custom/custom_backend.hpp"
#include "forces.hpp"
#include "physics/test_util.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

// One balloon over a fixed house, released at once, far from everything it could touch.
SceneSpec free_balloon_scene() {
  SceneSpec s = balloon_scene();
  s.balloons.free_lifetime = 1e9;
  return s;
}

void release_and_place(CustomBackend& b, const Vec3& p, const Vec3& v) {
  b.step(b.spec().dt, test::release(1));
  b.balloons().p[0] = p;
  b.balloons().v[0] = v;
}

TEST(CustomBalloon, FreeBalloonReachesTerminalVelocityBuoyancyMinusWeightOverDrag) {
  SceneSpec s = free_balloon_scene();
  s.air.scale_height = 0.0;  // uniform air: constant buoyancy
  CustomBackend b;
  b.build(s);
  release_and_place(b, {20.0, 5.0, 0.0}, Vec3{0.0});
  test::run_for(b, 12.0, s.dt);  // time constant m / drag = 1.1 s
  const double expected = (s.balloons.buoyancy - s.balloons.mass * 0.4) / s.balloons.drag;  // 5.11
  EXPECT_NEAR(b.balloons().v[0].y, expected, 0.01 * expected);
  EXPECT_NEAR(b.balloons().v[0].x, 0.0, 1e-9);
  EXPECT_FALSE(b.balloons().attached[0]);
}

TEST(CustomBalloon, FreeBalloonFloatsAtTheNeutralBuoyancyAltitude) {
  // Buoyancy b exp(-y/H) = m g  =>  y = H ln(b / m g): the air's thinning is really applied.
  SceneSpec s = free_balloon_scene();
  s.air.scale_height = 2.0;
  s.balloons.buoyancy = 1.0;
  CustomBackend b;
  b.build(s);
  release_and_place(b, {20.0, 4.0, 0.0}, Vec3{0.0});
  test::run_for(b, 40.0, s.dt);
  const double expected = 2.0 * std::log(1.0 / 0.4);  // 1.83
  EXPECT_NEAR(b.balloons().p[0].y, expected, 0.01 * expected);
  EXPECT_NEAR(b.balloons().v[0].y, 0.0, 1e-3);
}

TEST(CustomBalloon, FreeBalloonDriftsWithTheWind) {
  SceneSpec s = free_balloon_scene();
  s.air.scale_height = 0.0;
  s.air.wind = {1.5, 0.0, -0.5};
  CustomBackend b;
  b.build(s);
  release_and_place(b, {20.0, 5.0, 0.0}, Vec3{0.0});
  test::run_for(b, 12.0, s.dt);
  EXPECT_NEAR(b.balloons().v[0].x, 1.5, 0.01 * 1.5);
  EXPECT_NEAR(b.balloons().v[0].z, -0.5, 0.01 * 1.5);
}

TEST(CustomBalloon, TetheredBalloonStaysWithinReachAndSettlesStraightAboveItsAnchor) {
  const SceneSpec s = balloon_scene();
  CustomBackend b;
  b.build(s);
  const Vec3 anchor = b.balloons().anchor_world(0, b.house().p);
  const double reach = b.balloons().reach[0];
  double worst = 0.0;
  test::run_for(b, 30.0, s.dt, {}, [&](const Backend&) {
    worst = std::max(worst, glm::length(b.balloons().p[0] - anchor) - reach);
    EXPECT_LE(b.stats().max_string_stretch, 1e-9);
  });
  EXPECT_LE(worst, 1e-9 * reach);
  // Net lift straight up: the balloon ends at the top of its tether sphere.
  const Vec3 p = b.balloons().p[0];
  EXPECT_NEAR(p.x, anchor.x, 1e-3);
  EXPECT_NEAR(p.z, anchor.z, 1e-3);
  EXPECT_NEAR(p.y, anchor.y + reach, 1e-4);
  // ... leaning along its string, knot on the string's end.
  EXPECT_NEAR(b.balloons().u[0].y, 1.0, 1e-6);
  EXPECT_NEAR(glm::length(b.balloons().knot(0) - anchor), b.balloons().length[0], 1e-4);
}

TEST(CustomBalloon, TetherFollowsTheHouseWithoutStretching) {
  SceneSpec s = seed_scene();
  s.balloons.count = 10;
  CustomBackend b;
  b.build(s);
  double worst = 0.0;
  test::run_for(b, 20.0, s.dt, test::thrust({1.2, 0.0, 0.0}),
                [&](const Backend&) { worst = std::max(worst, b.stats().max_string_stretch); });
  EXPECT_GT(b.house().p.y, 5.0);
  EXPECT_LT(worst, 1e-6);
}

TEST(CustomBalloon, ReleaseFreesTheLastAttachedAndRemovesItFreeLifetimeLater) {
  SceneSpec s = seed_scene();  // 5 balloons: the house flies
  CustomBackend b;
  b.build(s);
  test::run_for(b, 40.0, s.dt);
  const double y_before = b.house().p.y;
  ASSERT_GT(y_before, 1.5);
  const Vec3 released_at = b.balloons().p[4];
  b.step(s.dt, test::release(1));
  const double t_release = b.time();
  EXPECT_EQ(b.stats().balloons_attached, 4);
  EXPECT_EQ(b.stats().balloons_free, 1);
  EXPECT_FALSE(b.balloons().attached[4]) << "the most recently attached goes first";
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(b.balloons().attached[i]);
  EXPECT_TRUE(b.strings().free_end[4]);

  // It flies away, the string's first particle leaving the anchor, until free_lifetime is over.
  test::run_for(b, s.balloons.free_lifetime - 0.1, s.dt);
  ASSERT_EQ(b.stats().balloons_free, 1);
  EXPECT_GT(b.balloons().p[4].y - released_at.y, 3.0);
  const Vec3 anchor = b.balloons().anchor_world(4, b.house().p);
  EXPECT_GT(glm::length(b.strings().points(4)[0] - anchor), 3.0);
  test::run_for(b, 0.2, s.dt);
  EXPECT_EQ(b.stats().balloons_free, 0);
  EXPECT_EQ(b.balloons().size(), 4);
  EXPECT_EQ(b.strings().size(), 4);
  EXPECT_NEAR(b.time() - t_release, s.balloons.free_lifetime, 0.2);
  WorldSnapshot snap;
  b.snapshot(snap);
  EXPECT_EQ(snap.balloons.size(), 4u);
  EXPECT_EQ(snap.string_offsets.size(), 5u);

  // Four balloons cannot hold a weight of 4 above the ground (lift 4 e^(-y/10) < 4): it sinks.
  double lowest = 1e9;
  test::run_for(b, 30.0, s.dt, {},
                [&](const Backend&) { lowest = std::min(lowest, b.house().p.y); });
  EXPECT_DOUBLE_EQ(b.house().p.y, s.ground.height);
  EXPECT_GE(lowest, s.ground.height);
}

TEST(CustomBalloon, ReleaseSeveralTakesTheMostRecentFirst) {
  SceneSpec s = seed_scene();
  s.balloons.count = 3;
  CustomBackend b;
  b.build(s);
  b.step(s.dt, test::add(2));  // balloons 3 and 4 are the newest
  b.step(s.dt, test::release(3));
  EXPECT_EQ(b.stats().balloons_attached, 2);
  EXPECT_TRUE(b.balloons().attached[0]);
  EXPECT_TRUE(b.balloons().attached[1]);
  EXPECT_FALSE(b.balloons().attached[2]);
  b.step(s.dt, test::release(10));  // more than there are: all go, nothing breaks
  EXPECT_EQ(b.stats().balloons_attached, 0);
  EXPECT_EQ(b.stats().balloons_free, 5);
}

TEST(CustomBalloon, AddSpawnsHalfAUnitAboveTheChimneyThrownUpAndOut) {
  const SceneSpec s = seed_scene();
  CustomBackend b;
  b.build(s);
  b.step(s.dt, test::add(1));
  const Vec3 chimney = b.house().p + s.house.chimney;  // the house took off a little meanwhile
  EXPECT_EQ(b.stats().balloons_attached, 6);
  ASSERT_EQ(b.balloons().size(), 6);
  // One step of flight at v0 = (0.8 cos t, 0.8, 0.8 sin t) away from the spawn point.
  const Vec3 p = b.balloons().p[5], v = b.balloons().v[5];
  const Vec3 spawn = chimney + Vec3{0.0, s.balloons.spawn_height, 0.0};
  EXPECT_DOUBLE_EQ(s.balloons.spawn_height, 0.5);
  EXPECT_NEAR(glm::length(p - spawn), std::sqrt(3.0) * 0.8 * s.dt, 0.03);
  EXPECT_NEAR(std::hypot(v.x, v.z), s.balloons.spawn_speed, 0.03 * s.balloons.spawn_speed);
  EXPECT_TRUE(b.balloons().attached[5]);
  EXPECT_EQ(b.strings().size(), 6);
  EXPECT_NEAR(glm::length(b.strings().points(5)[0] - chimney), 0.0, 1e-12);
}

TEST(CustomBalloon, AddDoesNothingWhenTheCapacityIsFull) {
  SceneSpec s = seed_scene();
  s.balloons.capacity = 7;
  CustomBackend b;
  b.build(s);
  b.step(s.dt, test::add(5));
  EXPECT_EQ(b.balloons().size(), 7);
  EXPECT_EQ(b.stats().balloons_attached, 7);
  b.step(s.dt, test::add(1));
  EXPECT_EQ(b.balloons().size(), 7);
  // Room again once a released one has left.
  b.step(s.dt, test::release(1));
  test::run_for(b, s.balloons.free_lifetime + 0.1, s.dt);
  EXPECT_EQ(b.balloons().size(), 6);
  b.step(s.dt, test::add(1));
  EXPECT_EQ(b.balloons().size(), 7);
}

TEST(CustomBalloon, PushedOutOfTheGroundAndOutOfTheHouse) {
  SceneSpec s = free_balloon_scene();
  s.balloons.count = 2;
  s.balloons.buoyancy = 0.0;  // heavy balloons: they fall onto the ground and the roof
  CustomBackend b;
  b.build(s);
  b.step(s.dt, test::release(2));
  const Vec3 h = b.house().p;
  b.balloons().p[0] = {20.0, -3.0, 0.0};        // under the ground
  b.balloons().p[1] = h + Vec3{0.3, 1.8, 0.2};  // inside the house box
  b.step(s.dt, {});
  const double top = h.y + s.house.size.y;
  EXPECT_GE(b.balloons().small_centre(0).y - b.balloons().small_radius[0], s.ground.height - 1e-9);
  EXPECT_GE(b.balloons().p[0].y - b.balloons().radius[0], s.ground.height - 1e-9);
  // The nearest way out of the box is through the roof (0.6 up, against 1.3 through the front).
  EXPECT_GE(b.balloons().small_centre(1).y - b.balloons().small_radius[1], top - 1e-9);
  test::run_for(b, 5.0, s.dt);
  EXPECT_NEAR(b.balloons().small_centre(0).y - b.balloons().small_radius[0], s.ground.height, 1e-6);
  EXPECT_NEAR(b.balloons().small_centre(1).y - b.balloons().small_radius[1], top, 1e-6);
  EXPECT_NEAR(b.balloons().v[0].y, 0.0, 1e-9);
  EXPECT_NEAR(b.balloons().v[1].y, 0.0, 1e-9);
}

}  // namespace
}  // namespace lahaut
