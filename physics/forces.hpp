// The force formulas both backends apply: one implementation of each, so the custom
// solver and Bullet's tick callbacks push on the same numbers.
#pragma once

#include <algorithm>
#include <cmath>

#include "scene_spec.hpp"

namespace lahaut::forces {

// rho(y) / rho0 with rho(y) = rho0 * exp(-(y - ground) / H); uniform air when H <= 0.
inline double density_ratio(const AirSpec& air, double ground_y, double y) {
  if (air.scale_height <= 0.0) return 1.0;
  return std::exp(-std::max(0.0, y - ground_y) / air.scale_height);
}

// Upward push of the air on one balloon at height y (Archimedes, thinner air higher up).
inline Vec3 balloon_buoyancy(const SceneSpec& s, double y) {
  return {0.0, s.balloons.buoyancy * density_ratio(s.air, s.ground.height, y), 0.0};
}

// Net lift that n tethered balloons pass on to the house through their strings, evaluated at
// the house's height (the original's model: settles where n * lift * rho(y)/rho0 = weight).
inline Vec3 house_lift(const SceneSpec& s, int n_attached, double house_y) {
  return {0.0, n_attached * s.balloons.lift * density_ratio(s.air, s.ground.height, house_y), 0.0};
}

inline Vec3 weight(const SceneSpec& s, double mass) { return mass * s.gravity; }

// Linear air drag relative to the wind.
inline Vec3 linear_drag(double coefficient, const Vec3& velocity, const Vec3& wind) {
  return -coefficient * (velocity - wind);
}

// Pressure of the relative wind w on a cloth cell of area S with unit normal n: S (w . n) n.
inline Vec3 cloth_wind(double area, const Vec3& w, const Vec3& n) {
  const double wn = w.x * n.x + w.y * n.y + w.z * n.z;
  return area * wn * n;
}

// Altitude equilibrium of the original model: n * lift * exp(-y/H) = M g  =>  y = H ln(n lift / M g).
// Returns the ground height when the balloons cannot lift the house.
inline double equilibrium_altitude(const SceneSpec& s, int n_attached) {
  const double w = s.house.mass * std::abs(s.gravity.y);
  const double l = n_attached * s.balloons.lift;
  if (l <= w || s.air.scale_height <= 0.0) return s.ground.height;
  return s.ground.height + s.air.scale_height * std::log(l / w);
}

// Motor: each key event adds per_event along an axis, capped per axis.
inline Vec3 cap_thrust(const ThrustSpec& t, const Vec3& thrust) {
  auto c = [&](double v) { return std::clamp(v, -t.max, t.max); };
  return {c(thrust.x), c(thrust.y), c(thrust.z)};
}

}  // namespace lahaut::forces
