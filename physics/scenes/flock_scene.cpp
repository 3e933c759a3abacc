// `flock`: the birds around a moving target, no balloons. The house floats weightless (no
// gravity) 8 units up and a steady wind carries it along x at up to 1 unit/s (drag 1, mass 10:
// it reaches the wind's speed in about 10 s), so the flock has a target to follow.
#include "scenes.hpp"

namespace lahaut {

SceneSpec flock_scene() {
  SceneSpec s = seed_scene();
  s.name = "flock";
  s.description = "20 birds following a weightless house that drifts in the wind, no balloons";
  s.gravity = {0.0, 0.0, 0.0};
  s.house.position = {0.0, 8.0, 0.0};
  s.balloons.count = 0;
  s.curtains.count = 0;
  s.air.wind = {1.0, 0.0, 0.0};
  s.birds.count = 20;
  return s;
}

}  // namespace lahaut
