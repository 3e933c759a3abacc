// What both backends share about divergence: the string stretch beyond which a run has diverged,
// and the tail of the message, the parameters the run had when it blew up (the string's or the
// curtain's springs, the step, its substeps, the lift), so that a report says at what values.
#pragma once

#include <string>
#include <string_view>

#include "scene_spec.hpp"

namespace lahaut {

// An attached string whose knot is further from its anchor than (1 + this) times its length.
inline constexpr double kMaxStringStretch = 10.0;

// "strings.stiffness = 300, strings.damping = 0.5, dt = 0.0167, substeps = 1, balloons.lift = 1";
// for a part named "curtain ..." the curtains' stiffness and damping instead of the strings'.
std::string divergence_parameters(const SceneSpec& spec, double dt, int substeps,
                                  std::string_view part);

}  // namespace lahaut
