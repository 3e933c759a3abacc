// Releasing balloons out of a packed canopy: the freed balloons turn upright and rise through
// the others without being shot out of the pile. (A free balloon's axis used to snap upright in
// one substep: its small sphere swung through its neighbours, the projection threw them apart,
// and the release step showed overlaps of 60% of a radius and twenty times the kinetic energy.)
#include <gtest/gtest.h>

#include <algorithm>

#include "custom/custom_backend.hpp"
#include "scenes/scenes.hpp"
#include "test_util.hpp"

namespace lahaut {
namespace {

TEST(CustomRelease, AThirdOfTheUpCanopyLetGoAtOnceStaysWithinTheOverlapBound) {
  const SceneSpec s = up_scene();
  CustomBackend b;
  b.build(s);
  test::run_for(b, 10.0, s.dt);  // lifted off and climbing, the canopy settled
  const StepStats before = b.stats();
  ASSERT_FALSE(before.diverged);
  ASSERT_LT(before.max_penetration_ratio, 0.05);
  const int released = (before.balloons_attached + 1) / 3;

  b.step(s.dt, test::release(released));
  const StepStats at = b.stats();
  EXPECT_EQ(at.balloons_attached, before.balloons_attached - released);
  EXPECT_EQ(at.balloons_free, released);
  // No energy from nowhere: in one step, buoyancy can give the freed balloons only a little of
  // their terminal speed (h (lift - weight) / m of it), so the total barely moves.
  EXPECT_LT(at.kinetic_energy, 1.25 * before.kinetic_energy);

  double worst = at.max_penetration_ratio;
  test::run_for(b, 2.0, s.dt, {}, [&](const Backend& w) { worst = std::max(worst, w.stats().max_penetration_ratio); });
  EXPECT_LT(worst, 0.05) << "the film-scale bound: overlaps under 5% of the smaller radius";
  EXPECT_FALSE(b.stats().diverged);
}

// `lahaut compare --scene up`'s flight: after a boost along +x at the thrust cap, a third of the
// canopy let go. The freed balloons rise through the tethered ones; the step is split while they
// are within the canopy's reach (CustomBackend::crossing_split), which keeps the overlaps under
// the bound (with one substep they reached 6.5%). Their strings, cut loose, hang from them
// without giving up any stored energy: in the first ten steps buoyancy gives the freed
// balloons only a little of their terminal speed, so the total barely moves (a zero-rest-length
// string cut loose snapped into its knot, and the total went from 1,540 to 6,940).
//
// The flight is the original's `up`, on the seed's lift model (house mass 10, drag 1, weightless
// strings, the seed's motor): the boost carries the whole canopy along at about 1 unit/s, and the strings hold most
// of its energy. (Under the tethers the canopy's drag holds the house nearly still in the boost,
// the total is 40, and the freed strings add about 37 to it in the first ten steps: noticed, in
// docs/physics.md, not yet understood.)
TEST(CustomRelease, AThirdLetGoAfterTheBoostStaysWithinTheBoundsAndGainsNoEnergy) {
  SceneSpec s = up_scene();
  s.house.lift_model = "seed";
  s.house.mass = 10.0;
  s.house.drag = 1.0;
  s.strings.mass = s.strings.drag = 0.0;
  s.thrust = seed_scene().thrust;
  CustomBackend b;
  b.build(s);
  test::run_for(b, 10.0, s.dt);
  test::run_for(b, 10.0, s.dt, test::thrust({s.thrust.max, 0.0, 0.0}));
  const StepStats before = b.stats();
  ASSERT_FALSE(before.diverged);
  b.step(s.dt, test::release((before.balloons_attached + 1) / 3));
  double worst = b.stats().max_penetration_ratio, ke_max = b.stats().kinetic_energy;
  for (int i = 0; i < 10; ++i) {
    b.step(s.dt, {});
    ke_max = std::max(ke_max, b.stats().kinetic_energy);
    worst = std::max(worst, b.stats().max_penetration_ratio);
  }
  EXPECT_LT(ke_max, 1.25 * before.kinetic_energy);
  test::run_for(b, 2.0, s.dt, {}, [&](const Backend& w) { worst = std::max(worst, w.stats().max_penetration_ratio); });
  EXPECT_LT(worst, 0.05) << "the film-scale bound: overlaps under 5% of the smaller radius";
  EXPECT_FALSE(b.stats().diverged);
}

TEST(CustomRelease, AFreeBalloonTurnsUprightGradually) {
  SceneSpec s = balloon_scene();
  s.air.wind = {3.0, 0.0, 0.0};  // the wind leans the tethered balloon along its string
  CustomBackend b;
  b.build(s);
  test::run_for(b, 5.0, s.dt);
  ASSERT_LT(b.balloons().u[0].y, 0.99) << "the balloon should lean in the wind";
  b.step(s.dt, test::release(1));
  const double lean = 1.0 - b.balloons().u[0].y;
  // It closes kUprightRate (3/s) of the way per second: after one more step of 1/60 s it is
  // still leaning by most of what it did, and after 3 s it is upright.
  b.step(s.dt, {});
  EXPECT_GT(1.0 - b.balloons().u[0].y, 0.5 * lean);
  test::run_for(b, 3.0, s.dt);
  EXPECT_GT(b.balloons().u[0].y, 0.999);
}

// The film's canopy, a third let go at once (issue 15: free balloons among free balloons get
// the same velocity treatment as tethered ones). 3,432 freed balloons rise out through the
// 6,865 still tied and through each other: from the release to the end the overlaps stay under
// the 5% bound (they reached 5.6% when two free balloons kept the approach that made their
// overlap).
TEST(CustomRelease, AThirdOfTheFilmCanopyLetGoStaysUnderTheBoundAmongEachOther) {
  const SceneSpec s = film_scene();
  CustomBackend b;
  b.build(s);
  test::run_for(b, 1.0, s.dt);
  const StepStats before = b.stats();
  ASSERT_FALSE(before.diverged);
  b.step(s.dt, test::release(before.balloons_attached / 3));
  double worst = b.stats().max_penetration_ratio;
  test::run_for(b, 4.0, s.dt, {}, [&](const Backend& w) { worst = std::max(worst, w.stats().max_penetration_ratio); });
  EXPECT_LT(worst, 0.05) << "the film-scale bound: overlaps under 5% of the smaller radius";
  EXPECT_FALSE(b.stats().diverged);
  RecordProperty("worst_overlap", std::to_string(worst));
}

}  // namespace
}  // namespace lahaut
