// `curtain`: one curtain hanging from a rod on a fixed house, blown by a steady wind.
#include "scenes.hpp"

namespace lahaut {

SceneSpec curtain_scene() {
  SceneSpec s = seed_scene();
  s.name = "curtain";
  s.description = "One curtain on a fixed rod in a steady wind";
  s.house.fixed = true;
  s.balloons.count = 0;
  s.curtains.count = 1;
  s.birds.count = 0;
  s.curtains.rods = {{0.0, 2.3, 1.4}};
  s.air.wind = {0.0, 0.0, 1.5};
  return s;
}

}  // namespace lahaut
