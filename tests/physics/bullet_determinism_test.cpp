// Bullet backend, world management: same scene + seed + controls give the same state hash,
// another seed another one; build() rebuilds from scratch; live parameters act without a
// rebuild (wind, curtain and string springs, lift); a step's substeps are its ticks; a diverging
// world stops, says where, and still gives a finite snapshot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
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
  // A step of dt with 4 substeps is 4 Bullet ticks of dt / 4: the same state, bit for bit, as 4
  // steps of dt / 4 with one substep each (thrust held, so the per-step controls are the same).
  SceneSpec spec = seed_scene();
  spec.substeps = 4;
  Controls push;
  push.thrust = {spec.thrust.max, 0.0, 0.0};
  BulletBackend a;
  a.build(spec);
  for (int i = 0; i < 30; ++i) a.step(spec.dt, push);
  EXPECT_NEAR(a.time(), 30 * spec.dt, 1e-9);
  EXPECT_FALSE(a.stats().diverged);

  SceneSpec one = spec;
  one.substeps = 1;
  BulletBackend b;
  b.build(one);
  for (int i = 0; i < 120; ++i) b.step(spec.dt / 4, push);
  EXPECT_NEAR(b.time(), a.time(), 1e-9);
  EXPECT_EQ(a.state_hash(), b.state_hash()) << "4 substeps of dt/4 are not 4 ticks of dt/4";

  // And the ticks are really shorter: one tick of dt per step ends elsewhere.
  BulletBackend c;
  c.build(one);
  for (int i = 0; i < 30; ++i) c.step(spec.dt, push);
  EXPECT_NE(c.state_hash(), a.state_hash());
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

// The curtain's height from its top row to its lowest point, and its furthest point along +z.
struct CurtainShape {
  float drop = 0.0f, reach = -1e30f;
};
CurtainShape curtain_shape(const WorldSnapshot& snap) {
  CurtainShape c;
  const auto& pts = snap.curtains.at(0).points;
  float top = -1e30f, bottom = 1e30f;
  for (const auto& p : pts) {
    top = std::max(top, p.y);
    bottom = std::min(bottom, p.y);
    c.reach = std::max(c.reach, p.z);
  }
  c.drop = top - bottom;
  return c;
}

TEST(BulletParams, LiveWindAndCurtainParameters) {
  // The same still curtain, three ways on: live wind blows it along +z; live softer springs let
  // it hang longer under its own weight; unchanged parameters leave it as it was.
  SceneSpec spec = curtain_scene();
  spec.air.wind = {0.0, 0.0, 0.0};
  auto settled = [&] {
    auto b = std::make_unique<BulletBackend>();
    b->build(spec);
    for (int i = 0; i < 300; ++i) b->step(spec.dt, Controls{});
    return b;
  };
  auto after = [&](BulletBackend& b, const SceneSpec& live) {
    b.update_params(live);
    for (int i = 0; i < 300; ++i) b.step(spec.dt, Controls{});
    WorldSnapshot snap;
    b.snapshot(snap);
    EXPECT_FALSE(b.stats().diverged) << b.stats().divergence;
    return curtain_shape(snap);
  };
  auto still_backend = settled();
  WorldSnapshot snap;
  still_backend->snapshot(snap);
  const CurtainShape still = curtain_shape(snap);
  const CurtainShape unchanged = after(*still_backend, spec);
  EXPECT_NEAR(unchanged.reach, still.reach, 0.02f);
  EXPECT_NEAR(unchanged.drop, still.drop, 0.02f);

  SceneSpec windy = spec;
  windy.air.wind = {0.0, 0.0, 3.0};
  auto wind_backend = settled();
  const CurtainShape blown = after(*wind_backend, windy);
  EXPECT_GT(blown.reach, still.reach + 0.1f) << "live wind did not blow the curtain";

  SceneSpec soft = spec;
  soft.curtains.stiffness = soft.curtains.shear_stiffness = soft.curtains.bend_stiffness = 30.0;
  auto soft_backend = settled();
  const CurtainShape sagged = after(*soft_backend, soft);
  std::printf("curtain: still reach %.3f drop %.3f; unchanged %.3f %.3f; wind reach %.3f; soft drop %.3f\n",
              still.reach, still.drop, unchanged.reach, unchanged.drop, blown.reach, sagged.drop);
  EXPECT_GT(sagged.drop, unchanged.drop + 0.05f) << "live softer springs did not let the curtain hang longer";
}

TEST(BulletParams, LiveStringStiffness) {
  // Softer strings stretch more under the same load (their weight and their damping as the house
  // is pushed): the ropes' polyline gets longer once strings.stiffness drops live
  // (bullet_rope_test: a link gives about F / K).
  const SceneSpec spec = seed_scene();
  Controls push;
  push.thrust = {spec.thrust.max, 0.0, 0.0};
  auto rope_length = [](const WorldSnapshot& s) {
    double len = 0.0;
    for (size_t k = 0; k + 1 < s.string_offsets.size(); ++k)
      for (uint32_t i = s.string_offsets[k] + 1; i < s.string_offsets[k + 1]; ++i)
        len += glm::length(s.string_points[i] - s.string_points[i - 1]);
    return len;
  };
  BulletBackend stiff, soft;
  stiff.build(spec);
  soft.build(spec);
  SceneSpec live = spec;
  live.strings.stiffness = spec.strings.stiffness / 10;
  soft.update_params(live);
  stiff.update_params(spec);
  for (int i = 0; i < 180; ++i) {
    stiff.step(spec.dt, push);
    soft.step(spec.dt, push);
  }
  WorldSnapshot a, b;
  stiff.snapshot(a);
  soft.snapshot(b);
  std::printf("rope length, stiffness %g: %.4f; %g: %.4f\n", spec.strings.stiffness, rope_length(a),
              live.strings.stiffness, rope_length(b));
  EXPECT_GT(rope_length(b), rope_length(a) * 1.01);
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
