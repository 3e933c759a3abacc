// The layout makes room (issue 17): at any balloon count, for both string-length profiles, the
// starting canopy holds its balloons without overlaps (the 5% bound of a radius, and in fact none),
// its strings reaching them; at each registered scene's own count it is the scene's designed
// canopy, ungrown; and balloons added to a full canopy, on either backend, appear where there
// is room, never inside another balloon.
#include <gtest/gtest.h>

#include <algorithm>
#include <glm/geometric.hpp>
#include <memory>
#include <vector>

#include "backend.hpp"
#include "balloon_factory.hpp"
#include "custom/spatial_hash.hpp"
#include "scenes/scene_registry.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

struct Spheres {
  std::vector<Vec3> c;
  std::vector<double> r;
  void add(const Vec3& big, const Vec3& small, double rb, double rs) {
    c.push_back(big), c.push_back(small);
    r.push_back(rb), r.push_back(rs);
  }
};

// The deepest overlap of two different balloons' spheres, in the smaller radius; with only >= 0,
// of those pairs that involve balloon `only`.
double worst_overlap(const Spheres& s, int only = -1) {
  custom::SpatialHash grid;
  std::vector<custom::SpherePair> pairs;
  grid.find_pairs(s.c, s.r, 0.0, pairs);
  double worst = 0.0;
  for (const auto& q : pairs) {
    if ((q.a >> 1) == (q.b >> 1)) continue;  // a balloon's own two spheres
    if (only >= 0 && (q.a >> 1) != only && (q.b >> 1) != only) continue;
    const double overlap = s.r[q.a] + s.r[q.b] - glm::length(s.c[q.a] - s.c[q.b]);
    worst = std::max(worst, overlap / std::min(s.r[q.a], s.r[q.b]));
  }
  return worst;
}

Spheres layout_spheres(const SceneSpec& s, const std::vector<BalloonInit>& b, double* excess) {
  Spheres out;
  *excess = 0.0;
  for (const BalloonInit& x : b) {
    const Vec3 d = x.position - (s.house.position + x.anchor);
    const Vec3 u = d / glm::length(d);
    out.add(x.position, x.position - u * x.offset, x.radius, x.small_radius);
    *excess = std::max(*excess, glm::length(d) - x.reach());
  }
  return out;
}

SceneSpec with_count(const SceneSpec& base, int n) {
  SceneSpec s = base;
  s.balloons.count = n;
  s.balloons.capacity = 0;
  return s;
}

TEST(LayoutRoom, AnyCountStartsWithoutOverlapsOnBothProfiles) {
  // up and seed: uniform lengths; film without its cloud: the strings' ball (as stress has it;
  // a canopy shape refuses more balloons than it holds: canopy_layout_test).
  SceneSpec film_ball = film_scene();
  film_ball.canopy = CanopySpec{};
  for (const SceneSpec& base : {up_scene(), seed_scene(), film_ball}) {
    for (int n : {1, 10, 100, 1000, 10000, 100000}) {
      if (n == 100000 && base.name != "film") continue;  // one large case keeps CI time modest
      SCOPED_TRACE(base.name + " with " + std::to_string(n) + " balloons");
      const SceneSpec s = with_count(base, n);
      BalloonFactory f(s);
      const std::vector<BalloonInit> b = f.initial();
      ASSERT_EQ(static_cast<int>(b.size()), n);
      double excess = 0.0;
      const Spheres sp = layout_spheres(s, b, &excess);
      EXPECT_LT(worst_overlap(sp), 0.05) << "the bound: 5% of a radius";
      EXPECT_LE(worst_overlap(sp), 0.0) << "the layout places none overlapping";
      EXPECT_LE(excess, 1e-6) << "every string reaches its balloon";
      // A count beyond the designed canopy grows it; the scene's own count never does.
      if (n <= base.balloons.count) {
        EXPECT_EQ(f.growth(), 1.0);
      }
    }
  }
}

