// house.lift_model = "tethers" on both backends, against its closed forms: the balloons lift the
// house through their tethers, so
// - at rest the house hovers where the balloons' lifts, each at its own height, add up to its
//   weight (forces::tethers_equilibrium_altitude), and the tethers' pull (StepStats::house_pull)
//   equals that weight;
// - in a wind the house's change of momentum is the tethers' pull plus its weight (momentum
//   balance: with no drag on the house, its sideways acceleration is the sideways pull over its
//   mass);
// - heavier strings fly it lower, by the closed form with the strings' weight; under the seed
//   model at H ln(n lift / (W + n w_s)).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "backend.hpp"
#include "fidelity/fidelity_support.hpp"
#include "forces.hpp"
#include "scene_error.hpp"
#include "scene_notices.hpp"
#include "scene_toml.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

using fidelity::small_up;  // 24 balloons under a house they lift to about 9.4 units

struct Hover {
  double house_y = 0.0;
  double closed_form = 0.0;
  Vec3 pull{0.0};
  double weight = 0.0;
  double house_speed = 0.0;
  bool diverged = false;
};

Hover settle(const std::string& backend_name, const SceneSpec& spec, double seconds) {
  std::unique_ptr<Backend> b = make_backend(backend_name);
  b->build(spec);
  const int steps = static_cast<int>(std::lround(seconds / spec.dt));
  // The pull is the mean over the last second (one step's may flicker as tethers go taut and
  // slack: the momentum balances over time, not within each step).
  const int mean_over = 60;
  Hover h;
  for (int i = 0; i < steps; ++i) {
    b->step(spec.dt, Controls{});
    if (i >= steps - mean_over) h.pull += b->stats().house_pull / static_cast<double>(mean_over);
  }
  WorldSnapshot snap;
  b->snapshot(snap);
  h.house_y = snap.house_position.y;
  std::vector<double> heights;
  for (const auto& balloon : snap.balloons)
    if (balloon.attached) heights.push_back(balloon.position.y - snap.house_position.y);
  h.closed_form = forces::tethers_equilibrium_altitude(spec, heights);
  h.weight = spec.house.mass * std::abs(spec.gravity.y);
  h.house_speed = std::sqrt(glm::dot(glm::dvec3(snap.house_velocity), glm::dvec3(snap.house_velocity)));
  h.diverged = b->stats().diverged;
  return h;
}

class TetherLift : public ::testing::TestWithParam<std::string> {};

TEST_P(TetherLift, HoversWhereTheBalloonsLiftsAtTheirOwnHeightsBalanceItsWeight) {
  const SceneSpec spec = small_up(0.0);
  const Hover h = settle(GetParam(), spec, 120.0);
  ASSERT_FALSE(h.diverged);
  ASSERT_LT(h.house_speed, 1e-3) << "not settled";
  EXPECT_GT(h.house_y, 2.0);
  // Within 1% of the altitude.
  EXPECT_NEAR(h.house_y, h.closed_form, 0.01 * h.closed_form);
  // The tethers carry the house's weight (the pull is measured, not the formula's).
  EXPECT_NEAR(h.pull.y, h.weight, 0.01 * h.weight);
  EXPECT_NEAR(h.pull.x, 0.0, 0.01 * h.weight);
  EXPECT_NEAR(h.pull.z, 0.0, 0.01 * h.weight);
  RecordProperty("altitude", std::to_string(h.house_y));
  RecordProperty("closed_form", std::to_string(h.closed_form));
}

TEST_P(TetherLift, HeavierStringsFlyItLowerByTheClosedForm) {
  const SceneSpec light = small_up(0.0);
  const SceneSpec heavy = small_up(kStringMass);  // 3% of a balloon's net lift
  const Hover a = settle(GetParam(), light, 120.0);
  const Hover b = settle(GetParam(), heavy, 120.0);
  ASSERT_FALSE(a.diverged || b.diverged);
  EXPECT_NEAR(b.house_y, b.closed_form, 0.03 * b.closed_form);
  // The strings' weight, 24 x 0.138 = 3.3 against the house's 8, is carried by the balloons: the
  // house flies lower, and its tethers still carry exactly its own weight.
  EXPECT_LT(b.house_y, a.house_y - 0.5);
  EXPECT_NEAR(b.pull.y, b.weight, 0.01 * b.weight);
  RecordProperty("altitude", std::to_string(b.house_y));
  RecordProperty("closed_form", std::to_string(b.closed_form));
  RecordProperty("weightless_altitude", std::to_string(a.house_y));
}

