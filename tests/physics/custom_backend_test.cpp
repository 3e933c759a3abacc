// The custom solver as the rest of Lahaut sees it: through the Backend interface. Determinism
// (state hash), the snapshot's shape, divergence handling, live parameters and statistics.
#include "custom/custom_backend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "physics/test_util.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

// A scripted run touching every part: adds, releases (and a removal), thrust.
uint64_t scripted_run(const SceneSpec& s) {
  std::unique_ptr<Backend> b = std::make_unique<CustomBackend>();
  b->build(s);
  for (int i = 0; i < 500; ++i) {
    Controls c;
    if (i == 10) c.add_balloons = 3;
    if (i == 40) c.release_balloons = 2;
    if (i > 100 && i < 300) c.thrust = {0.4, 0.0, -0.4};
    b->step(s.dt, c);
  }
  EXPECT_EQ(b->stats().balloons_free, 0) << "the released ones left after 5 s";
  return b->state_hash();
}

TEST(CustomBackend, SameSceneSeedAndControlsGiveTheSameHash) {
  const SceneSpec s = seed_scene();
  const uint64_t a = scripted_run(s), b = scripted_run(s);
  EXPECT_EQ(a, b);
  SceneSpec other = s;
  other.seed = s.seed + 1;
  EXPECT_NE(scripted_run(other), a);
}

TEST(CustomBackend, RebuildStartsOverExactly) {
  const SceneSpec s = seed_scene();
  CustomBackend b;
  b.build(s);
  const uint64_t fresh = b.state_hash();
  test::run_for(b, 1.0, s.dt, test::add(1));
  EXPECT_NE(b.state_hash(), fresh);
  b.build(s);
  EXPECT_EQ(b.state_hash(), fresh);
  EXPECT_EQ(b.time(), 0.0);
}

TEST(CustomBackend, SnapshotDescribesTheWorld) {
  const SceneSpec s = seed_scene();
  CustomBackend b;
  b.build(s);
  test::run_for(b, 30.0, s.dt);
  WorldSnapshot snap;
  for (int pass = 0; pass < 2; ++pass) b.snapshot(snap);  // a reused snapshot is cleared first
  EXPECT_DOUBLE_EQ(snap.time, b.time());
  EXPECT_NEAR(snap.house_position.y, b.house().p.y, 1e-6);
  EXPECT_EQ(snap.house_size, glm::vec3(s.house.size));
  ASSERT_EQ(snap.balloons.size(), 5u);
  ASSERT_EQ(snap.string_offsets.size(), 6u);
  EXPECT_EQ(snap.string_offsets.back(), snap.string_points.size());
  for (int i = 0; i < 5; ++i) {
    const uint32_t len = snap.string_offsets[i + 1] - snap.string_offsets[i];
    EXPECT_EQ(len, b.strings().awake[i] ? 10u : 2u);
    const BalloonView& v = snap.balloons[i];
    EXPECT_TRUE(v.attached);
    // The orientation turns +y onto the balloon's axis, from its anchor through its centre.
    const glm::vec3 axis = v.orientation * glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::vec3 expected =
        glm::normalize(v.position - glm::vec3(b.balloons().anchor_world(i, b.house().p)));
    EXPECT_NEAR(glm::length(axis - expected), 0.0f, 1e-4f);
    EXPECT_NEAR(glm::length(glm::dot(v.orientation, v.orientation)), 1.0f, 1e-5f);
    EXPECT_FLOAT_EQ(v.radius, float(b.balloons().radius[i]));
    EXPECT_FLOAT_EQ(v.small_radius, float(b.balloons().small_radius[i]));
    EXPECT_FLOAT_EQ(v.offset, float(b.balloons().offset[i]));
    // Each string runs from the chimney to its balloon's knot.
    EXPECT_NEAR(glm::length(snap.string_points[snap.string_offsets[i]] -
                            glm::vec3(b.house().p + s.house.chimney)),
                0.0f, 1e-4f);
    EXPECT_NEAR(glm::length(snap.string_points[snap.string_offsets[i + 1] - 1] -
                            glm::vec3(b.balloons().knot(i))),
                0.0f, 1e-4f);
  }
  ASSERT_EQ(snap.curtains.size(), 2u);
  EXPECT_EQ(snap.curtains[0].rows, 12);
  EXPECT_EQ(snap.curtains[0].points.size(), 144u);
}

