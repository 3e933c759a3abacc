// `film`: the flying shots of Pixar's "Up": 10,297 balloons (the count of the film's flying
// shots) on strings gathered at the chimney, laid out in the built-in cloud canopy (a rounded,
// slightly irregular mass wider than it is tall, canopy_builtin_shapes.hpp), the house flying at
// a stable height, curtains in the windows, 200 birds. assets/scenes/film.toml states the same
// numbers and how they were chosen; a test checks that the two agree.
#include "scenes.hpp"

namespace lahaut {

SceneSpec film_scene() {
  SceneSpec s = seed_scene();
  s.name = "film";
  s.description =
      "The film's flying house: 10,297 balloons in a cloud above the chimney, flying at a stable height";
  s.house.chimney = {-0.4, 3.35, 0.8};  // top of the brick chimney of the generated house mesh
  s.house.position = {0.0, 10.0, 0.0};  // at its equilibrium altitude y* = 10, at rest
  s.house.lift_model = "tethers";
  s.house.mass = 19150.0;               // the cloud canopy's pull at y* = 10 (film.toml)
  s.house.drag = 5100.0;                // the ball canopy's house's, 0.3 of 17,000 (the canopy's own: 9,300)
  // The motor at the seed's speeds: 1.2 for each unit of drag (5,100 + 10,297 x 0.99 = 15,300).
  s.thrust.per_event = 6100.0;
  s.thrust.max = 18300.0;
  s.air.scale_height = 20.0;            // the cloud is 13 units tall: H = 10 would thin by e^1.3 across it
  s.balloons.count = 10297;
  s.balloons.lift = 0.0006404666488103829;  // 4 e^(10/20) / 10297: n lift e^(-y*/H) = weight 4
  s.balloons.palette = {
      {0.86, 0.08, 0.10}, {0.97, 0.42, 0.05}, {0.99, 0.80, 0.06}, {0.55, 0.80, 0.10},
      {0.05, 0.50, 0.20}, {0.25, 0.62, 0.95}, {0.08, 0.25, 0.80}, {0.45, 0.15, 0.70},
      {0.95, 0.35, 0.65}, {0.99, 0.70, 0.75}, {0.00, 0.62, 0.58}, {0.99, 0.60, 0.02},
  };
  // Without a canopy shape (stress clears it) the strings' lengths make the canopy: a ball 18
  // across, 6 above the chimney. With the cloud each string is cut to reach its balloon.
  s.strings.length = 6.0;
  s.strings.length_jitter = 18.0;
  s.strings.length_profile = "ball";
  s.strings.anchor_spread = 0.25;  // a bundle tied around the chimney's top
  s.strings.mass = kStringMass;    // 3% of a balloon's net lift (scenes.hpp)
  s.strings.drag = kStringDrag;
  s.curtains.count = 2;
  s.curtains.rows = s.curtains.cols = 10;
  s.curtains.width = 0.8;
  s.curtains.height = 1.0;
  s.curtains.rods = {{-1.1, 1.95, 1.42}, {1.1, 1.95, 1.42}};  // inside the two front windows
  s.birds.count = 200;
  // The film's canopy: the built-in cloud, 23.8 across (it holds about 10,950), its bounds
  // (23.8 x 13.0 x 19.3) centred 13.3 above the chimney, a shaper of stiffness 300 keeping it.
  s.canopy.shape = "cloud";
  s.canopy.size = 23.8;
  s.canopy.offset = {0.0, 13.3, 0.0};
  s.canopy.hold = 300.0;
  return s;
}

}  // namespace lahaut
