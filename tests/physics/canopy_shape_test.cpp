// CanopyShape, the layout and the shaper on meshes made here (the shipped shapes are flown in
// tests/app/canopy_flight_test.cpp, which loads them as the commands do): a box's inside test and
// volume against its closed form, the shaper's pull (none inside, toward the core outside, none
// without a shape or at hold 0), the mesh checks (open, wound inconsistently, none loaded) and a
// count the shape cannot hold, each a one-line SceneError naming canopy.shape.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "balloon_factory.hpp"
#include "canopy_layout.hpp"
#include "canopy_shape.hpp"
#include "canopy_shaper.hpp"
#include "scene_test_support.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

using test::one_line_with;
using test::scene_error_of;

// A box 2a x 2b x 2c centred at the origin, its 12 triangles wound outward.
std::vector<Vec3> box(double a, double b, double c) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.push_back({(i & 4) ? a : -a, (i & 2) ? b : -b, (i & 1) ? c : -c});
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  std::vector<Vec3> t;
  for (const auto& q : quads)
    for (const int k : {q[0], q[1], q[2], q[0], q[2], q[3]}) t.push_back(v[k]);
  return t;
}

SceneSpec box_scene(std::vector<Vec3> triangles) {
  SceneSpec s = seed_scene();
  s.canopy.shape = "box (made in the test)";
  s.canopy.size = 8.0;  // the box's x extent: the mesh is scaled by 8 / 2
  s.canopy.offset = {0.0, 8.0, 0.0};
  s.canopy.triangles = std::move(triangles);
  return s;
}

TEST(CanopyShape, ABoxIsPlacedAboveTheAnchorWithItsVolume) {
  const SceneSpec s = box_scene(box(1.0, 0.5, 0.75));
  const CanopyShape shape(s);
  const Vec3 c = s.house.chimney + s.canopy.offset;  // its centre, house frame
  EXPECT_NEAR(shape.volume(), 8.0 * 4.0 * 6.0, 1e-9);
  EXPECT_NEAR(shape.lo().y, c.y - 2.0, 1e-12);
  EXPECT_NEAR(shape.hi().x, c.x + 4.0, 1e-12);
  EXPECT_TRUE(shape.contains(c));
  EXPECT_TRUE(shape.contains(c + Vec3{3.9, 1.9, 2.9}));
  EXPECT_FALSE(shape.contains(c + Vec3{4.1, 0.0, 0.0}));
  EXPECT_FALSE(shape.contains(c + Vec3{0.0, 2.1, 0.0}));
  EXPECT_FALSE(shape.contains(c + Vec3{0.0, 0.0, -3.1}));
}

TEST(CanopyShape, TheShaperPullsOnlyWhatIsOutsideTowardTheCore) {
  const SceneSpec s = box_scene(box(1.0, 0.5, 0.75));
  const CanopyShape shape(s);
  const Vec3 house{5.0, 1.0, -2.0};  // the shape moves with the house
  const Vec3 c = house + s.house.chimney + s.canopy.offset;
  EXPECT_EQ(forces::canopy_hold(&shape, 100.0, 1.0, house, Vec3{0.0}, c, Vec3{0.0}), Vec3{0.0});
  const Vec3 above = c + Vec3{0.0, 3.0, 0.0};  // a unit above the top face
  const Vec3 f = forces::canopy_hold(&shape, 100.0, 1.0, house, Vec3{0.0}, above, Vec3{0.0});
  EXPECT_LT(f.y, -100.0) << "down, by at least hold times the unit it is out";
  EXPECT_NEAR(f.x, 0.0, 100.0 * 0.3);
  EXPECT_NEAR(f.z, 0.0, 100.0 * 0.3);
  // Its target lies inside, half a radius or more below the top face.
  const Vec3 q = above + f / 100.0 - house;
  EXPECT_TRUE(shape.contains(q));
  EXPECT_LT(q.y, shape.hi().y - 0.5 * s.balloons.radius);
  EXPECT_EQ(forces::canopy_hold(&shape, 0.0, 1.0, house, Vec3{0.0}, above, Vec3{0.0}), Vec3{0.0});
  EXPECT_EQ(forces::canopy_hold(nullptr, 100.0, 1.0, house, Vec3{0.0}, above, Vec3{0.0}), Vec3{0.0});
}

