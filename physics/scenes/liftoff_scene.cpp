// `liftoff`: the film's lift-off: 20,622 balloons (its count at lift-off) burst out above the
// house standing on its lawn; pulled by twice the flying shots' balloons it climbs under film's
// cloud canopy made large enough to hold them (see assets/scenes/liftoff.toml).
#include "scenes.hpp"

namespace lahaut {

SceneSpec liftoff_scene() {
  SceneSpec s = film_scene();
  s.name = "liftoff";
  s.description = "The film's lift-off: 20,622 balloons lift the house off its lawn";
  s.house.position = {0.0, 0.0, 0.0};
  s.balloons.count = 20622;
  s.strings.length_jitter = 22.7;  // without the cloud: twice the ball's volume, 18 x 2^(1/3)
  // The cloud holds what grows as size^3: 23.8 held about 10,950, so 20,622 want
  // 23.8 (20622 / 10950)^(1/3) = 29.4, and a little room; its bottom stays 6.8 above the
  // chimney (its height is 0.546 of its size: 16.2, centred 6.8 + 8.1 up).
  s.canopy.size = 29.6;
  s.canopy.offset = {0.0, 14.9, 0.0};
  return s;
}

}  // namespace lahaut
