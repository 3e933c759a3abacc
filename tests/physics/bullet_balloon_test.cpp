// Bullet backend, balloons: terminal velocity of a free balloon, tethers that hold, balloons that
// lean along their strings, release (and removal later), add.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "balloon_factory.hpp"
#include "bullet/bullet_backend.hpp"
#include "forces.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

glm::vec3 balloon_axis(const BalloonView& b) { return b.orientation * glm::vec3(0.0f, 1.0f, 0.0f); }

void run(BulletBackend& backend, const SceneSpec& spec, double seconds, const Controls& c = {}) {
  const int steps = static_cast<int>(std::lround(seconds / spec.dt));
  for (int i = 0; i < steps; ++i) backend.step(spec.dt, c);
}

TEST(BulletBalloon, FreeBalloonReachesTerminalVelocity) {
  SceneSpec spec = balloon_scene();
  spec.air.scale_height = 0.0;  // uniform air: one terminal velocity
  spec.balloons.free_lifetime = 60.0;
  BulletBackend backend;
  backend.build(spec);
  WorldSnapshot snap;
  backend.snapshot(snap);
  const double x0 = snap.balloons[0].position.x;
  Controls release;
  release.release_balloons = 1;
  backend.step(spec.dt, release);
  ASSERT_EQ(backend.stats().balloons_free, 1);
  run(backend, spec, 8.0);  // eight time constants m / drag
  backend.snapshot(snap);
  ASSERT_EQ(snap.balloons.size(), 1u);
  EXPECT_FALSE(snap.balloons[0].attached);
  const double expected = (spec.balloons.buoyancy - spec.balloons.mass * std::abs(spec.gravity.y)) /
                          spec.balloons.drag;  // 5.11
  // The balloon's velocity is not in the snapshot: measure it over one second.
  const double y0 = snap.balloons[0].position.y;
  run(backend, spec, 1.0);
  backend.snapshot(snap);
  const double v = snap.balloons[0].position.y - y0;
  EXPECT_NEAR(v, expected, 0.02 * expected);
  EXPECT_NEAR(snap.balloons[0].position.x, x0, 0.5);  // straight up, no wind
}

TEST(BulletBalloon, WindCarriesAFreeBalloon) {
  SceneSpec spec = balloon_scene();
  spec.air.scale_height = 0.0;
  spec.air.wind = {2.0, 0.0, 0.0};
  spec.balloons.free_lifetime = 60.0;
  BulletBackend backend;
  backend.build(spec);
  Controls release;
  release.release_balloons = 1;
  backend.step(spec.dt, release);
  run(backend, spec, 8.0);
  WorldSnapshot a, b;
  backend.snapshot(a);
  run(backend, spec, 1.0);
  backend.snapshot(b);
  EXPECT_NEAR(b.balloons[0].position.x - a.balloons[0].position.x, 2.0,
              0.05);  // drifts at the wind's speed
}

TEST(BulletBalloon, TethersHoldWhileTheHouseIsFlown) {
  SceneSpec spec = seed_scene();
  spec.balloons.count = 10;
  BalloonFactory factory(spec);
  const std::vector<BalloonInit> inits = factory.initial();
  BulletBackend backend;
  backend.build(spec);
  WorldSnapshot snap;
  double worst_centre = 0.0, worst_stretch = 0.0;
  const int steps = 45 * 60;
  for (int i = 0; i < steps; ++i) {
    Controls c;
    const int phase = (i / 300) % 4;  // fly a square, five seconds a side, at full thrust
    const double t = spec.thrust.max;
    c.thrust = phase == 0   ? Vec3{t, 0, 0}
               : phase == 1 ? Vec3{0, 0, t}
               : phase == 2 ? Vec3{-t, 0, 0}
                            : Vec3{0, 0, -t};
    backend.step(spec.dt, c);
    ASSERT_FALSE(backend.stats().diverged) << backend.stats().divergence;
    worst_stretch = std::max(worst_stretch, backend.stats().max_string_stretch);
    backend.snapshot(snap);
    for (size_t k = 0; k < snap.balloons.size(); ++k) {
      const glm::vec3 anchor = snap.house_position + glm::vec3(inits[k].anchor);
      const double d = glm::length(snap.balloons[k].position - anchor);
      worst_centre = std::max(worst_centre, d / inits[k].reach() - 1.0);
    }
  }
  EXPECT_GT(glm::length(snap.house_velocity), 0.1);  // it did fly
  EXPECT_LT(worst_centre, 1e-4);                     // centre within reach
  EXPECT_LT(worst_stretch, 0.03);                    // knot within the string length, give or take
  RecordProperty("max_string_stretch", std::to_string(worst_stretch));
}

