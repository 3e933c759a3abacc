#include "scene_registry.hpp"

#include "scenes.hpp"

namespace lahaut {

const std::vector<SceneEntry>& scene_registry() {
  static const std::vector<SceneEntry> table = {
      {"up", "the default: the house on its lawn under 400 balloons, ready to lift off", &up_scene},
      {"seed", "the original project's scene: its numbers and units, 5 balloons, 2 curtains", &seed_scene},
      {"flock", "20 birds following a weightless house that drifts in the wind, no balloons", &flock_scene},
      {"balloon", "one balloon tethered to a fixed house", &balloon_scene},
      {"curtain", "one curtain on a fixed rod in a steady wind", &curtain_scene},
      {"film", "the film's flying house: 10,297 balloons in a cloud, flying at a stable height", &film_scene},
      {"liftoff", "the film's lift-off: 20,622 balloons lift the house off its lawn", &liftoff_scene},
      {"film_flight", "the film's flying house carried forward by a steady wind: every string awake",
       &film_flight_scene},
      {"stress", "Pixar's stress test: 125,000 balloons on the film's house", &stress_scene},
  };
  return table;
}

const SceneEntry* find_scene(std::string_view name) {
  for (const auto& e : scene_registry())
    if (e.name == name) return &e;
  return nullptr;
}

}  // namespace lahaut
