#include "scene_notices.hpp"

#include <cmath>

#include "forces.hpp"
#include "scene_keys.hpp"

namespace lahaut {

std::vector<std::string> scene_notices(const SceneSpec& s) {
  std::vector<std::string> out;
  const int n = s.balloons.count;
  if (s.house.fixed || n <= 0 || s.strings.mass <= 0.0) return out;
  const double g = std::abs(s.gravity.y);
  const double w = s.house.mass * g;
  // The most the balloons can lift: all of them at the ground's density. Only what the strings'
  // weight tips over is noticed (a scene with too few balloons says so by staying down).
  double most, without_strings;
  if (forces::lift_by_tethers(s)) {
    most = n * forces::tether_lift(s, s.ground.height);
    without_strings = most + n * s.strings.mass * g;
  } else {
    without_strings = n * s.balloons.lift;
    most = without_strings - n * s.strings.mass * g;
  }
  if (most <= w && without_strings > w)
    out.push_back("strings.mass = " + scene_keys::format_double(s.strings.mass) + ": with their strings' weight the " +
                  std::to_string(n) + " balloons lift at most " + scene_keys::format_double(std::max(0.0, most)) +
                  " against the house's weight " + scene_keys::format_double(w) +
                  ": the house can never leave the ground");
  return out;
}

}  // namespace lahaut
