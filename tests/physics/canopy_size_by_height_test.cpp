// canopy.size_by_height (smaller balloons at the canopy's bottom, their lift following their
// volume) and the shaper's net force (canopy.hold is internal to the flying house and canopy),
// on both backends:
// - in a shape, each balloon's scale is the ratio's line at its height in the shape's bounds,
//   so the scales rise monotonically with height; in the strings' length-profile canopy too (the
//   layout's settling moves a balloon up a little after its scale is chosen, so there by layers);
// - the tethered house hovers where the balloons' lifts, each B (s / s_mean)^3 at its own
//   height, balance its weight (forces::tethers_equilibrium_altitude with the factors), not where
//   equal lifts would put it; under the seed model at H ln(lift sum_i f_i / W);
// - with a shape and a shaper (hold > 0) the house hovers where the same closed form says and
//   within a tight bound of where it does at hold 0; with the shape beside the anchor (the
//   shaper holds the canopy off its strings' vertical) the system does not drift: the house
//   takes the opposite of the shaper's pull, so what the tethers pass on of it nets out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "backend.hpp"
#include "balloon_factory.hpp"
#include "canopy_layout.hpp"
#include "canopy_shape.hpp"
#include "fidelity/fidelity_support.hpp"
#include "forces.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

// A box 2a x 2b x 2c centred at the origin, its 12 triangles wound outward.
std::vector<Vec3> box(double a, double b, double c) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.push_back({(i & 4) ? a : -a, (i & 2) ? b : -b, (i & 1) ? c : -c});
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  std::vector<Vec3> t;
  for (const auto& q : quads)
    for (const int k : {q[0], q[1], q[2], q[0], q[2], q[3]}) t.push_back(v[k]);
  return t;
}

// A small `up` with weightless strings (fidelity::small_up, as tether_lift_test's).
SceneSpec small_up() { return fidelity::small_up(0.0); }

// small_up in a cube of side `side` whose centre is `offset` from the chimney, with as many
// balloons as it holds (at most `most`), scales drawn in [1, scale_max].
SceneSpec in_cube(double side, const Vec3& offset, double ratio, int most, double scale_max = 1.2) {
  SceneSpec s = small_up();
  s.balloons.scale_min = 1.0;
  s.balloons.scale_max = scale_max;
  s.canopy.shape = "cube (made in the test)";
  s.canopy.triangles = box(1.0, 1.0, 1.0);
  s.canopy.size = side;
  s.canopy.offset = offset;
  s.canopy.size_by_height = ratio;
  // What it holds depends a little on which balloons are drawn (their count draws them): 95% of it.
  BalloonFactory f(s);
  const int holds = static_cast<int>(pack_canopy(s, *f.canopy(), f.initial_draws()).spots.size());
  s.balloons.count = std::min(static_cast<int>(0.95 * holds), most);
  return s;
}

TEST(SizeByHeight, InAShapeTheScaleIsTheRatiosLineAtEachBalloonsHeight) {
  // No drawn spread (the radius is then the scale), and as many balloons as the cube holds.
  const SceneSpec s = in_cube(3.0, {0.0, 5.0, 0.0}, 0.5, 1000, 1.0);
  ASSERT_GT(s.balloons.count, 20);
  BalloonFactory f(s);
  const std::vector<BalloonInit> out = f.initial();
  const CanopyShape& shape = *f.canopy();
  const double lo = s.house.position.y + shape.lo().y, hi = s.house.position.y + shape.hi().y;
  std::vector<std::pair<double, double>> by_y;
  for (const BalloonInit& b : out) {
    const double t = (b.position.y - lo) / (hi - lo);
    EXPECT_NEAR(b.radius, s.balloons.radius * (0.5 + 0.5 * t), 1e-12);
    EXPECT_NEAR(b.small_radius, b.radius * s.balloons.small_ratio, 1e-12);
    by_y.push_back({b.position.y, b.radius});
  }
  std::sort(by_y.begin(), by_y.end());
  for (size_t i = 1; i < by_y.size(); ++i) EXPECT_GE(by_y[i].second, by_y[i - 1].second);
  // The cube is filled from its top to near its bottom: the scales span most of [0.5, 1].
  EXPECT_LT(by_y.front().second, 0.7 * s.balloons.radius);
  EXPECT_GT(by_y.back().second, 0.95 * s.balloons.radius);
  // None overlaps another (the layout checks the scaled spheres).
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = i + 1; j < out.size(); ++j) {
      const Vec3 d = out[i].position - out[j].position;
      EXPECT_GE(std::sqrt(glm::dot(d, d)), out[i].radius + out[j].radius);
    }
}

