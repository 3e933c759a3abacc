// Strings as capsules (strings.radius, strings.collide) on both backends, in a closed geometric
// case: one string pulled taut across a balloon that nothing moves (no gravity, no buoyancy,
// weightless strings, so nothing pushes it). With "none" the string passes straight through, and
// max_string_penetration is the closed form (R + r - d) / r of its chord at distance d from the
// sphere's centre; with "balloons" (and "all") it wraps around the sphere to within 10% of the
// string radius, stays awake while it touches, and stays wrapped for seconds past the sleep age.
// In a small canopy (`up` at 40) the push saves and restores bit for bit and leaves the strings
// less than half as deep as "none" does. Also: the shared capsule measure against a hand-computed
// case, and the keys' bad input.
#include <gtest/gtest.h>

#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "backend.hpp"
#include "scene_error.hpp"
#include "scene_toml.hpp"
#include "scenes/scenes.hpp"
#include "string_capsules.hpp"
#include "world_state.hpp"

namespace lahaut {
namespace {

constexpr double kDistance = 0.12;  // of string A's chord from balloon B's big centre

// Two balloons over a fixed house with nothing acting on them.
SceneSpec still_scene(const std::string& collide) {
  SceneSpec s = balloon_scene();
  s.balloons.count = 2;
  s.balloons.scale_min = s.balloons.scale_max = 1.0;
  s.balloons.buoyancy = 0.0;
  s.balloons.lift = 0.0;
  s.gravity = Vec3{0.0};
  s.air.wind = Vec3{0.0};
  s.strings.mass = 0.0;
  s.strings.collide = collide;
  return s;
}

double segment_distance(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 d = b - a;
  const double t = std::clamp(glm::dot(c - a, d) / glm::dot(d, d), 0.0, 1.0);
  return glm::length(a + t * d - c);
}

struct Case {
  WorldState state;
  Vec3 anchor, knot_a;     // string A's ends
  Vec3 big_b, small_b;     // balloon B's sphere centres
  double radius_b = 0.0, small_radius_b = 0.0;
};

// A taut along (1, 1, 0) from the anchor; B astride A's chord at its middle, kDistance off it in
// z, upright; B's own string taut from the anchor to its knot.
Case lay_out(Backend& b, const SceneSpec& spec) {
  b.build(spec);
  Case c;
  c.state = b.export_state();
  WorldState& w = c.state;
  const Vec3 house = w.house_position;
  BalloonState& a = w.balloons[0];
  BalloonState& bb = w.balloons[1];
  a.anchor = bb.anchor = spec.house.chimney;
  c.anchor = house + spec.house.chimney;
  const Vec3 u = glm::normalize(Vec3{1.0, 1.0, 0.0});
  a.string_length = 4.0;
  a.orientation = glm::rotation(Vec3{0.0, 1.0, 0.0}, u);
  a.position = c.anchor + u * (a.string_length + a.offset + a.small_radius);
  c.knot_a = a.position - u * (a.offset + a.small_radius);
  c.big_b = c.anchor + u * 2.0 + Vec3{0.0, 0.0, kDistance};
  bb.position = c.big_b;
  bb.orientation = glm::dquat(1, 0, 0, 0);
  c.small_b = c.big_b - Vec3{0.0, bb.offset, 0.0};
  const Vec3 knot_b = c.small_b - Vec3{0.0, bb.small_radius, 0.0};
  bb.string_length = glm::length(knot_b - c.anchor);
  c.radius_b = bb.radius, c.small_radius_b = bb.small_radius;
  for (BalloonState* s : {&a, &bb}) s->velocity = s->angular_velocity = Vec3{0.0};
  const int n = w.string_points;
  const Vec3 ends[2][2] = {{c.anchor, c.knot_a}, {c.anchor, knot_b}};
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / (n - 1);
      w.string_x[s * n + k] = ends[s][0] + t * (ends[s][1] - ends[s][0]);
      w.string_v[s * n + k] = Vec3{0.0};
    }
  b.build_from(spec, w);
  return c;
}

// The deepest penetration of the last second of `seconds`.
double run_and_measure(Backend& b, double seconds, double dt) {
  const long n = std::lround(seconds / dt), tail = std::lround(1.0 / dt);
  double deepest = 0.0;
  for (long i = 0; i < n; ++i) {
    b.step(dt, Controls{});
    if (i >= n - tail) deepest = std::max(deepest, b.stats().max_string_penetration);
  }
  return deepest;
}

class StringCollide : public ::testing::TestWithParam<std::string> {};

TEST_P(StringCollide, WithoutCollisionsTheChordPassesThroughAtTheClosedForm) {
  const SceneSpec spec = still_scene("none");
  std::unique_ptr<Backend> b = make_backend(GetParam());
  const Case c = lay_out(*b, spec);
  const double r = spec.strings.radius;
  const double expect =
      std::max(c.radius_b + r - segment_distance(c.anchor, c.knot_a, c.big_b),
               c.small_radius_b + r - segment_distance(c.anchor, c.knot_a, c.small_b)) / r;
  ASSERT_GT(expect, 10.0);  // deep: many string radii
  EXPECT_NEAR(b->stats().max_string_penetration, expect, 0.01 * expect);
  // Past the sleep age (the custom string collapses to its chord: the same line).
  EXPECT_NEAR(run_and_measure(*b, 4.0, spec.dt), expect, 0.02 * expect);
  EXPECT_FALSE(b->stats().diverged) << b->stats().divergence;
}

TEST_P(StringCollide, WithCollisionsTheStringWrapsAroundTheBalloon) {
  for (const char* mode : {"balloons", "all"}) {
    const SceneSpec spec = still_scene(mode);
    std::unique_ptr<Backend> b = make_backend(GetParam());
    const Case c = lay_out(*b, spec);
    EXPECT_LT(run_and_measure(*b, 4.0, spec.dt), 0.1) << mode;
    EXPECT_FALSE(b->stats().diverged) << b->stats().divergence;
    // Wrapped, not cut loose: the string's middle went round B, so it left A's chord by about
    // B's radius, and its ends stayed where they were.
    WorldState w = b->export_state();
    const int n = w.string_points;
    double off = 0.0;
    for (int k = 0; k < n; ++k) off = std::max(off, segment_distance(c.anchor, c.knot_a, w.string_x[k]));
    EXPECT_GT(off, 0.5 * c.radius_b) << mode;
    EXPECT_LT(glm::length(w.string_x[0] - c.anchor), 1e-3) << mode;
    EXPECT_LT(glm::length(w.string_x[n - 1] - c.knot_a), 0.05) << mode;
    // B did not move (weightless strings push nothing back).
    EXPECT_LT(glm::length(w.balloons[1].position - c.big_b), 1e-3) << mode;
  }
}

// In a canopy (`up` at 40 balloons, its strings tied in a bundle at the chimney) the push goes
// on every step; a saved state continues bit for bit (the collisions keep nothing the state does
// not have), and the strings end far shallower in the balloons than without it.
TEST_P(StringCollide, InACanopyItSavesAndRestoresBitForBitAndGoesShallower) {
  auto scene = [](const char* collide) {
    SceneSpec s = up_scene();
    s.house.mass *= 40.0 / s.balloons.count;
    s.house.drag *= 40.0 / s.balloons.count;
    s.balloons.count = 40;
    s.strings.collide = collide;
    return s;
  };
  const SceneSpec spec = scene("balloons");
  std::unique_ptr<Backend> a = make_backend(GetParam());
  a->build(spec);
  for (int i = 0; i < 60; ++i) a->step(spec.dt, Controls{});
  const std::vector<uint8_t> saved = a->save_state();
  for (int i = 0; i < 60; ++i) a->step(spec.dt, Controls{});
  std::unique_ptr<Backend> b = make_backend(GetParam());
  b->restore_state(saved);
  for (int i = 0; i < 60; ++i) b->step(spec.dt, Controls{});
  EXPECT_EQ(a->state_hash(), b->state_hash());
  EXPECT_FALSE(a->stats().diverged) << a->stats().divergence;

  const SceneSpec none = scene("none");
  std::unique_ptr<Backend> c = make_backend(GetParam());
  c->build(none);
  for (int i = 0; i < 120; ++i) c->step(none.dt, Controls{});
  EXPECT_GT(c->stats().max_string_penetration, 10.0);
  EXPECT_LT(a->stats().max_string_penetration, 0.5 * c->stats().max_string_penetration);
}

INSTANTIATE_TEST_SUITE_P(Backends, StringCollide, ::testing::Values("custom", "bullet"),
                         [](const auto& info) { return info.param; });

TEST(RollingStringMeasure, EveryStringOnceInAWindowAndADepthKeptForAWindow) {
  // Under "none", a 4th of the steps measure, and over any kWindow consecutive steps every string
  // is due exactly once; a depth found at a step is reported until a window later, then gone.
  using string_capsules::Collide;
  using string_capsules::RollingMeasure;
  constexpr int kStrings = 1000;
  RollingMeasure m;
  std::vector<int> seen(kStrings, 0);
  int measuring = 0;
  for (int64_t step = 0; step < 3 * RollingMeasure::kWindow; ++step) {
    const bool on = m.begin(Collide::kNone, step, kStrings);
    EXPECT_EQ(on, step % RollingMeasure::kEvery == 0) << "step " << step;
    measuring += on;
    if (on && step >= RollingMeasure::kWindow && step < 2 * RollingMeasure::kWindow)
      for (int s = 0; s < kStrings; ++s) seen[s] += m.due(s);
    if (on && step == 132) m.add(7.0);  // one deep string, measured at step 132
    const double deepest = m.end();
    EXPECT_EQ(deepest, step >= 132 && step < 132 + RollingMeasure::kWindow ? 7.0 : 0.0) << "step " << step;
  }
  EXPECT_EQ(measuring, 3 * RollingMeasure::kWindow / RollingMeasure::kEvery);
  for (int s = 0; s < kStrings; ++s) ASSERT_EQ(seen[s], 1) << "string " << s;
  // A crowd: no measuring step reads more than kBudget strings, and the window grows to cover
  // every string once.
  constexpr int kCrowd = 125000;
  const int slots = RollingMeasure::slots_for(kCrowd);
  EXPECT_EQ(slots, (kCrowd + RollingMeasure::kBudget - 1) / RollingMeasure::kBudget);
  EXPECT_EQ(RollingMeasure::slots_for(kStrings), RollingMeasure::kWindow / RollingMeasure::kEvery);
  std::vector<int> crowd_seen(kCrowd, 0);
  for (int64_t step = 0; step < int64_t{slots} * RollingMeasure::kEvery; ++step) {
    if (!m.begin(Collide::kNone, step, kCrowd)) continue;
    int due = 0;
    for (int s = 0; s < kCrowd; ++s)
      if (m.due(s)) ++crowd_seen[s], ++due;
    ASSERT_LE(due, RollingMeasure::kBudget) << "step " << step;
    m.end();
  }
  for (int s = 0; s < kCrowd; ++s) ASSERT_EQ(crowd_seen[s], 1) << "string " << s;
  // A small scene, or a pushing mode, measures every string at every step.
  EXPECT_TRUE(m.begin(Collide::kNone, 3, RollingMeasure::kWindow));
  EXPECT_TRUE(m.due(17));
  EXPECT_TRUE(m.begin(Collide::kBalloons, 3, kStrings));
  EXPECT_TRUE(m.due(17) && m.due(18));
}

TEST(StringCapsules, MeasureIsTheCapsuleDepthAndSkipsTheOwnBalloon) {
  const string_capsules::Sphere spheres[] = {{Vec3{0.0, 0.0, 0.0}, 0.3, 7, Vec3{0.0}},
                                             {Vec3{5.0, 0.0, 0.0}, 0.3, 1, Vec3{0.0}}};
  string_capsules::SphereIndex index;
  index.build(spheres, 0.02);
  const Vec3 line[3] = {Vec3{-2.0, 0.25, 0.0}, Vec3{2.0, 0.25, 0.0}, Vec3{5.0, 0.1, 0.0}};
  // Segment 0 at 0.25 from sphere 0: (0.3 + 0.02 - 0.25) / 0.02 = 3.5. Segment 1 ends at
  // distance 0.1 from sphere 1's centre: 11 radii, but only when sphere 1 is not its own.
  EXPECT_NEAR(string_capsules::polyline_penetration(index, line, 2, 1, 0.02), 3.5, 1e-9);
  EXPECT_NEAR(string_capsules::polyline_penetration(index, line, 3, 0, 0.02), 11.0, 1e-9);
  EXPECT_NEAR(string_capsules::polyline_penetration(index, line, 3, 1, 0.02), 3.5, 1e-9);
  const Vec3 far[2] = {Vec3{-2.0, 1.0, 0.0}, Vec3{2.0, 1.0, 0.0}};
  EXPECT_EQ(string_capsules::polyline_penetration(index, far, 2, 1, 0.02), 0.0);
}

std::string load_error(const std::string& text) {
  try {
    load_scene_string(text, "bad.toml", ".");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(StringCollideKeys, BadInputIsOneLineNamingTheKey) {
  const std::string neg = load_error("[strings]\nradius = -0.01\n");
  EXPECT_NE(neg.find("strings.radius"), std::string::npos) << neg;
  EXPECT_EQ(neg.find('\n'), std::string::npos) << neg;
  const std::string fat = load_error("[strings]\nradius = 0.5\n");
  EXPECT_NE(fat.find("strings.radius"), std::string::npos) << fat;
  EXPECT_NE(fat.find("smallest balloon sphere"), std::string::npos) << fat;
  const std::string mode = load_error("[strings]\ncollide = \"some\"\n");
  EXPECT_NE(mode.find("strings.collide"), std::string::npos) << mode;
  EXPECT_EQ(load_error("[strings]\ncollide = \"all\"\nradius = 0.2\n"), "");
}

}  // namespace
}  // namespace lahaut
