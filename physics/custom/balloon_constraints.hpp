// The balloons' one-sided constraints against the world: the tether (a balloon stays within
// string + offset + small radius of its anchor), the ground and the house box. Inelastic: the
// velocity pass removes the violating normal component relative to what the balloon leans on,
// the position pass projects back and removes what is left of that component; neither adds
// energy (the original's impulse back did).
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
// One sweep over all balloons, positions; the tether goes last, so it holds exactly. Each
// correction also removes the approach that caused it, at most (never more than the balloon's
// own speed into the constraint): an overlap that was there before the step costs no energy.
void project_world_positions(BalloonSet& b, const HouseFrame& house, double h);

}  // namespace lahaut::custom
