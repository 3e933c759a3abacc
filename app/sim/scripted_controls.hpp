// ScriptedControls: the flight `lahaut compare` flies on every backend, as a timeline over T
// seconds: lift-off with the motor off for the first third, a boost along +x at the thrust cap for
// the second, then a third of the attached balloons released at 2T/3 and a coast to the end.
// The same steps get the same controls on every backend, so their runs can be compared row by row.
#pragma once

#include <string>

#include "physics/backend.hpp"

namespace lahaut {

class ScriptedControls {
 public:
  enum class Phase { kLiftOff, kBoost, kCoast };

  // seconds: the whole flight T; dt: the scene's fixed step.
  ScriptedControls(double seconds, double dt, const ThrustSpec& thrust);

  // The controls of step `step` (which starts at step * dt), given the balloons attached before
  // it: the release step lets go of a third of them (rounded to the nearest).
  Controls at(long step, int attached) const;
  Phase phase(long step) const;
  static const char* phase_name(Phase p);

  long steps() const { return steps_; }
  long boost_step() const { return boost_; }      // first step of the boost (at T/3)
  long release_step() const { return release_; }  // the step that releases (at 2T/3)
  static int released_of(int attached) { return (attached + 1) / 3; }

 private:
  long steps_, boost_, release_;
  Vec3 thrust_;
};

}  // namespace lahaut
