// The canopy's shaper (canopy.hold): a soft spring that pulls a tethered balloon that has left
// the art-directed shape back toward the shape's nearest inside point, F = hold (q - p), and
// does nothing inside it, so the balloons press, sway and settle freely within the shape. One
// formula for both backends (the custom solver's balloon forces and Bullet's tick callback); the
// shape moves with the house, so p is taken relative to the house's base.
#pragma once

#include "canopy_shape.hpp"
#include "scene_spec.hpp"

namespace lahaut::forces {

// shape: nullptr when the scene has none (then, and at hold 0, no force).
inline Vec3 canopy_hold(const CanopyShape* shape, double hold, const Vec3& house_base, const Vec3& p) {
  if (!shape || !(hold > 0.0)) return Vec3{0.0};
  const Vec3 local = p - house_base;
  return hold * (shape->nearest_inside(local) - local);
}

}  // namespace lahaut::forces
