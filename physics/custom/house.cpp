// The house's semi-implicit Euler step with ground contact and Coulomb friction.
#include "custom/house.hpp"

#include <algorithm>
#include <cmath>

#include "forces.hpp"

namespace lahaut::custom {

void house_update_velocity(HouseState& house, const SceneSpec& spec, int n_attached, double lift_units,
                           const Vec3& wind, const Vec3& thrust, double h) {
  if (spec.house.fixed) {
    house.v = Vec3{0.0};
    house.accel = Vec3{0.0};
    return;
  }
  const double m = spec.house.mass;
  const double c = spec.house.drag;
  Vec3 f = forces::weight(spec, m) + thrust;
  Vec3 v;
  if (forces::lift_by_tethers(spec)) {
    // The balloons were solved against the house as an immovable anchor and their pull comes a
    // substep late. Taken alone that overshoots when the canopy is as heavy as the house (each
    // substep the balloons hand back the momentum they took to follow the house's last change,
    // a multiplier of -canopy/house). So the tied balloons count in the house's inertia here and
    // what they took is handed back: exact when they all move with the house, and never
    // oscillating when some do not (the multiplier is then between 0 and 1).
    const double carried = n_attached * spec.balloons.mass;
    f += house.pull / h;
    v = ((m + carried) * house.v + h * (f + c * wind) + carried * h * house.accel) /
        (m + carried + h * c);
  } else {
    f += forces::house_lift(spec, lift_units, house.p.y) + forces::seed_string_weight(spec, n_attached);
    // Linear drag taken implicitly: the same terminal velocity as forces::linear_drag, but
    // stable for any drag coefficient someone dials in live.
    v = (house.v + h * (f + c * wind) / m) / (1.0 + h * c / m);
  }

  const bool on_ground = house.p.y <= spec.ground.height + 1e-9;
  if (on_ground && v.y <= 0.0) {
    // Resting: the ground takes what pushes down, and friction eats horizontal speed up to
    // mu N h / m per step without reversing it (so a push weaker than mu N never slides it).
    const double normal = std::max(0.0, -(f.y + c * wind.y));
    v.y = 0.0;
    const double dv = h * spec.ground.friction * normal / m;
    const double vh = std::sqrt(v.x * v.x + v.z * v.z);
    if (vh <= dv) {
      v.x = v.z = 0.0;
    } else {
      const double k = (vh - dv) / vh;
      v.x *= k;
      v.z *= k;
    }
  }
  house.accel = (v - house.v) / h;
  house.v = v;
}

void house_move(HouseState& house, const SceneSpec& spec, double h) {
  if (spec.house.fixed) return;
  house.p += h * house.v;
  if (house.p.y < spec.ground.height) {
    house.p.y = spec.ground.height;
    house.v.y = std::max(house.v.y, 0.0);
  }
}

}  // namespace lahaut::custom
