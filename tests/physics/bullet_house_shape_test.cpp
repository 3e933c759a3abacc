// The house's Bullet shape (physics/bullet/bullet_house_shape): the box of house.size without a
// hull (as before house meshes), and for a hull its collision surface, margin included, is the
// points' hull: the shape's bounds are the points' bounds, so a house mesh rests on its own
// lowest point.
#include "bullet/bullet_house_shape.hpp"

#include <gtest/gtest.h>

namespace lahaut {
namespace {

void local_bounds(const btCollisionShape& s, btVector3& lo, btVector3& hi) {
  btTransform t;
  t.setIdentity();
  s.getAabb(t, lo, hi);
}

TEST(BulletHouseShape, NoHullIsTheBox) {
  HouseSpec h;
  const auto shape = bullet::make_house_shape(h);
  ASSERT_EQ(shape->getShapeType(), BOX_SHAPE_PROXYTYPE);
  btVector3 lo, hi;
  local_bounds(*shape, lo, hi);
  EXPECT_NEAR(hi.x() - lo.x(), h.size.x, 1e-5);
  EXPECT_NEAR(hi.y() - lo.y(), h.size.y, 1e-5);
}

TEST(BulletHouseShape, AHullsSurfaceIsItsPoints) {
  // A gabled house: a 4 x 2 x 3 block under a ridge 3 high (house frame: base centre at 0).
  HouseSpec h;
  h.size = {4.0, 3.0, 3.0};
  h.hull = {{-2, 0, -1.5}, {2, 0, -1.5}, {-2, 0, 1.5}, {2, 0, 1.5},  {-2, 2, -1.5},
            {2, 2, -1.5},  {-2, 2, 1.5}, {2, 2, 1.5},  {0, 3, -1.5}, {0, 3, 1.5}};
  const auto shape = bullet::make_house_shape(h);
  ASSERT_EQ(shape->getShapeType(), CONVEX_HULL_SHAPE_PROXYTYPE);
  const auto& hull = static_cast<const btConvexHullShape&>(*shape);
  // Support along each axis (what the contacts use): the points' extent, body centre 1.5 up.
  const auto reach = [&](btVector3 d) { return hull.localGetSupportingVertex(d).dot(d); };
  EXPECT_NEAR(reach({0, -1, 0}), 1.5, 2e-3);  // the base
  EXPECT_NEAR(reach({0, 1, 0}), 1.5,
              5e-3);  // the ridge (a ridge edge rounds by a part of the margin)
  EXPECT_NEAR(reach({1, 0, 0}), 2.0, 2e-3);
  EXPECT_NEAR(reach({0, 0, -1}), 1.5, 2e-3);
  // Over the eaves the roof is lower than the ridge: a hull, not the box.
  const btVector3 eave = hull.localGetSupportingVertex(btVector3(1, 1, 0).normalized());
  EXPECT_LT(eave.y(), 1.5 - 0.1);
}

}  // namespace
}  // namespace lahaut