TEST(CanopyShape, TheShapersPullIsContinuousAndDampedRelativeToTheHouse) {
  const SceneSpec s = box_scene(box(1.0, 0.5, 0.75));
  const CanopyShape shape(s);
  const Vec3 house{5.0, 1.0, -2.0}, house_v{0.3, -0.2, 0.1};
  const Vec3 c = house + s.house.chimney + s.canopy.offset;
  // Along a line through the top face and out, and across the face above it: a step of a
  // thousandth of a voxel moves the pull by about hold times that step (a jump from voxel to
  // voxel would be hold times a voxel), and the pull grows steadily outward.
  const double hold = 100.0, voxel = 1.5 * 8.0 / CanopyShape::kVoxels, step = 1e-3 * voxel;
  for (const Vec3& dir : {Vec3{0.0, 1.0, 0.0}, Vec3{1.0, 0.0, 0.0}}) {
    const Vec3 start = dir.y > 0.0 ? c + Vec3{0.3, 1.0, 0.2} : c + Vec3{-3.0, 2.5, 0.2};
    Vec3 before = forces::canopy_hold(&shape, hold, 1.0, house, house_v, start, house_v);
    double worst = 0.0;
    for (int i = 1; i <= 3000; ++i) {
      const Vec3 p = start + (i * step) * dir;
      const Vec3 f = forces::canopy_hold(&shape, hold, 1.0, house, house_v, p, house_v);
      worst = std::max(worst, glm::length(f - before));
      before = f;
    }
    EXPECT_LT(worst, 3.0 * hold * step) << "no jump along (" << dir.x << ", " << dir.y << ")";
  }
  // Damped relative to the house at kHoldDamping of critical, 2 sqrt(hold m), outside the core
  // only: a balloon moving with the house feels the spring alone.
  const Vec3 above = c + Vec3{0.0, 3.0, 0.0};
  const Vec3 still = forces::canopy_hold(&shape, hold, 2.0, house, house_v, above, house_v);
  const Vec3 moving = forces::canopy_hold(&shape, hold, 2.0, house, house_v, above, house_v + Vec3{1.0, 0.0, 0.0});
  EXPECT_NEAR(moving.x - still.x, -forces::kHoldDamping * 2.0 * std::sqrt(hold * 2.0), 1e-9);
  EXPECT_NEAR(moving.y, still.y, 1e-9);
  EXPECT_EQ(forces::canopy_hold(&shape, hold, 2.0, house, house_v, c, house_v + Vec3{1.0, 0.0, 0.0}), Vec3{0.0})
      << "inside the core: neither spring nor damper";
}

TEST(CanopyShape, ALayoutFillsTheBoxFromTheTopOnTautStrings) {
  SceneSpec s = box_scene(box(1.0, 0.5, 0.75));
  s.balloons.count = 60;
  BalloonFactory f(s);
  ASSERT_NE(f.canopy(), nullptr);
  const std::vector<BalloonInit> b = f.initial();
  ASSERT_EQ(b.size(), 60u);
  double lowest = 1e9;
  for (const BalloonInit& x : b) {
    EXPECT_TRUE(f.canopy()->contains(x.position - s.house.position));
    const Vec3 d = x.position - (s.house.position + x.anchor);
    EXPECT_NEAR(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), x.reach(), 1e-9) << "taut";
    lowest = std::min(lowest, x.position.y - s.house.position.y);
  }
  // 60 balloons fill a top slice of a box that holds hundreds: buoyant ones would rest there.
  EXPECT_GT(lowest, f.canopy()->hi().y - 2.0);
}

TEST(CanopyShape, NoShapeLeavesTheFactoryAsItWas) {
  const SceneSpec s = seed_scene();
  BalloonFactory f(s);
  EXPECT_EQ(f.canopy(), nullptr);
}

TEST(CanopyShape, BadMeshesAndCountsAreOneLineErrors) {
  std::vector<Vec3> open = box(1.0, 1.0, 1.0);
  open.resize(open.size() - 6);  // one face gone
  EXPECT_TRUE(one_line_with(scene_error_of([&] { CanopyShape{box_scene(open)}; }), {"canopy.shape box", "the mesh is open"}));
  std::vector<Vec3> flipped = box(1.0, 1.0, 1.0);
  std::swap(flipped[1], flipped[2]);  // one triangle wound against its neighbours
  EXPECT_TRUE(one_line_with(scene_error_of([&] { CanopyShape{box_scene(flipped)}; }), {"not manifold", "wound the same way"}));
  EXPECT_TRUE(one_line_with(scene_error_of([&] { CanopyShape{box_scene({})}; }), {"canopy.shape box", "no mesh was loaded"}));
  SceneSpec big = box_scene(box(1.0, 0.5, 0.75));
  big.balloons.count = 5000;
  BalloonFactory f(big);
  EXPECT_TRUE(one_line_with(scene_error_of([&] { f.initial(); }),
                            {"canopy.shape box (made in the test) holds about ", " balloons, the scene has 5000"}));
}

}  // namespace
}  // namespace lahaut