// The balloon scene (one anchor, a fixed house) at 100,000: the grown canopy still has no room
// for a few per cent (no count up to 20,000 leaves any), which go on a layer above it, their
// strings lengthened; none overlaps.
TEST(LayoutRoom, WhatTheGrownCanopyCannotHoldGoesAboveIt) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "25 s in a release build, minutes under AddressSanitizer: the release suite runs it";
#endif
  const int n = 100000;
  const SceneSpec s = with_count(balloon_scene(), n);
  BalloonFactory f(s);
  const std::vector<BalloonInit> b = f.initial();
  ASSERT_EQ(static_cast<int>(b.size()), n);
  EXPECT_GT(f.placed_above(), 0);
  EXPECT_LT(f.placed_above(), n / 10);
  double excess = 0.0;
  const Spheres sp = layout_spheres(s, b, &excess);
  EXPECT_LE(worst_overlap(sp), 0.0);
  EXPECT_LE(excess, 1e-6) << "every string reaches its balloon";
}

TEST(LayoutRoom, EachRegisteredSceneAtItsOwnCountKeepsItsDesignedCanopy) {
  for (const SceneEntry& e : scene_registry()) {
    SCOPED_TRACE(e.name);
    const SceneSpec s = e.build();
    BalloonFactory f(s);
    const std::vector<BalloonInit> b = f.initial();
    EXPECT_EQ(f.growth(), 1.0);
    // The same draws as a layout that never grows: the string lengths are the scene's.
    for (const BalloonInit& x : b) {
      EXPECT_GE(x.string_length, s.strings.length);
      EXPECT_LE(x.string_length, s.strings.length + s.strings.length_jitter);
    }
  }
}

TEST(LayoutRoom, GrowingChangesOnlyTheLengths) {
  // 3,000 balloons on up do not fit its canopy: it grows, lengthening strings, and each balloon
  // keeps the size, colour and anchor it has at any other count (the same draws).
  const SceneSpec s = with_count(up_scene(), 3000);
  BalloonFactory f(s);
  const std::vector<BalloonInit> b = f.initial();
  EXPECT_GT(f.growth(), 1.0);
  double longest = 0.0;
  for (const BalloonInit& x : b) {
    EXPECT_GE(x.string_length, s.strings.length);
    longest = std::max(longest, x.string_length);
  }
  EXPECT_GT(longest, s.strings.length + s.strings.length_jitter);
  const SceneSpec ten = with_count(up_scene(), 10);  // the factory keeps a reference to its scene
  BalloonFactory g(ten);
  const std::vector<BalloonInit> c = g.initial();
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(b[i].radius, c[i].radius);
    EXPECT_EQ(b[i].color, c[i].color);
    EXPECT_EQ(b[i].anchor, c[i].anchor);
  }
}

// Adds balloons ten a step (as the sandbox does), to up with 1,000 balloons, and checks that no
// new balloon overlaps another by more than the 5% bound after its step (before, the ten of a
// step appeared at the same spot, one inside the other).
void add_to_full_canopy(const std::string& backend_name, int start_count, int adds) {
  SCOPED_TRACE(backend_name);
  SceneSpec s = with_count(up_scene(), start_count);
  s.balloons.capacity = start_count + adds;
  s.house.fixed = true;
  auto backend = make_backend(backend_name);
  backend->build(s);
  WorldSnapshot snap;
  Controls add;
  add.add_balloons = 10;
  for (int k = 0; k < adds; k += 10) {
    backend->step(s.dt, add);
    ASSERT_FALSE(backend->stats().diverged) << backend->stats().divergence;
    backend->snapshot(snap);
    ASSERT_EQ(static_cast<int>(snap.balloons.size()), start_count + k + 10);
    Spheres sp;
    for (const BalloonView& v : snap.balloons) {
      const glm::vec3 down = v.orientation * glm::vec3(0.0f, -1.0f, 0.0f);
      sp.add(Vec3(v.position), Vec3(v.position + down * v.offset), v.radius, v.small_radius);
    }
    for (int j = 0; j < 10; ++j)
      EXPECT_LT(worst_overlap(sp, start_count + k + j), 0.05) << "balloon " << start_count + k + j;
  }
}

TEST(LayoutRoom, AddedBalloonsAppearWhereThereIsRoomCustom) { add_to_full_canopy("custom", 1000, 30); }
TEST(LayoutRoom, AddedBalloonsAppearWhereThereIsRoomBullet) { add_to_full_canopy("bullet", 1000, 30); }

