// The hull is shrunk by its collision margin before Bullet adds the margin back around it
// (btConvexHullComputer's shrink), so the collider's surface is the points' hull itself: a house
// mesh rests with its lowest point on the ground, not a margin above it.
#include "bullet_house_shape.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <vector>

#include "bullet_convert.hpp"

namespace lahaut::bullet {

namespace {

// Small beside any house (a margin is what GJK needs to work, not a size): the points' hull is
// shrunk by this much and Bullet grows it back, rounding its edges by this radius.
constexpr btScalar kHullMargin = 0.01f;

std::unique_ptr<btCollisionShape> hull_shape(const HouseSpec& house) {
  const Vec3 centre{0.0, house.size.y * 0.5, 0.0};
  std::vector<btScalar> coords;
  for (const Vec3& p : house.hull) {
    const btVector3 q = to_bt(p - centre);
    coords.insert(coords.end(), {q.x(), q.y(), q.z()});
  }
  btConvexHullComputer computer;
  const btScalar shrunk =
      computer.compute(coords.data(), 3 * sizeof(btScalar), static_cast<int>(house.hull.size()),
                       kHullMargin, 0.25f);  // a thin hull: less
  auto shape = std::make_unique<btConvexHullShape>();
  const bool ok = shrunk > 0.0f && computer.vertices.size() >= 4;
  if (ok) {
    for (int i = 0; i < computer.vertices.size(); ++i) shape->addPoint(computer.vertices[i], false);
    shape->setMargin(shrunk);
  } else {  // flat: the points as they are, a margin of nothing
    for (size_t i = 0; i < house.hull.size(); ++i)
      shape->addPoint(btVector3(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]), false);
    shape->setMargin(0.0f);
  }
  shape->recalcLocalAabb();
  return shape;
}

}  // namespace

std::unique_ptr<btCollisionShape> make_house_shape(const HouseSpec& house) {
  if (house.hull.size() >= 4) return hull_shape(house);
  return std::make_unique<btBoxShape>(to_bt(house.size * 0.5));
}

}  // namespace lahaut::bullet
