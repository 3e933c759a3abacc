// `seed`: the original student project's scene, with its numbers and units. SceneSpec's
// defaults are these numbers; this builder names them for the record.
#include "scenes.hpp"

namespace lahaut {

SceneSpec seed_scene() {
  SceneSpec s;
  s.name = "seed";
  s.description = "The original Là-Haut scene: weight 4, lift e^(-y/10) per balloon, 10-particle strings";
  s.gravity = {0.0, -0.4, 0.0};
  s.house.mass = 10.0;  // weight 10 g = 4
  s.house.chimney = {-0.4, 2.9, 0.8};
  s.house.drag = 1.0;
  s.balloons.count = 5;
  s.balloons.buoyancy = 5.0;
  s.balloons.lift = 1.0;
  s.balloons.drag = 0.9;
  s.strings.length = 4.0;
  s.strings.length_jitter = 0.5;
  s.strings.particles = 10;
  s.strings.stiffness = 300.0;
  s.strings.damping = 8.0;
  s.air.scale_height = 10.0;
  s.curtains.count = 2;
  s.curtains.rows = s.curtains.cols = 12;
  s.birds.count = 20;  // the original's flock
  return s;
}

}  // namespace lahaut
