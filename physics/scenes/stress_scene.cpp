// `stress`: Pixar's stress test of its canopy system, 125,000 balloons, on the film's house. The
// canopy is not film's cloud but the strings' "ball" length profile, its diameter
// 18 (125,000 / 10,297)^(1/3) = 41.4 so that it holds twelve times the film's balloons at the
// film's packing; the house is made heavy enough to hover where it starts
// (assets/scenes/stress.toml states the same).
#include "scenes.hpp"

namespace lahaut {

SceneSpec stress_scene() {
  SceneSpec s = film_scene();
  s.name = "stress";
  s.description = "Pixar's stress test: 125,000 balloons on the film's house, hovering";
  s.balloons.count = 125000;
  s.strings.length = 6.0;  // the ball starts 6 above the chimney, as film's
  s.strings.length_jitter = 41.4;
  s.strings.length_profile = "ball";
  // Not film's cloud (it holds about 10,950): no shape, so the strings' ball is the canopy (film's
  // canopy.size, offset and hold then act on nothing).
  s.canopy.shape.clear();
  // The 125,000 balloons rest 10 to 51 above the house's base at y = 10: their tethers pull
  // sum(5 e^(-y_i / 20)) - 125,000 (1 + 0.345) 0.4 = 25,005 up, a mass of 62,500 under g = 0.4.
  s.house.mass = 62500.0;
  s.house.drag = 18750.0;  // film's drag per unit mass (0.3)
  // The motor at the seed's speeds: 1.2 for each unit of drag (18,750 + 125,000 x 0.99).
  s.thrust.max = 171000.0;
  s.thrust.per_event = 57000.0;
  return s;
}

}  // namespace lahaut