TEST(SizeByHeight, TheLengthProfilesCanopyGrowsSmallerTowardItsBottom) {
  SceneSpec s = up_scene();  // 400 balloons in the strings' canopy
  s.balloons.scale_min = s.balloons.scale_max = 1.0;
  s.canopy.size_by_height = 0.5;
  BalloonFactory f(s);
  const std::vector<BalloonInit> out = f.initial();
  ASSERT_EQ(out.size(), 400u);
  EXPECT_EQ(f.placed_above(), 0);
  std::vector<std::pair<double, double>> by_y;
  for (const BalloonInit& b : out) {
    EXPECT_GE(b.radius, 0.5 * s.balloons.radius - 1e-12);
    EXPECT_LE(b.radius, s.balloons.radius + 1e-12);
    by_y.push_back({b.position.y, b.radius});
  }
  std::sort(by_y.begin(), by_y.end());
  // By layers of a fifth of the balloons: each layer's mean scale above the one below it.
  const size_t layer = by_y.size() / 5;
  double last = 0.0;
  for (size_t k = 0; k < 5; ++k) {
    double mean = 0.0;
    for (size_t i = k * layer; i < (k + 1) * layer; ++i) mean += by_y[i].second / s.balloons.radius;
    mean /= static_cast<double>(layer);
    std::printf("layer %zu: mean scale %.4f\n", k, mean);
    EXPECT_GT(mean, last + 0.005) << "layer " << k;
    last = mean;
  }
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = i + 1; j < out.size(); ++j) {
      const Vec3 d = out[i].position - out[j].position;
      ASSERT_GE(std::sqrt(glm::dot(d, d)), out[i].radius + out[j].radius - 1e-9);
    }
  // Off, the same draws keep their drawn size.
  s.canopy.size_by_height = 0.0;
  for (const BalloonInit& b : BalloonFactory(s).initial()) EXPECT_EQ(b.radius, s.balloons.radius);
}

struct Hover {
  double house_y = 0.0;
  double closed_form = 0.0;  // with each balloon's lift factor
  double equal_lifts = 0.0;  // as if every balloon lifted balloons.buoyancy
  double lift_units = 0.0;   // sum of the factors
  Vec3 house_v{0.0};
  Vec3 drift{0.0};  // the house's mean velocity over the last 20 s
  bool diverged = false;
};

Hover settle(const std::string& backend_name, const SceneSpec& spec, double seconds) {
  std::unique_ptr<Backend> b = make_backend(backend_name);
  b->build(spec);
  const int steps = static_cast<int>(std::lround(seconds / spec.dt));
  const int last = static_cast<int>(std::lround(20.0 / spec.dt));
  WorldSnapshot snap;
  Vec3 x0{0.0};
  for (int i = 0; i < steps; ++i) {
    if (i == steps - last) b->snapshot(snap), x0 = glm::dvec3(snap.house_position);
    b->step(spec.dt, Controls{});
  }
  b->snapshot(snap);
  Hover h;
  h.drift = (Vec3(glm::dvec3(snap.house_position)) - x0) / (last * spec.dt);
  h.house_y = snap.house_position.y;
  std::vector<double> heights, factors;
  for (const auto& balloon : snap.balloons)
    if (balloon.attached) {
      heights.push_back(balloon.position.y - snap.house_position.y);
      factors.push_back(forces::balloon_lift_factor(spec, balloon.radius));
      h.lift_units += factors.back();
    }
  h.closed_form = forces::tethers_equilibrium_altitude(spec, heights, factors);
  h.equal_lifts = forces::tethers_equilibrium_altitude(spec, heights);
  h.house_v = glm::dvec3(snap.house_velocity);
  h.diverged = b->stats().diverged;
  return h;
}

