#include "divergence.hpp"

#include <cstdio>

namespace lahaut {

std::string divergence_parameters(const SceneSpec& spec, double dt, int substeps,
                                  std::string_view part) {
  const bool curtain = part.substr(0, 7) == "curtain";
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s.stiffness = %g, %s.damping = %g, dt = %g, substeps = %d, balloons.lift = %g",
                curtain ? "curtains" : "strings",
                curtain ? spec.curtains.stiffness : spec.strings.stiffness,
                curtain ? "curtains" : "strings",
                curtain ? spec.curtains.damping : spec.strings.damping, dt, substeps,
                spec.balloons.lift);
  return buf;
}

}  // namespace lahaut
