#include "sim/scripted_controls.hpp"

#include <algorithm>
#include <cmath>

namespace lahaut {

ScriptedControls::ScriptedControls(double seconds, double dt, const ThrustSpec& thrust)
    : steps_(std::max(0L, std::lround(seconds / dt))),
      boost_(std::lround(seconds / 3.0 / dt)),
      release_(std::lround(2.0 * seconds / 3.0 / dt)),
      thrust_{thrust.max, 0.0, 0.0} {}

ScriptedControls::Phase ScriptedControls::phase(long step) const {
  if (step < boost_) return Phase::kLiftOff;
  if (step < release_) return Phase::kBoost;
  return Phase::kCoast;
}

const char* ScriptedControls::phase_name(Phase p) {
  switch (p) {
    case Phase::kLiftOff: return "lift-off";
    case Phase::kBoost: return "boost";
    case Phase::kCoast: return "coast";
  }
  return "?";
}

Controls ScriptedControls::at(long step, int attached) const {
  Controls c;
  if (phase(step) == Phase::kBoost) c.thrust = thrust_;
  if (step == release_) c.release_balloons = released_of(attached);
  return c;
}

}  // namespace lahaut
