// `balloon`: a single balloon on its string, tied to a house that does not move.
#include "scenes.hpp"

namespace lahaut {

SceneSpec balloon_scene() {
  SceneSpec s = seed_scene();
  s.name = "balloon";
  s.description = "One tethered balloon over a fixed house";
  s.house.fixed = true;
  s.balloons.count = 1;
  s.strings.length_jitter = 0.0;
  s.curtains.count = 0;
  s.birds.count = 0;
  return s;
}

}  // namespace lahaut