TEST_P(TetherLift, InAWindTheHouseMovesByTheTethersPull) {
  SceneSpec spec = small_up(0.0);
  spec.house.drag = 0.0;                   // nothing but the tethers pulls the house sideways
  spec.house.position = {0.0, 4.0, 0.0};   // in the air: no ground, no friction
  spec.air.wind = {3.0, 0.0, 0.0};
  std::unique_ptr<Backend> b = make_backend(GetParam());
  b->build(spec);
  WorldSnapshot snap;
  // Let the canopy lean into the wind, then balance the house's momentum over a second.
  for (int i = 0; i < 120; ++i) b->step(spec.dt, Controls{});
  b->snapshot(snap);
  const glm::dvec3 v0(snap.house_velocity);
  Vec3 impulse{0.0};
  const int steps = 60;
  for (int i = 0; i < steps; ++i) {
    b->step(spec.dt, Controls{});
    impulse += spec.dt * b->stats().house_pull;
  }
  ASSERT_FALSE(b->stats().diverged);
  b->snapshot(snap);
  const glm::dvec3 dv = glm::dvec3(snap.house_velocity) - v0;
  const double seconds = steps * spec.dt;
  const double m = spec.house.mass;
  // The wind drags the canopy along and the canopy the house.
  ASSERT_GT(impulse.x, 1.0);
  EXPECT_NEAR(m * dv.x, impulse.x, 0.02 * std::abs(impulse.x));
  // Vertically, weight too: M dv = J + M g t.
  const double jy = impulse.y + m * spec.gravity.y * seconds;
  EXPECT_NEAR(m * dv.y, jy, 0.02 * std::abs(impulse.y));
  RecordProperty("sideways_impulse", std::to_string(impulse.x));
  RecordProperty("sideways_momentum", std::to_string(m * dv.x));
}

INSTANTIATE_TEST_SUITE_P(Backends, TetherLift, ::testing::Values("custom", "bullet"));

// The seed model with weighing strings: the house carries them, y = H ln(n lift / (W + n w_s)).
class SeedStringWeight : public ::testing::TestWithParam<std::string> {};

TEST_P(SeedStringWeight, SettlesAtTheClosedFormWithTheStringsWeight) {
  SceneSpec spec = seed_scene();
  spec.balloons.count = 10;
  spec.strings.mass = 1.0;  // w_s = 0.4: W + n w_s = 8, n lift = 10: y = 10 ln(10 / 8) = 2.23
  const double expected = spec.air.scale_height * std::log(10.0 * spec.balloons.lift / (4.0 + 10 * 0.4));
  ASSERT_NEAR(forces::equilibrium_altitude(spec, 10), expected, 1e-12);
  std::unique_ptr<Backend> b = make_backend(GetParam());
  b->build(spec);
  for (int i = 0; i < 12000; ++i) b->step(spec.dt, Controls{});  // 200 s: it bobs a while
  WorldSnapshot snap;
  b->snapshot(snap);
  ASSERT_FALSE(b->stats().diverged);
  EXPECT_NEAR(snap.house_position.y, expected, 0.03 * expected);
  RecordProperty("altitude", std::to_string(snap.house_position.y));
  RecordProperty("closed_form", std::to_string(expected));
}

INSTANTIATE_TEST_SUITE_P(Backends, SeedStringWeight, ::testing::Values("custom", "bullet"));

TEST(LiftModel, AnUnknownModelIsRefusedByName) {
  SceneSpec s = up_scene();
  s.house.lift_model = "magic";
  try {
    validate_scene(s, "the scene");
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("house.lift_model"), std::string::npos) << e.what();
  }
}

TEST(LiftModel, StringsNoLiftCanCarryAreANoticeNotAnError) {
  SceneSpec s = small_up(0.0);
  EXPECT_TRUE(scene_notices(s).empty());
  // A balloon's net lift at the ground is 5 - 0.4 = 4.6; strings weighing 4.3 leave 24 x 0.3 =
  // 7.2 against the house's 8: valid, but it stays down, and says so.
  s.strings.mass = 4.3 / 0.4;
  validate_scene(s, "the scene");
  const std::vector<std::string> notices = scene_notices(s);
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("never leave the ground"), std::string::npos) << notices[0];
  EXPECT_NE(notices[0].find("strings.mass"), std::string::npos) << notices[0];
  std::unique_ptr<Backend> b = make_backend("custom");
  b->build(s);
  for (int i = 0; i < 600; ++i) b->step(s.dt, Controls{});
  WorldSnapshot snap;
  b->snapshot(snap);
  EXPECT_NEAR(snap.house_position.y, s.ground.height, 1e-6);
  // The same under the seed model, where the house carries the strings.
  SceneSpec seed = seed_scene();
  seed.strings.mass = 0.5;  // 5 x 0.2 = 1 more on a weight of 4 that 5 lift just carried
  EXPECT_EQ(scene_notices(seed).size(), 1u);
}

}  // namespace
}  // namespace lahaut