TEST(CustomBackend, QuaternionOfAFallenBalloonStillMapsUpOntoItsAxis) {
  SceneSpec s = balloon_scene();
  s.balloons.buoyancy = 0.0;  // heavy: it hangs below its anchor, axis pointing down
  CustomBackend b;
  b.build(s);
  // The layout puts it straight above its anchor, where it would fall onto the roof: tip it
  // out over the side first.
  const Vec3 anchor = b.balloons().anchor_world(0, b.house().p);
  b.balloons().p[0] = anchor + b.balloons().reach[0] * Vec3{-std::sin(1.0), std::cos(1.0), 0.0};
  // Its string is laid anew from the anchor to the moved knot, as build() lays it: a string left
  // where it was would hold the jump as stretch, and the soundness watch would rightly call the
  // speed it gives energy from nowhere.
  b.strings().reset(s.strings, b.balloons().capacity());
  b.strings().add(anchor, b.balloons().knot(0), Vec3{0.0}, Vec3{0.0});
  test::run_for(b, 20.0, s.dt);
  ASSERT_FALSE(b.stats().diverged) << b.stats().divergence;
  WorldSnapshot snap;
  b.snapshot(snap);
  const glm::vec3 axis = snap.balloons[0].orientation * glm::vec3(0.0f, 1.0f, 0.0f);
  EXPECT_NEAR(glm::length(axis - glm::vec3(b.balloons().u[0])), 0.0f, 1e-4f);
  EXPECT_LT(axis.y, -0.5f);
}

TEST(CustomBackend, DivergenceIsReportedByPartAndFreezesTheState) {
  SceneSpec s = curtain_scene();
  s.curtains.stiffness = 1e7;  // explicit curtain springs far beyond their stable step
  CustomBackend b;
  b.build(s);
  for (int i = 0; i < 200 && !b.stats().diverged; ++i) b.step(s.dt, {});
  ASSERT_TRUE(b.stats().diverged);
  EXPECT_NE(b.stats().divergence.find("curtain 0"), std::string::npos) << b.stats().divergence;
  EXPECT_NE(b.stats().divergence.find("step"), std::string::npos) << b.stats().divergence;
  const uint64_t frozen = b.state_hash();
  const double t = b.time();
  b.step(s.dt, test::add(3));
  EXPECT_EQ(b.state_hash(), frozen);
  EXPECT_EQ(b.time(), t);
  WorldSnapshot snap;
  b.snapshot(snap);
  for (const auto& c : snap.curtains)
    for (const glm::vec3& p : c.points)
      EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

TEST(CustomBackend, UpdateParamsChangesLiftWithoutRebuilding) {
  SceneSpec s = seed_scene();
  s.balloons.count = 10;
  CustomBackend b;
  b.build(s);
  test::run_for(b, 30.0, s.dt);
  ASSERT_GT(b.house().p.y, 4.0);
  const int balloons = b.balloons().size();
  SceneSpec weaker = s;
  weaker.balloons.lift = 0.35;  // 10 x 0.35 < 4: it comes down
  weaker.balloons.count = 99;   // counts are ignored
  b.update_params(weaker);
  test::run_for(b, 40.0, s.dt);
  EXPECT_EQ(b.balloons().size(), balloons);
  EXPECT_DOUBLE_EQ(b.house().p.y, s.ground.height);
}

TEST(CustomBackend, UpdateParamsRefactorsStringStiffness) {
  SceneSpec s = balloon_scene();
  s.strings.sleep_age = 1e9;
  CustomBackend b;
  b.build(s);
  test::run_for(b, 30.0, s.dt);
  const int n = b.strings().particles();
  auto mid_sag = [&] {
    const Vec3* p = b.strings().points(0);
    return 0.5 * (p[0].y + p[n - 1].y) - 0.5 * (p[n / 2].y + p[(n - 1) / 2].y);
  };
  const double before = mid_sag();
  SceneSpec soft = s;
  soft.strings.stiffness = s.strings.stiffness / 4.0;
  b.update_params(soft);
  test::run_for(b, 30.0, s.dt);
  EXPECT_NEAR(mid_sag() / before, 4.0, 0.05);  // the sag goes as m g / K
}

TEST(CustomBackend, StatsCountAndMeasure) {
  const SceneSpec s = seed_scene();
  CustomBackend b;
  b.build(s);
  b.step(s.dt, {});
  StepStats st = b.stats();
  EXPECT_EQ(st.balloons_attached, 5);
  EXPECT_EQ(st.balloons_free, 0);
  EXPECT_EQ(st.strings_awake, 5);
  EXPECT_GT(st.step_ms, 0.0);
  EXPECT_GE(st.kinetic_energy, 0.0);
  EXPECT_FALSE(st.diverged);
  EXPECT_TRUE(st.divergence.empty());
  // Energy in motion: the house taking off with its canopy.
  test::run_for(b, 5.0, s.dt);
  EXPECT_GT(b.stats().kinetic_energy, 0.5 * s.house.mass * b.house().v.y * b.house().v.y * 0.99);
}

}  // namespace
}  // namespace lahaut