TEST(LayoutRoom, SpawnIntoAFullCanopyFindsRoomWithinReach) {
  const SceneSpec s = with_count(up_scene(), 1000);
  BalloonFactory f(s);
  const std::vector<BalloonInit> layout = f.initial();
  double excess = 0.0;
  Spheres sp = layout_spheres(s, layout, &excess);
  std::vector<PlacedSphere> occupied;
  for (size_t k = 0; k < sp.c.size(); ++k) occupied.push_back({sp.c[k], sp.r[k]});
  for (int k = 0; k < 20; ++k) {
    SCOPED_TRACE(k);
    BalloonFactory plain = f;  // the same draws, placed the old way (nothing in the way)
    const BalloonInit usual = plain.spawn(s.house.position);
    const BalloonInit b = f.spawn(s.house.position, occupied);
    Spheres with = sp;
    const Vec3 du = usual.position - (s.house.position + usual.anchor);
    with.add(usual.position, usual.position - du / glm::length(du) * usual.offset, usual.radius, usual.small_radius);
    // From the second on, the usual spot is where the one before appeared.
    if (k == 1) {
      EXPECT_GT(worst_overlap(with, static_cast<int>(sp.c.size() / 2)), 0.05) << "the usual spot is taken";
    }
    const Vec3 d = b.position - (s.house.position + b.anchor);
    const Vec3 q = b.position - d / glm::length(d) * b.offset;
    sp.add(b.position, q, b.radius, b.small_radius);
    occupied.push_back({b.position, b.radius});
    occupied.push_back({q, b.small_radius});
    EXPECT_LE(worst_overlap(sp, static_cast<int>(sp.c.size() / 2) - 1), 0.0);
    EXPECT_LE(glm::length(d), b.reach() + 1e-9) << "its string reaches it";
    EXPECT_GE(q.y - b.small_radius, s.ground.height);
  }
}

TEST(LayoutRoom, BalloonsAddedInOneStepDoNotAppearInsideEachOther) {
  // The pinned scripts add 3 balloons in one step: on seed (strings tied at one point) and on
  // curtain (no balloons before) they used to appear at the same spot; now each finds room.
  for (const SceneSpec& s : {seed_scene(), curtain_scene()}) {
    SCOPED_TRACE(s.name);
    BalloonFactory f(s), plain(s);
    const std::vector<BalloonInit> layout = f.initial();
    plain.initial();
    double excess = 0.0;
    Spheres sp = layout_spheres(s, layout, &excess), old = sp;
    std::vector<PlacedSphere> occupied;
    for (size_t k = 0; k < sp.c.size(); ++k) occupied.push_back({sp.c[k], sp.r[k]});
    for (int k = 0; k < 3; ++k) {
      const BalloonInit b = f.spawn(s.house.position, occupied), u = plain.spawn(s.house.position);
      const Vec3 d = b.position - (s.house.position + b.anchor), du = u.position - (s.house.position + u.anchor);
      const Vec3 q = b.position - d / glm::length(d) * b.offset;
      sp.add(b.position, q, b.radius, b.small_radius);
      old.add(u.position, u.position - du / glm::length(du) * u.offset, u.radius, u.small_radius);
      occupied.push_back({b.position, b.radius});
      occupied.push_back({q, b.small_radius});
      EXPECT_LE(worst_overlap(sp, static_cast<int>(sp.c.size() / 2) - 1), 0.0);
    }
    EXPECT_GT(worst_overlap(old), 0.5) << "the old spawn: one inside the other";
  }
}

TEST(LayoutRoom, SpawnAtAFreeSpotIsTheUsualThrow) {
  // Nothing in the way: the spawn is exactly today's (spawn_height above the chimney, thrown).
  const SceneSpec s = up_scene();
  BalloonFactory a(s), b(s);
  const BalloonInit x = a.spawn(s.house.position);
  const BalloonInit y = b.spawn(s.house.position, {{Vec3{100.0, 100.0, 100.0}, 0.3}});
  EXPECT_EQ(x.position, y.position);
  EXPECT_EQ(x.velocity, y.velocity);
  EXPECT_EQ(x.string_length, y.string_length);
  EXPECT_NEAR(x.position.y, s.house.position.y + s.house.chimney.y + s.balloons.spawn_height, 1e-12);
}

}  // namespace
}  // namespace lahaut
