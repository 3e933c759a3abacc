// The canopy's shaper (canopy.hold): a soft spring that pulls a tethered balloon that has left
// the art-directed shape's core back toward it, F = hold (distance out) toward the nearest core
// point, and does nothing inside it, so the balloons press, sway and settle freely within the shape. One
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
  // Toward a core voxel's centre, so the pull starts at hold times half a voxel where the core
  // ends. Measured from the voxel's edge instead (zero at the core's end), it held the tests'
  // ellipsoid no better than no shaper at all (outline 11.5% off after 20 s against 6.1%).
  return hold * (shape->nearest_inside(local) - local);
}

}  // namespace lahaut::forces
