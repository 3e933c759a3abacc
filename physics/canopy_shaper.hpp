// The canopy's shaper (canopy.hold): a soft spring that pulls a tethered balloon that has left
// the art-directed shape's core back toward it, F = hold (distance out) toward the nearest core
// point, and does nothing inside it, so the balloons press, sway and settle freely within the shape. One
// formula for both backends (the custom solver's balloon forces and Bullet's tick callback); the
// shape moves with the house, so p is taken relative to the house's base.
#pragma once

#include <cmath>

#include "canopy_shape.hpp"
#include "scene_spec.hpp"

namespace lahaut::forces {

// The shaper's spring is damped, relative to the house, at this fraction of critical (2 sqrt(hold
// m)). Undamped, it rang: a balloon's own drag (0.9) is 3% of critical at hold 300, and the skin
// of the film's cloud canopy swung in and out of the core near its terminal speed (4 to 5 units
// a second), so the custom solver split every step 6 to 8 times for it (the crossing split) and
// a step cost 7 times the ball's (45 against 6.8 ms). At 0.5 the canopy's kinetic energy after
// 4 s is that of no shaper at all (330 against 1,950), and h c / m stays under 0.6 at hold 1000
// and a 60th of a second, where the explicit sum is still stable and smooth.
inline constexpr double kHoldDamping = 0.5;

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
