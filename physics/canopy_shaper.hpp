// The canopy's shaper (canopy.hold): a soft, damped spring that pulls a tethered balloon that has
// left the art-directed shape's core back toward it, F = hold (distance out) toward the nearest
// core point (CanopyShape::pull_target: continuous), less a damper on its velocity relative to
// the house, and does nothing inside it, so the balloons press, sway and settle freely within the shape. One
// formula for both backends (the custom solver's balloon forces and Bullet's tick callback); the
// shape moves with the house, so p is taken relative to the house's base.
#pragma once

#include <cmath>

#include "canopy_shape.hpp"
#include "scene_spec.hpp"

namespace lahaut::forces {

// The shaper's spring is damped, relative to the house, at this multiple of critical (2 sqrt(hold
// m)). Undamped, it rang: a balloon's own drag (0.9) is 3% of critical at hold 300, so the skin
// balloons it pulled swung in and out of the core, and the custom solver splits a step for its
// fastest balloon (the crossing split). Measured on film_cloud.toml (now `film`) over 10 s, the
// substeps: 1,195 at 0.5, 931 at 1, 628 at 2, 600 at 4 (the ball's film: 600). Overdamped, a
// pulled balloon creeps back instead of swinging; the custom solver takes the damper implicitly
// (stable at any hold), Bullet explicitly with it capped at half a tick's stop.
inline constexpr double kHoldDamping = 2.0;

// The shaper on a balloon at p: F = spring - damping (v - house_v). Both zero without a shape, at
// hold 0 and in the core.
struct CanopyPull {
  Vec3 spring{0.0};
  double damping = 0.0;
};

// shape: nullptr when the scene has none; house_base: the house's base, the shape's frame.
inline CanopyPull canopy_pull(const CanopyShape* shape, double hold, double mass, const Vec3& house_base,
                              const Vec3& p) {
  if (!shape || !(hold > 0.0)) return {};
  const Vec3 local = p - house_base;
  const Vec3 q = shape->pull_target(local);
  if (q == local) return {};
  return {hold * (q - local), kHoldDamping * 2.0 * std::sqrt(hold * mass)};
}

// The force with the damping taken explicitly (Bullet's tick callback; the tests).
inline Vec3 canopy_hold(const CanopyShape* shape, double hold, double mass, const Vec3& house_base,
                        const Vec3& house_v, const Vec3& p, const Vec3& v) {
  const CanopyPull f = canopy_pull(shape, hold, mass, house_base, p);
  return f.spring - f.damping * (v - house_v);
}

}  // namespace lahaut::forces
