// RunMaxima: the worst string stretch, balloon overlap and string penetration over every step of a run. Simulation
// keeps it inside step(), so a reader that looks only once a frame (the sandbox) or once at the
// end (`lahaut step --json`) misses no step's maximum.
#pragma once

#include <algorithm>

#include "physics/backend.hpp"

namespace lahaut {

struct RunMaxima {
  double string_stretch = 0.0;
  double penetration = 0.0;
  double penetration_ratio = 0.0;
  double string_penetration = 0.0;  // in string radii

  void observe(const StepStats& s) {
    string_stretch = std::max(string_stretch, s.max_string_stretch);
    penetration = std::max(penetration, s.max_penetration);
    penetration_ratio = std::max(penetration_ratio, s.max_penetration_ratio);
    string_penetration = std::max(string_penetration, s.max_string_penetration);
  }
};

}  // namespace lahaut
