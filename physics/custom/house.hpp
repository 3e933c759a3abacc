// The house: a box that only translates. Weight, the balloons' lift (through their tethers, or
// the original's formula at the house: house.lift_model), linear drag, thrust, and ground
// contact with Coulomb friction.
#pragma once

#include "scene_spec.hpp"

namespace lahaut::custom {

struct HouseState {
  Vec3 p{0.0};  // centre of the base, world
  Vec3 v{0.0};
  Vec3 accel{0.0};  // of the last substep; wakes sleeping strings
  // The tethers model: the impulse the balloons gave the house in the last substep (through
  // their tethers and by pressing on its walls), which it takes in the next (BalloonSolver::
  // house_impulse).
  Vec3 pull{0.0};
};

// The velocity half of a semi-implicit Euler step. The balloons' velocity constraints need the
// house's new velocity while it is still at its old position, hence two halves. n_attached
// balloons are tied to it, lift_units their lift factors added up (forces::house_lift); wind: the
// air's velocity at the house (air.wind and the gusts there), which its drag sees.
void house_update_velocity(HouseState& house, const SceneSpec& spec, int n_attached, double lift_units,
                           const Vec3& wind, const Vec3& thrust, double h);
// The position half: x += h v, then never below the ground.
void house_move(HouseState& house, const SceneSpec& spec, double h);

}  // namespace lahaut::custom
