// `liftoff`: the film's lift-off: 20,622 balloons (its count at lift-off) burst out above the
// house standing on its lawn; pulled by twice the flying shots' balloons it climbs toward 14.3
// under a ball of balloons twice the film's in volume (see assets/scenes/liftoff.toml).
#include "scenes.hpp"

namespace lahaut {

SceneSpec liftoff_scene() {
  SceneSpec s = film_scene();
  s.name = "liftoff";
  s.description = "The film's lift-off: 20,622 balloons lift the house off its lawn";
  s.house.position = {0.0, 0.0, 0.0};
  s.balloons.count = 20622;
  s.strings.length_jitter = 22.7;  // twice the balloons, twice the ball's volume: 18 x 2^(1/3)
  return s;
}

}  // namespace lahaut