// An added balloon ("add") takes the scale of the height it is spawned at in the canopy as it is
// (its attached big spheres' lowest to highest centre), clamped: the same draws as with the key
// off, times height_scale there. Below the canopy (where spawn_height puts it) it is the bottom's
// size; halfway up, halfway along the ratio's line; with no canopy, its drawn size.
TEST(SizeByHeight, AnAddedBalloonTakesTheScaleOfWhereItIsSpawned) {
  SceneSpec on = small_up();
  on.canopy.size_by_height = 0.6;
  SceneSpec off = on;
  off.canopy.size_by_height = 0.0;
  const Vec3 house{0.0, 1.0, 0.0};
  const double anchor_y = house.y + on.house.chimney.y;
  // A canopy from 4 to 8 above the anchor, off to the side (the spawn spot stays free), and a
  // free balloon far above it, which is not the canopy.
  const std::vector<PlacedSphere> canopy = {{{40.0, anchor_y + 4.0, 0.0}, 0.3, true},
                                            {{42.0, anchor_y + 8.0, 0.0}, 0.3, true},
                                            {{40.0, anchor_y + 30.0, 0.0}, 0.3, false}};
  struct Case {
    double spawn_height, t;
  };
  for (const Case c : {Case{1.5, 0.0}, Case{6.0, 0.5}, Case{7.0, 0.75}, Case{12.0, 1.0}}) {
    SCOPED_TRACE(c.spawn_height);
    on.balloons.spawn_height = off.balloons.spawn_height = c.spawn_height;
    BalloonFactory a(off), b(on);
    const BalloonInit drawn = a.spawn(house, canopy), sized = b.spawn(house, canopy);
    const double m = 0.6 + 0.4 * c.t;
    EXPECT_NEAR(sized.radius, drawn.radius * m, 1e-12);
    EXPECT_NEAR(sized.small_radius, drawn.small_radius * m, 1e-12);
    EXPECT_NEAR(sized.offset, drawn.offset * m, 1e-12);
    EXPECT_EQ(sized.position, drawn.position);  // spawned at the same free spot
    EXPECT_EQ(b.rng_state(), a.rng_state());    // with the same draws
  }
  // No canopy (no attached balloon): the drawn size.
  BalloonFactory a(off), b(on);
  EXPECT_EQ(b.spawn(house, {}).radius, a.spawn(house, {}).radius);
}

class SizeByHeightFlight : public ::testing::TestWithParam<std::string> {};

// On both backends the add event spawns the factory's balloon: the size of the canopy's bottom
// (spawned below it), so it lifts the bottom's share (its lift factor is its radius's).
TEST_P(SizeByHeightFlight, AddedBalloonsAreTheSizeOfTheCanopysBottom) {
  SceneSpec spec = small_up();
  spec.canopy.size_by_height = 0.6;
  std::unique_ptr<Backend> b = make_backend(GetParam());
  b->build(spec);
  for (int i = 0; i < 30; ++i) b->step(spec.dt, Controls{});
  WorldSnapshot before;
  b->snapshot(before);
  Controls add;
  add.add_balloons = 1;
  b->step(spec.dt, add);
  WorldSnapshot after;
  b->snapshot(after);
  ASSERT_EQ(after.balloons.size(), before.balloons.size() + 1);
  const double r = after.balloons.back().radius;
  const BalloonSpec& bs = spec.balloons;
  // The drawn size (radius x [1, 1.2]) times the bottom's 0.6: below every drawn size.
  ASSERT_GT(0.6 * bs.scale_max, 0.0);
  ASSERT_LT(0.6 * bs.scale_max, bs.scale_min);
  EXPECT_GE(r, 0.6 * bs.radius * bs.scale_min - 1e-6);
  EXPECT_LE(r, 0.6 * bs.radius * bs.scale_max + 1e-6);
}


TEST_P(SizeByHeightFlight, TheHouseHoversWhereTheBalloonsVolumesLiftIt) {
  SceneSpec spec = small_up();
  spec.canopy.size_by_height = 0.6;
  spec.house.mass = 12.0;  // the smaller bottom balloons lift less
  const Hover h = settle(GetParam(), spec, 120.0);
  ASSERT_FALSE(h.diverged);
  ASSERT_LT(std::sqrt(glm::dot(h.house_v, h.house_v)), 1e-3) << "not settled";
  EXPECT_GT(h.house_y, 2.0);
  EXPECT_NEAR(h.house_y, h.closed_form, 0.01 * h.closed_form);
  // The lift is stated: sum_i (s_i / s_mean)^3 balloons' worth, less than the count here, and
  // equal lifts would put the house measurably higher.
  EXPECT_LT(h.lift_units, 0.9 * spec.balloons.count);
  EXPECT_GT(h.equal_lifts, h.closed_form + 1.0);
  RecordProperty("altitude", std::to_string(h.house_y));
  RecordProperty("closed_form", std::to_string(h.closed_form));
  RecordProperty("lift_units", std::to_string(h.lift_units));
}

TEST_P(SizeByHeightFlight, UnderTheSeedModelTheLiftIsTheFactorsSum) {
  SceneSpec spec = seed_scene();
  spec.balloons.count = 10;
  spec.canopy.size_by_height = 0.7;
  std::unique_ptr<Backend> b = make_backend(GetParam());
  b->build(spec);
  for (int i = 0; i < 12000; ++i) b->step(spec.dt, Controls{});  // 200 s: it bobs a while
  WorldSnapshot snap;
  b->snapshot(snap);
  ASSERT_FALSE(b->stats().diverged);
  double units = 0.0;
  for (const auto& balloon : snap.balloons)
    units += forces::balloon_lift_factor(spec, balloon.radius);
  ASSERT_LT(units, 9.5);  // smaller balloons: less than the 10 of equal ones
  const double expected = forces::equilibrium_altitude(spec, 10, units);
  ASSERT_NEAR(expected, spec.air.scale_height * std::log(units * spec.balloons.lift / 4.0), 1e-12);
  EXPECT_NEAR(snap.house_position.y, expected, 0.03 * expected);
  EXPECT_LT(snap.house_position.y, forces::equilibrium_altitude(spec, 10) - 0.3);
  RecordProperty("altitude", std::to_string(snap.house_position.y));
  RecordProperty("closed_form", std::to_string(expected));
}

