// `film_flight`: the film's canopy carried forward by a steady wind, so that every string stays
// awake (in `film` the house hovers still and its strings fall asleep as they settle). The
// speed issue's measure of a flying canopy: what a step costs when nothing may sleep
// (assets/scenes/film_flight.toml states the same).
#include "scenes.hpp"

namespace lahaut {

SceneSpec film_flight_scene() {
  SceneSpec s = film_scene();
  s.name = "film_flight";
  s.description = "The film's flying house carried forward by a steady wind: every string awake";
  // 3 units/s along +x, about the seed motor's top speed: the canopy (film's cloud) trails and
  // swings behind the house, and after 10 s all 10,297 strings are awake (film's: 9,404; under
  // the ball, after 40 s 10,267 were).
  s.air.wind = {3.0, 0.0, 0.0};
  return s;
}

}  // namespace lahaut
