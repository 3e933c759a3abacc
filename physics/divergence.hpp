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

namespace lahaut {

struct StepStats;

// A run can be garbage while every number is finite: balloons that start (or are pushed) deep
// inside each other and stay there, strings held far past their length, kinetic energy that no
// force of the scene could have given. SoundnessWatch reads each step's StepStats and reports
// such a run as diverged, with the same kind of message as a non-finite one. The bounds sit far
// past what a sound run reaches (docs/robustness.md: overlaps stay under 5% of a radius, stretch
// under 2%), and a bound must be broken for kGarbageSteps steps in a row, so that one bad
// contact or a string snapping taut is not called garbage.
// The accuracy bounds a sound run stays within. A run past them that is not garbage is still
// reported: its summary says "within_bounds": false and which bound it broke (run_summary.cpp).
inline constexpr double kAccuracyOverlap = 0.05;  // deepest overlap, in the smaller sphere's radius
inline constexpr double kAccuracyStretch = 0.02;  // attached string longer than 1.02 times its length
inline constexpr double kGarbageOverlap = 0.5;   // deepest overlap, in the smaller sphere's radius
inline constexpr double kGarbageStretch = 0.5;   // attached string longer than 1.5 times its length
inline constexpr int kGarbageSteps = 10;         // steps in a row past a bound
// The kinetic energy bound is this many times what the scene's forces can give: every moving
// mass (house, balloons, string particles, curtain particles) at the house's speed plus the
// fastest a balloon can move relative to it (its terminal speed under the largest force the scene
// puts on it, (buoyancy + weight) / drag, plus the wind and the spawn speed of added balloons),
// plus the work those forces do over the widest swing a tethered part can make relative to the
// house (twice the longest reach: a balloon tipped over falls, a curtain swings).
inline constexpr double kEnergyMargin = 2.0;
// The seed's lift model puts the balloons' lift on the house and lets the tethers carry the
// balloons along: it holds while the tethers are taut, that is while the balloons can rise as fast
// as the house. While the house rises faster than a balloon's terminal rise speed ((buoyancy -
// weight) / drag, relative to the air, at the house's altitude: its canopy is higher, in thinner
// air, and slower), the canopy falls behind by the difference; once it is behind by this fraction
// of the longest reach, the house is ramming balloons that cannot keep up (lift far past the
// house's weight, such as seed at 100 balloons), and the run is reported. The lag shrinks again
// at the rate the balloons are faster than the house.
inline constexpr double kOutrunLag = 0.25;
// A balloon's terminal rise speed relative to the air at altitude y (infinity without drag, 0 for
// a balloon that does not rise); under canopy.size_by_height the largest balloon's.
double balloon_rise_speed(const SceneSpec& spec, double y);

// The kinetic energy no sound run of this scene with `balloons` balloons, the longest reaching
// max_reach from its anchor, exceeds while its house moves at house_speed (infinity when the
// balloons have no drag: no terminal speed).
double kinetic_energy_bound(const SceneSpec& spec, int balloons, double house_speed, double max_reach);

class SoundnessWatch {
 public:
  struct Finding {
    std::string part;  // "balloons", "world" or "strings"; empty while sound
    std::string why;
  };
  // After each step: counts the steps in a row past each bound; a finding once one has lasted
  // more than kGarbageSteps.
  Finding check(const SceneSpec& spec, const StepStats& stats, int balloons, const Vec3& house_position,
                const Vec3& house_velocity, double max_reach);
  // The counters, for a backend's saved state.
  int overlap_steps = 0, stretch_steps = 0, energy_steps = 0;
  double outrun_lag = 0.0;  // how far the canopy has fallen behind its rising house
};

}  // namespace lahaut
