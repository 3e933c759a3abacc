// `up`: the default scene. The house on its lawn under a canopy of a few hundred balloons in
// the film's colours (saturated, one light tint), strings gathered at the chimney, ready to lift off.
// The balloons lift the house through their tethers (house.lift_model = "tethers"); the house's
// mass is set so that the 400 settle it near 9.16 units up, where the seed model's lift of 0.025
// a balloon settled it (assets/scenes/up.toml gives the arithmetic).
#include "scenes.hpp"

namespace lahaut {

SceneSpec up_scene() {
  SceneSpec s = seed_scene();
  s.name = "up";
  s.description = "The house on its lawn under a canopy of 400 balloons, ready to lift off";
  s.house.chimney = {-0.4, 3.35, 0.8};  // top of the brick chimney of the generated house mesh
  s.house.lift_model = "tethers";
  s.house.mass = 260.0;  // settles at 9.16 under the 400 balloons' pull (up.toml)
  s.house.drag = 26.0;   // the seed's drag per unit mass
  // The motor moves the whole flying system at the seed's speeds: its cap over the drag of house,
  // balloons and strings (26 + 400 x 0.99 = 422) is the seed's 1.2 over its house's 1.
  s.thrust.per_event = 170.0;
  s.thrust.max = 510.0;
  s.balloons.count = 400;
  s.balloons.capacity = 2000;
  s.balloons.lift = 0.025;  // 400 * 0.025 = 10 = 2.5 x the house's weight of 4
  s.balloons.palette = {
      {0.86, 0.08, 0.10}, {0.97, 0.42, 0.05}, {0.99, 0.80, 0.06}, {0.55, 0.80, 0.10},
      {0.05, 0.50, 0.20}, {0.25, 0.62, 0.95}, {0.08, 0.25, 0.80}, {0.45, 0.15, 0.70},
      {0.95, 0.35, 0.65}, {0.99, 0.70, 0.75}, {0.00, 0.62, 0.58}, {0.99, 0.60, 0.02},
  };
  s.strings.length = 5.0;
  s.strings.length_jitter = 2.0;
  s.strings.anchor_spread = 0.15;
  s.strings.mass = kStringMass;  // 3% of a balloon's net lift (scenes.hpp)
  s.strings.drag = kStringDrag;
  s.curtains.count = 2;
  s.curtains.rows = s.curtains.cols = 10;
  s.curtains.width = 0.8;
  s.curtains.height = 1.0;
  s.curtains.rods = {{-1.1, 1.95, 1.42}, {1.1, 1.95, 1.42}};  // inside the two front windows
  return s;
}

}  // namespace lahaut
