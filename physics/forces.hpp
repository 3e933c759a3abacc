// The force formulas both backends apply: one implementation of each, so the custom
// solver and Bullet's tick callbacks push on the same numbers.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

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

// canopy.size_by_height: a balloon's lift follows its volume, (s / s_mean)^3, s = radius /
// balloons.radius its scale and s_mean = (scale_min + scale_max) / 2 the scene's mean drawn
// scale, so balloons.buoyancy (and balloons.lift) is a balloon of the mean size's. Off (the
// default), 1 for every balloon, as the original: its lift did not follow the drawn scale. A
// function of the radius alone, so that a restored or added balloon lifts as it did.
inline double balloon_lift_factor(const SceneSpec& s, double radius) {
  if (!(s.canopy.size_by_height > 0.0)) return 1.0;
  const double q = radius / (s.balloons.radius * 0.5 * (s.balloons.scale_min + s.balloons.scale_max));
  return q * q * q;
}

// The same for a balloon of big-sphere radius `radius`.
inline Vec3 balloon_buoyancy(const SceneSpec& s, double y, double radius) {
  return {0.0, s.balloons.buoyancy * balloon_lift_factor(s, radius) * density_ratio(s.air, s.ground.height, y), 0.0};
}

// Net lift that the tethered balloons pass on to the house through their strings, evaluated at
// the house's height (the original's model: settles where n * lift * rho(y)/rho0 = weight).
// lift_units: the attached balloons' lift factors added up (their count when
// canopy.size_by_height is off).
inline Vec3 house_lift(const SceneSpec& s, double lift_units, double house_y) {
  return {0.0, lift_units * s.balloons.lift * density_ratio(s.air, s.ground.height, house_y), 0.0};
}

inline Vec3 weight(const SceneSpec& s, double mass) { return mass * s.gravity; }

// house.lift_model: the tethers carry the canopy's pull to the house (else the seed's formula).
inline bool lift_by_tethers(const SceneSpec& s) { return s.house.lift_model == "tethers"; }

// What the seed model puts on the house besides house_lift: the attached strings' weight (the
// house carries everything in that model), so that it settles where n lift rho(y)/rho0 = W + n w_s.
inline Vec3 seed_string_weight(const SceneSpec& s, int n_attached) {
  return n_attached * s.strings.mass * s.gravity;
}

// The force a tethered balloon's string puts on the balloon under the tethers model: its weight
// and its air drag, both at the balloon's end (see StringSpec::mass).
inline Vec3 string_pull(const SceneSpec& s, const Vec3& balloon_v) {
  return s.strings.mass * s.gravity - s.strings.drag * (balloon_v - s.air.wind);
}

// The force on one balloon of the tethers model at rest, straight up: its buoyancy at its own
// height, its weight and its string's. Its tether passes this on to the house.
inline double tether_lift(const SceneSpec& s, double balloon_y, double lift_factor = 1.0) {
  return s.balloons.buoyancy * lift_factor * density_ratio(s.air, s.ground.height, balloon_y) +
         (s.balloons.mass + s.strings.mass) * s.gravity.y;
}

// Linear air drag relative to the wind.
inline Vec3 linear_drag(double coefficient, const Vec3& velocity, const Vec3& wind) {
  return -coefficient * (velocity - wind);
}

// Pressure of the relative wind w on a cloth cell of area S with unit normal n: S (w . n) n.
inline Vec3 cloth_wind(double area, const Vec3& w, const Vec3& n) {
  const double wn = w.x * n.x + w.y * n.y + w.z * n.z;
  return area * wn * n;
}

// Altitude equilibrium of the original model: n * lift * exp(-y/H) = M g + n w_s  =>  y = H ln(n
// lift / (M g + n w_s)), w_s the weight of a string (0 in the seed).
// Returns the ground height when the balloons cannot lift the house.
// lift_units: the attached balloons' lift factors added up (balloon_lift_factor; < 0: n_attached).
inline double equilibrium_altitude(const SceneSpec& s, int n_attached, double lift_units = -1.0) {
  const double w = (s.house.mass + n_attached * s.strings.mass) * std::abs(s.gravity.y);
  const double l = (lift_units < 0.0 ? n_attached : lift_units) * s.balloons.lift;
  if (l <= w || s.air.scale_height <= 0.0) return s.ground.height;
  return s.ground.height + s.air.scale_height * std::log(l / w);
}

// The tethers model's equilibrium: the house hovers where the balloons' lifts, each at its own
// height above the house (heights[i], its centre over the house's base), add up to the house's
// weight: sum_i (B rho(y + h_i) / rho0 - (m + m_s) g) = M g, which with rho = rho0 exp(-(y -
// ground) / H) is y = ground + H ln(B sum_i exp(-h_i / H) / ((M + n (m + m_s)) g)). The ground
// height when they cannot lift it (or in uniform air, where no height balances).
// factors: each balloon's lift factor (balloon_lift_factor), in the order of heights; empty: 1.
template <class Heights>
double tethers_equilibrium_altitude(const SceneSpec& s, const Heights& heights,
                                    const std::vector<double>& factors = {}) {
  const double g = std::abs(s.gravity.y);
  double lift = 0.0;
  double n = 0.0;
  size_t i = 0;
  for (double h : heights) {
    const double f = i < factors.size() ? factors[i] : 1.0;
    lift += s.balloons.buoyancy * f * std::exp(-h / s.air.scale_height);
    n += 1.0, ++i;
  }
  const double w = (s.house.mass + n * (s.balloons.mass + s.strings.mass)) * g;
  if (lift <= w || s.air.scale_height <= 0.0) return s.ground.height;
  return s.ground.height + s.air.scale_height * std::log(lift / w);
}

// Motor: each key event adds per_event along an axis, capped per axis.
inline Vec3 cap_thrust(const ThrustSpec& t, const Vec3& thrust) {
  auto c = [&](double v) { return std::clamp(v, -t.max, t.max); };
  return {c(thrust.x), c(thrust.y), c(thrust.z)};
}

}  // namespace lahaut::forces
