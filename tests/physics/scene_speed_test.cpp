// The speed work's two scenes (docs/performance.md): `film_flight` (the film's canopy carried by
// a steady wind, its strings kept awake) and `stress` (Pixar's 125,000 balloons). Their shipped
// files are their registered builders, and their numbers do what the files say: the stress
// canopy holds its house where it starts (the tethers' closed form over its layout), and the
// flight drifts downwind, never faster than the wind, with its strings awake where film's sleep.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "balloon_factory.hpp"
#include "custom/custom_backend.hpp"
#include "forces.hpp"
#include "scene_keys.hpp"
#include "scene_test_support.hpp"
#include "scenes/scene_registry.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

TEST(SpeedScenes, EachShippedFileIsItsRegisteredScene) {
  for (const char* name : {"film_flight", "stress"}) {
    SCOPED_TRACE(name);
    const SceneEntry* e = find_scene(name);
    ASSERT_NE(e, nullptr);
    std::string diff;
    EXPECT_TRUE(scene_equal(load_scene_file(test::scene_asset(std::string(name) + ".toml")), e->build(), &diff))
        << "scenes differ at '" << diff << "'";
    EXPECT_NO_THROW(validate_scene(e->build(), name));
  }
}

// The layout alone (no backend: a backend's build of 125,000 balloons is minutes under
// AddressSanitizer): its balloons' lifts at their own heights hold the house's weight at the
// height it starts, within 2%, as film's do.
TEST(SpeedScenes, TheStressCanopyHoldsItsHouseWhereItStarts) {
  const SceneSpec s = stress_scene();
  EXPECT_EQ(s.balloons.count, 125000);
  BalloonFactory f(s);
  const std::vector<BalloonInit> b = f.initial();
  ASSERT_EQ(static_cast<int>(b.size()), s.balloons.count);
  EXPECT_EQ(f.growth(), 1.0) << "the ball holds its count without growing";
  std::vector<double> heights;
  heights.reserve(b.size());
  for (const BalloonInit& x : b) heights.push_back(x.position.y - s.house.position.y);
  EXPECT_NEAR(forces::tethers_equilibrium_altitude(s, heights), s.house.position.y, 0.02 * s.house.position.y);
}

// Ten seconds of each on the custom backend: the wind carries the flight's house downwind at
// about its speed, and the flight's strings stay awake, where film's, hovering still, begin to
// sleep.
TEST(SpeedScenes, TheFlightDriftsDownwindWithItsStringsAwake) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "600 film steps, minutes under AddressSanitizer: the release suite runs it";
#endif
  const auto run = [](const SceneSpec& s, double seconds) {
    CustomBackend b;
    b.build(s);
    const int steps = static_cast<int>(std::lround(seconds / s.dt));
    for (int i = 0; i < steps; ++i) {
      b.step(s.dt, Controls{});
      EXPECT_FALSE(b.stats().diverged) << s.name << " step " << i << ": " << b.stats().divergence;
    }
    WorldSnapshot snap;
    b.snapshot(snap);
    return std::pair{b.stats(), snap};
  };
  const SceneSpec flight = film_flight_scene(), film = film_scene();
  const auto [fs, fsnap] = run(flight, 10.0);
  const auto [hs, hsnap] = run(film, 10.0);
  // Carried at about the wind's speed: the canopy (drag 0.9 a balloon of mass 1) takes the
  // wind's speed within a second and tows the house (19,150, drag 5,100); the pair swings as a
  // damped pendulum, so the house overshoots the wind's speed a little before it settles at it
  // (in film's cloud 3.25 against 3 at 10 s, 24.6 drifted; under the ball it was 3.29), but it
  // cannot have gone farther than the air has.
  const double wind = flight.air.wind.x, t = 10.0;
  const double drift = fsnap.house_position.x - flight.house.position.x;
  std::printf("film_flight after %.0f s: drifted %.2f, house at %.2f units/s, %d strings awake (film's: %d)\n", t,
              drift, fsnap.house_velocity.x, fs.strings_awake, hs.strings_awake);
  EXPECT_GT(drift, 0.5 * wind * t);
  EXPECT_LT(drift, wind * t);
  EXPECT_NEAR(fsnap.house_velocity.x, wind, 0.2 * wind);
  EXPECT_NEAR(hsnap.house_velocity.x, 0.0, 0.01 * wind) << "film hovers where it is";
  EXPECT_GE(fs.strings_awake, 0.99 * flight.balloons.count);
  EXPECT_LT(hs.strings_awake, fs.strings_awake);
}

}  // namespace
}  // namespace lahaut