// The shaper is internal: at hold 300 the house hovers where the closed form over the balloons'
// heights says, and where it hovers at hold 0 within a tight bound.
TEST_P(SizeByHeightFlight, TheShaperDoesNotFlyTheHouse) {
  const SceneSpec free = in_cube(3.0, {0.0, 5.0, 0.0}, 0.0, 24);
  SceneSpec held = free;
  held.canopy.hold = 300.0;
  const Hover a = settle(GetParam(), free, 120.0);
  const Hover b = settle(GetParam(), held, 120.0);
  std::printf(
      "%s: hold 0 y %.5f closed %.5f v %.2e; hold 300 y %.5f closed %.5f v %.2e drift %.2e\n",
      GetParam().c_str(), a.house_y, a.closed_form, glm::length(glm::dvec3(a.house_v)), b.house_y,
      b.closed_form, glm::length(glm::dvec3(b.house_v)), glm::length(glm::dvec3(b.drift)));
  ASSERT_FALSE(a.diverged || b.diverged);
  // Settled (its mean velocity over the last 20 s), but for the shaper's flicker at the core's
  // edge, which moves it by up to 0.02 L/s at any one step. (With the shaper's net force passed
  // on to the house, it hovered 8% lower: 8.82 on custom, 8.65 on Bullet, against 9.58 at hold 0.)
  ASSERT_LT(glm::length(glm::dvec3(b.drift)), 5e-3) << "not settled";
  EXPECT_NEAR(b.house_y, b.closed_form, 0.002 * b.closed_form);
  EXPECT_NEAR(b.house_y, a.house_y, 0.005 * a.house_y);
  RecordProperty("altitude_hold_0", std::to_string(a.house_y));
  RecordProperty("altitude_hold_300", std::to_string(b.house_y));
  RecordProperty("closed_form_hold_300", std::to_string(b.closed_form));
}

// A cube beside the anchor: the shaper holds the canopy off its strings' vertical. Were its net
// force passed on, it would pull the whole system sideways and the house would drift at that
// force over the drags; internal, the system comes to rest.
TEST_P(SizeByHeightFlight, AShapeBesideTheAnchorDoesNotDragTheHouseAlong) {
  SceneSpec spec = in_cube(3.0, {2.5, 5.0, 0.0}, 0.0, 24);
  spec.canopy.hold = 300.0;
  spec.house.position = {0.0, 6.0, 0.0};  // in the air: no friction holds it
  const Hover h = settle(GetParam(), spec, 90.0);
  std::printf("%s: v %.2e %.2e %.2e drift %.2e %.2e %.2e\n", GetParam().c_str(), h.house_v.x,
              h.house_v.y, h.house_v.z, h.drift.x, h.drift.y, h.drift.z);
  ASSERT_FALSE(h.diverged);
  // Its mean velocity over the last 20 s (it still sways a little): with the shaper's net force
  // passed on it drifted at 0.21 (custom) and 0.19 (Bullet), and sank to the ground.
  EXPECT_LT(glm::length(glm::dvec3(h.drift)), 1e-2);
  EXPECT_GT(h.house_y, 3.0);
  RecordProperty("house_vx", std::to_string(h.house_v.x));
}

// Larger balloons at the bottom (ratio 2) lift `up` about six times as much: it climbs fast, and
// the soundness watch, whose bounds take the largest balloon's lift, does not call that a
// divergence (with the mean balloon's rise speed it did, at 1.75 s).
TEST(SizeByHeight, LargerBottomBalloonsLiftTheHouseFastAndSoundly) {
  SceneSpec spec = up_scene();
  spec.canopy.size_by_height = 2.0;
  std::unique_ptr<Backend> b = make_backend("custom");
  b->build(spec);
  for (int i = 0; i < 600; ++i) b->step(spec.dt, Controls{});
  WorldSnapshot snap;
  b->snapshot(snap);
  EXPECT_FALSE(b->stats().diverged) << b->stats().divergence;
  EXPECT_GT(snap.house_position.y, 15.0);  // up hovers at 9.16 with equal balloons
  EXPECT_LT(b->stats().max_penetration_ratio, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Backends, SizeByHeightFlight, ::testing::Values("custom", "bullet"));

}  // namespace
}  // namespace lahaut