TEST(BulletBalloon, BalloonsLeanAlongTheirStrings) {
  SceneSpec spec = balloon_scene();
  spec.air.wind = {4.0, 0.0, 0.0};  // blows the balloon well off the vertical
  BulletBackend backend;
  backend.build(spec);
  run(backend, spec, 15.0);
  WorldSnapshot snap;
  backend.snapshot(snap);
  const BalloonView& b = snap.balloons[0];
  const glm::vec3 anchor = snap.house_position + glm::vec3(spec.house.chimney);
  const glm::vec3 string_dir = glm::normalize(b.position - anchor);
  const double tilt = std::acos(std::clamp(static_cast<double>(string_dir.y), -1.0, 1.0));
  EXPECT_GT(tilt, 0.4);  // the string is well off the vertical...
  const double misalign =
      std::acos(std::clamp(static_cast<double>(glm::dot(balloon_axis(b), string_dir)), -1.0, 1.0));
  EXPECT_LT(misalign, 5.0 * 3.14159265 / 180.0);  // ...and the balloon's axis follows it
  // Equilibrium of buoyancy, weight and drag: tan(tilt) = drag * wind / (buoyancy - m g).
  const double expected = std::atan(spec.balloons.drag * 4.0 /
                                    (forces::balloon_buoyancy(spec, b.position.y).y -
                                     spec.balloons.mass * std::abs(spec.gravity.y)));
  EXPECT_NEAR(tilt, expected, 0.05);
}

TEST(BulletBalloon, ReleaseFreesTheLastAttachedAndRemovesItLater) {
  SceneSpec spec = seed_scene();
  BulletBackend backend;
  backend.build(spec);
  run(backend, spec, 1.0);
  WorldSnapshot before;
  backend.snapshot(before);
  Controls release;
  release.release_balloons = 1;
  const double released_at = backend.time();  // released as this step begins
  backend.step(spec.dt, release);
  EXPECT_EQ(backend.stats().balloons_attached, 4);
  EXPECT_EQ(backend.stats().balloons_free, 1);
  WorldSnapshot snap;
  backend.snapshot(snap);
  ASSERT_EQ(snap.balloons.size(), 5u);
  EXPECT_FALSE(snap.balloons[4].attached);  // the most recently attached one
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(snap.balloons[k].attached);
  EXPECT_EQ(snap.balloons[4].color, before.balloons[4].color);

  // Flies away, string and all, beyond its old tether's reach.
  while (backend.time() < released_at + spec.balloons.free_lifetime - 0.5 * spec.dt) {
    ASSERT_EQ(backend.stats().balloons_free, 1) << "removed early at t=" << backend.time();
    backend.step(spec.dt, Controls{});
  }
  EXPECT_EQ(backend.stats().balloons_free, 0);
  EXPECT_EQ(backend.stats().balloons_attached, 4);
  backend.snapshot(snap);
  EXPECT_EQ(snap.balloons.size(), 4u);
  EXPECT_EQ(snap.string_offsets.size(), 5u);
}

TEST(BulletBalloon, ReleasedBalloonFliesAwayAndStopsLifting) {
  SceneSpec spec = seed_scene();
  spec.balloons.free_lifetime = 30.0;
  BulletBackend backend;
  backend.build(spec);
  Controls release;
  release.release_balloons = 1;
  backend.step(spec.dt, release);
  run(backend, spec, 10.0);
  WorldSnapshot snap;
  backend.snapshot(snap);
  const glm::vec3 chimney = snap.house_position + glm::vec3(spec.house.chimney);
  // Thinner air higher up: it floats up toward where buoyancy = weight, 10 ln(5 / 0.4) = 25 up.
  EXPECT_GT(glm::length(snap.balloons[4].position - chimney), 12.0);  // far beyond its old reach
  // The freed string hangs from the balloon: its far end is no longer at the chimney (the balloon
  // is some 13 up by now and the string, about 4 long, hangs below it).
  const glm::vec3 first = snap.string_points[snap.string_offsets[4]];
  EXPECT_GT(glm::length(first - chimney), 6.0);
  EXPECT_NEAR(snap.house_position.y, 0.0, 0.02);  // four balloons do not lift the house
}

TEST(BulletBalloon, AddSpawnsTheFactorysNextBalloonAtTheChimney) {
  SceneSpec spec = seed_scene();
  BalloonFactory factory(spec);
  factory.initial();
  const BalloonInit expected = factory.spawn(spec.house.position);
  BulletBackend backend;
  backend.build(spec);
  Controls add;
  add.add_balloons = 1;
  backend.step(spec.dt, add);
  EXPECT_EQ(backend.stats().balloons_attached, 6);
  WorldSnapshot snap;
  backend.snapshot(snap);
  ASSERT_EQ(snap.balloons.size(), 6u);
  const BalloonView& b = snap.balloons[5];
  EXPECT_TRUE(b.attached);
  EXPECT_FLOAT_EQ(b.radius, static_cast<float>(expected.radius));
  EXPECT_EQ(b.color, glm::vec3(expected.color));
  EXPECT_LT(glm::length(b.position - glm::vec3(expected.position)),
            0.05f);  // one step from the spawn point
  EXPECT_EQ(snap.string_offsets.back() - snap.string_offsets[5],
            static_cast<uint32_t>(spec.strings.particles));

  // Six balloons carry the house to their own equilibrium.
  run(backend, spec, 60.0);
  backend.snapshot(snap);
  const double y6 = forces::equilibrium_altitude(spec, 6);
  EXPECT_NEAR(snap.house_position.y, y6, 0.1 * y6);
}

TEST(BulletBalloon, AddStopsAtCapacity) {
  SceneSpec spec = seed_scene();
  spec.balloons.capacity = 7;
  BulletBackend backend;
  backend.build(spec);
  Controls add;
  add.add_balloons = 5;
  backend.step(spec.dt, add);
  EXPECT_EQ(backend.stats().balloons_attached, 7);
}

}  // namespace
}  // namespace lahaut
