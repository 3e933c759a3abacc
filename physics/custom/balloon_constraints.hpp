// The balloons' one-sided constraints against the world: the tether (a balloon stays within
// string + offset + small radius of its anchor), the ground and the house box. Inelastic: the
// velocity pass removes the violating normal component relative to what the balloon leans on,
// the position pass projects back; neither adds energy (the original's impulse back did).
#pragma once

#include "custom/balloon_set.hpp"

namespace lahaut::custom {

struct HouseFrame {
  Vec3 position;  // centre of the base
  Vec3 velocity;
  Vec3 size;
  double ground;
};

// One sweep over all balloons, velocities only.
void solve_world_velocities(BalloonSet& b, const HouseFrame& house);
// One sweep over all balloons, positions only; the tether goes last, so it holds exactly.
void project_world_positions(BalloonSet& b, const HouseFrame& house);

}  // namespace lahaut::custom
