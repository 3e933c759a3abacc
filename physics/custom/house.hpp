// The house: a box that only translates. Weight, the balloons' lift (the original's model,
// evaluated at the house), linear drag, thrust, and ground contact with Coulomb friction.
#pragma once

#include "scene_spec.hpp"

namespace lahaut::custom {

struct HouseState {
  Vec3 p{0.0};  // centre of the base, world
  Vec3 v{0.0};
  Vec3 accel{0.0};  // of the last substep; wakes sleeping strings
};

// The velocity half of a semi-implicit Euler step. The balloons' velocity constraints need the
// house's new velocity while it is still at its old position, hence two halves.
void house_update_velocity(HouseState& house, const SceneSpec& spec, int n_attached,
                           const Vec3& thrust, double h);
// The position half: x += h v, then never below the ground.
void house_move(HouseState& house, const SceneSpec& spec, double h);

}  // namespace lahaut::custom
