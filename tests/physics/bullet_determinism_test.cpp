// Bullet backend, world management: same scene + seed + controls give the same state hash,
// another seed another one; build() rebuilds from scratch; live parameters act without a
// rebuild; a diverging world stops, says where, and still gives a finite snapshot.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bullet/bullet_backend.hpp"
#include "forces.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

// A scripted flight that exercises thrust, add and release.
Controls script(int step, const SceneSpec& spec) {
  Controls c;
  c.thrust = {step < 120 ? spec.thrust.max : -spec.thrust.max, 0.0, 0.4};
  if (step == 30) c.add_balloons = 2;
  if (step == 90) c.release_balloons = 1;
  return c;
}

std::vector<uint64_t> hashes(BulletBackend& backend, const SceneSpec& spec, int steps) {
  std::vector<uint64_t> out;
  for (int i = 0; i < steps; ++i) {
    backend.step(spec.dt, script(i, spec));
    if (i % 20 == 19) out.push_back(backend.state_hash());
  }
  return out;
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

TEST(BulletDeterminism, SameSceneSeedAndControlsSameHash) {
  const SceneSpec spec = seed_scene();
  BulletBackend a, b;
  a.build(spec);
  b.build(spec);
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_EQ(hashes(a, spec, 240), hashes(b, spec, 240));
}

TEST(BulletDeterminism, AnotherSeedAnotherHash) {
  SceneSpec spec = seed_scene();
  BulletBackend a, b;
  a.build(spec);
  spec.seed = 2;
  b.build(spec);
  EXPECT_NE(a.state_hash(), b.state_hash());
  a.step(spec.dt, Controls{});
  b.step(spec.dt, Controls{});
  EXPECT_NE(a.state_hash(), b.state_hash());
}

TEST(BulletDeterminism, TheHashSeesTheState) {
  const SceneSpec spec = seed_scene();
  BulletBackend a;
  a.build(spec);
  const uint64_t h0 = a.state_hash();
  a.step(spec.dt, Controls{});
  EXPECT_NE(h0, a.state_hash());
}

TEST(BulletDeterminism, RebuildStartsAfresh) {
  SceneSpec spec = seed_scene();
  BulletBackend fresh;
  fresh.build(spec);
  const std::vector<uint64_t> expected = hashes(fresh, spec, 200);

  BulletBackend reused;
  SceneSpec other = curtain_scene();
  reused.build(other);
  for (int i = 0; i < 50; ++i) reused.step(other.dt, Controls{});
  for (int round = 0; round < 3; ++round) {
    reused.build(spec);
    EXPECT_DOUBLE_EQ(reused.time(), 0.0);
    EXPECT_EQ(hashes(reused, spec, 200), expected) << "round " << round;
  }
}

TEST(BulletDeterminism, StepBeforeBuildIsHarmless) {
  BulletBackend backend;
  backend.step(1.0 / 60.0, Controls{});
  WorldSnapshot snap;
  backend.snapshot(snap);
  EXPECT_TRUE(snap.balloons.empty());
  EXPECT_EQ(backend.state_hash(), 0u);
}

TEST(BulletDeterminism, SubstepsAreTicks) {
  SceneSpec spec = seed_scene();
  spec.substeps = 4;
  BulletBackend a;
  a.build(spec);
  for (int i = 0; i < 30; ++i) a.step(spec.dt, Controls{});
  EXPECT_NEAR(a.time(), 30 * spec.dt, 1e-9);
  EXPECT_FALSE(a.stats().diverged);
}

TEST(BulletParams, LiveLiftMovesTheEquilibrium) {
  SceneSpec spec = seed_scene();
  BulletBackend backend;
  backend.build(spec);
  for (int i = 0; i < 120; ++i) backend.step(spec.dt, Controls{});
  SceneSpec live = spec;
  live.balloons.lift = 2.0;
  live.balloons.count = 50;  // counts are not live: ignored
  backend.update_params(live);
  EXPECT_EQ(backend.stats().balloons_attached, 5);
  for (int i = 0; i < 60 * 60; ++i) backend.step(spec.dt, Controls{});
  WorldSnapshot snap;
  backend.snapshot(snap);
  const double expected = forces::equilibrium_altitude(live, 5);  // 10 ln(10/4) = 9.16
  EXPECT_NEAR(snap.house_position.y, expected, 0.1 * expected);
  EXPECT_EQ(snap.balloons.size(), 5u);
}

TEST(BulletParams, LiveWindAndCurtainParameters) {
  SceneSpec spec = curtain_scene();
  spec.air.wind = {0.0, 0.0, 0.0};
  BulletBackend backend;
  backend.build(spec);
  for (int i = 0; i < 300; ++i) backend.step(spec.dt, Controls{});
  WorldSnapshot snap;
  backend.snapshot(snap);
  const float still = snap.curtains[0].points.back().z;
  SceneSpec live = spec;
  live.air.wind = {0.0, 0.0, 3.0};
  live.curtains.stiffness = 100.0;
  live.strings.stiffness = 50.0;
  backend.update_params(live);
  for (int i = 0; i < 300; ++i) backend.step(spec.dt, Controls{});
  backend.snapshot(snap);
  EXPECT_GT(snap.curtains[0].points.back().z, still + 0.1f);
}

TEST(BulletDivergence, StopsNamesThePartAndKeepsTheSnapshotFinite) {
  SceneSpec spec = seed_scene();
  spec.balloons.buoyancy = 1e30;  // absurd: the balloons leave at once
  BulletBackend backend;
  backend.build(spec);
  for (int i = 0; i < 10; ++i) backend.step(spec.dt, Controls{});
  const StepStats st = backend.stats();
  ASSERT_TRUE(st.diverged);
  EXPECT_NE(st.divergence.find("balloon"), std::string::npos) << st.divergence;
  const double t = backend.time();
  backend.step(spec.dt, Controls{});
  EXPECT_DOUBLE_EQ(backend.time(), t);  // stepping stopped
  WorldSnapshot snap;
  backend.snapshot(snap);
  EXPECT_TRUE(finite(snap.house_position));
  for (const auto& b : snap.balloons) {
    EXPECT_TRUE(finite(b.position));
    EXPECT_TRUE(std::isfinite(b.orientation.w) && std::isfinite(b.orientation.x));
  }
  for (const auto& p : snap.string_points) EXPECT_TRUE(finite(p));
  for (const auto& c : snap.curtains)
    for (const auto& p : c.points) EXPECT_TRUE(finite(p));
}

}  // namespace
}  // namespace lahaut
