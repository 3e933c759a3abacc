// Bullet backend, the tuning (bullet_tuning.hpp): each choice made for speed keeps what is
// simulated. The lean soft-body solver is Bullet's to the bit; the tuned and the plain use of
// Bullet fly the same house; a packed canopy stays within the bounds; a hovering canopy
// falls asleep and wakes when the house is pushed; a third of a canopy released at once leaves,
// all of it, when its time is up.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bullet/bullet_backend.hpp"
#include "bullet/plain_bullet_backend.hpp"
#include "forces.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

void run(Backend& b, const SceneSpec& spec, double seconds, const Controls& c = {}) {
  const int steps = static_cast<int>(std::lround(seconds / spec.dt));
  for (int i = 0; i < steps; ++i) {
    b.step(spec.dt, c);
    ASSERT_FALSE(b.stats().diverged) << b.stats().divergence;
  }
}

SceneSpec canopy(int balloons) {
  SceneSpec spec = up_scene();
  spec.balloons.count = balloons;
  return spec;
}

TEST(BulletTuning, LeanSoftBodySolverIsBulletsToTheBit) {
  const SceneSpec spec = canopy(100);
  bullet::Tuning lean, stock;
  stock.lean_soft_solver = false;
  BulletBackend a(lean, "bullet"), b(stock, "bullet");
  a.build(spec);
  b.build(spec);
  for (int i = 0; i < 120; ++i) {
    a.step(spec.dt, Controls{});
    b.step(spec.dt, Controls{});
  }
  EXPECT_EQ(a.state_hash(), b.state_hash());
}

TEST(BulletTuning, TunedAndPlainFlyTheSameHouse) {
  const SceneSpec spec = canopy(250);  // lift 6.25 against a weight of 4
  BulletBackend tuned;
  PlainBulletBackend plain;
  EXPECT_EQ(plain.name(), "bullet-plain");
  tuned.build(spec);
  plain.build(spec);
  WorldSnapshot a, b;
  for (int k = 0; k < 4; ++k) {
    run(tuned, spec, 1.0);
    run(plain, spec, 1.0);
    tuned.snapshot(a);
    plain.snapshot(b);
    EXPECT_NEAR(a.house_position.y, b.house_position.y, 0.02 + 0.02 * b.house_position.y) << "t=" << k + 1;
  }
  EXPECT_GT(a.house_position.y, 1.0);  // it did lift off
}

TEST(BulletTuning, PackedCanopyWithinTheBounds) {
  // A thousand balloons on one chimney, flown: strings stretch under 2%, overlaps stay under 5%
  // of the radius (the bounds), on the tuned backend.
  const SceneSpec spec = canopy(1000);
  BulletBackend backend;
  backend.build(spec);
  double stretch = 0.0, overlap = 0.0;
  const int steps = 240;
  for (int i = 0; i < steps; ++i) {
    Controls c;
    if (i >= steps / 2) c.thrust = {spec.thrust.max, 0.0, 0.0};
    backend.step(spec.dt, c);
    const StepStats st = backend.stats();
    ASSERT_FALSE(st.diverged) << st.divergence;
    stretch = std::max(stretch, st.max_string_stretch);
    overlap = std::max(overlap, st.max_penetration_ratio);
  }
  EXPECT_GT(backend.stats().contacts, 500);  // packed indeed
  EXPECT_LT(stretch, 0.02);
  EXPECT_LT(overlap, 0.05);
  std::printf("1000 balloons, 4 s: max stretch %.4f %%, max overlap %.3f %% of the radius\n", 100 * stretch,
              100 * overlap);
}

TEST(BulletTuning, HoveringCanopySleepsAndWakesWhenPushed) {
  SceneSpec spec = seed_scene();
  spec.balloons.count = 10;
  BulletBackend backend;
  backend.build(spec);
  run(backend, spec, 60.0);  // settles at 10 ln(10 / 4) = 9.16
  int least_awake = backend.stats().strings_awake;
  for (int i = 0; i < 600 && least_awake > 0; ++i) {
    backend.step(spec.dt, Controls{});
    least_awake = std::min(least_awake, backend.stats().strings_awake);
  }
  EXPECT_EQ(least_awake, 0);  // all asleep, strings too
  WorldSnapshot snap;
  backend.snapshot(snap);
  EXPECT_NEAR(snap.house_position.y, forces::equilibrium_altitude(spec, 10), 0.1 * 9.16);
  const uint64_t asleep = backend.state_hash();
  backend.step(spec.dt, Controls{});
  EXPECT_EQ(backend.stats().strings_awake, 0);
  EXPECT_NE(backend.state_hash(), asleep);  // the house still moves (a little)

  Controls push;
  push.thrust = {spec.thrust.max, 0.0, 0.0};
  backend.step(spec.dt, push);
  EXPECT_EQ(backend.stats().strings_awake, 10);  // the motor woke them all
  run(backend, spec, 10.0, push);
  backend.snapshot(snap);
  EXPECT_GT(snap.house_position.x, 2.0);  // flew, balloons and all
  EXPECT_LT(backend.stats().max_string_stretch, 0.02);
}

TEST(BulletTuning, AThirdReleasedAtOnceLeavesTogether) {
  SceneSpec spec = canopy(300);
  spec.balloons.free_lifetime = 2.0;
  BulletBackend backend;
  backend.build(spec);
  run(backend, spec, 1.0);
  Controls release;
  release.release_balloons = 100;
  backend.step(spec.dt, release);
  EXPECT_EQ(backend.stats().balloons_attached, 200);
  EXPECT_EQ(backend.stats().balloons_free, 100);
  run(backend, spec, 2.0);
  EXPECT_EQ(backend.stats().balloons_free, 0);
  EXPECT_EQ(backend.stats().balloons_attached, 200);
  WorldSnapshot snap;
  backend.snapshot(snap);
  EXPECT_EQ(snap.balloons.size(), 200u);
  EXPECT_EQ(snap.string_offsets.size(), 201u);
  run(backend, spec, 1.0);  // and the world goes on without them
}

}  // namespace
}  // namespace lahaut
