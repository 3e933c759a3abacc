#include "divergence.hpp"

#include <cstdio>

namespace lahaut {

std::string divergence_parameters(const SceneSpec& spec, double dt, int substeps,
                                  std::string_view part) {
  const bool curtain = part.substr(0, 7) == "curtain";
  // What lifts the house: the seed's per-balloon lift, or (the tethers) each balloon's buoyancy.
  const bool tethers = spec.house.lift_model == "tethers";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s.stiffness = %g, %s.damping = %g, dt = %g, substeps = %d, %s = %g",
                curtain ? "curtains" : "strings",
                curtain ? spec.curtains.stiffness : spec.strings.stiffness,
                curtain ? "curtains" : "strings",
                curtain ? spec.curtains.damping : spec.strings.damping, dt, substeps,
                tethers ? "balloons.buoyancy" : "balloons.lift",
                tethers ? spec.balloons.buoyancy : spec.balloons.lift);
  return buf;
}

}  // namespace lahaut

#include <algorithm>
#include <cmath>
#include <limits>

#include "air_gusts.hpp"
#include "backend.hpp"
#include "forces.hpp"

namespace lahaut {

namespace {
// The largest buoyancy on one balloon: under canopy.size_by_height a balloon of scale s lifts
// (s / s_mean)^3 of balloons.buoyancy (forces::balloon_lift_factor), the largest s being
// scale_max times the ratio's larger end.
double largest_buoyancy(const SceneSpec& s) {
  const BalloonSpec& b = s.balloons;
  if (!(s.canopy.size_by_height > 0.0)) return std::abs(b.buoyancy);
  const double q = std::max(1.0, s.canopy.size_by_height) * b.scale_max / (0.5 * (b.scale_min + b.scale_max));
  return std::abs(b.buoyancy) * q * q * q;
}
}  // namespace

double kinetic_energy_bound(const SceneSpec& s, int balloons, double house_speed, double max_reach) {
  const BalloonSpec& b = s.balloons;
  const double buoyancy = largest_buoyancy(s);
  if (!(b.drag > 0.0)) return std::numeric_limits<double>::infinity();
  const double g = std::sqrt(s.gravity.x * s.gravity.x + s.gravity.y * s.gravity.y + s.gravity.z * s.gravity.z);
  const Vec3& w = s.air.wind;
  const double wind = std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z) + AirGusts::max_speed(s.air);
  const double relative = (buoyancy + b.mass * g) / b.drag + wind + std::sqrt(2.0) * b.spawn_speed;
  const double n = std::max(0, balloons);
  const double cloth = std::max(0, s.curtains.count) * double(s.curtains.rows) * double(s.curtains.cols);
  const double mass = (s.house.fixed ? 0.0 : s.house.mass) + n * b.mass +
                      n * std::max(0, s.strings.particles) * s.strings.particle_mass +
                      cloth * s.curtains.particle_mass;
  const double v = house_speed + relative;
  const double swing = 2.0 * std::max(0.0, max_reach);
  const double work = n * (buoyancy + (b.mass + std::max(0, s.strings.particles) * s.strings.particle_mass) * g) * swing +
                      cloth * s.curtains.particle_mass * std::abs(s.curtains.gravity) * 2.0 * s.curtains.tallest();
  return kEnergyMargin * (0.5 * mass * v * v + work);
}

double balloon_rise_speed(const SceneSpec& s, double y) {
  const BalloonSpec& b = s.balloons;
  if (!(b.drag > 0.0)) return std::numeric_limits<double>::infinity();
  // The fastest balloon's: under canopy.size_by_height the largest lifts more than balloons.buoyancy
  // (largest_buoyancy; the same as balloon_buoyancy when off).
  const double buoyancy = largest_buoyancy(s) * (b.buoyancy < 0.0 ? -1.0 : 1.0);
  return std::max(0.0, (buoyancy * forces::density_ratio(s.air, s.ground.height, y) + b.mass * s.gravity.y) / b.drag);
}

SoundnessWatch::Finding SoundnessWatch::check(const SceneSpec& spec, const StepStats& st, int balloons,
                                              const Vec3& house_position, const Vec3& house_velocity,
                                              double max_reach) {
  const double house_speed = std::sqrt(house_velocity.x * house_velocity.x + house_velocity.y * house_velocity.y +
                                       house_velocity.z * house_velocity.z);
  const double bound = kinetic_energy_bound(spec, balloons, house_speed, max_reach);
  const double rise = house_velocity.y - spec.air.wind.y;
  const double canopy_rise = balloon_rise_speed(spec, house_position.y);
  overlap_steps = st.max_penetration_ratio > kGarbageOverlap ? overlap_steps + 1 : 0;
  stretch_steps = st.max_string_stretch > kGarbageStretch ? stretch_steps + 1 : 0;
  energy_steps = st.kinetic_energy > bound ? energy_steps + 1 : 0;
  // Under the tethers the house's lift is the canopy's own pull, so it climbs no faster than its
  // balloons rise, plus what the motor can add: at most its cap over the drag of everything it
  // pushes (house, balloons and strings). Faster is a house thrown by garbage.
  double can_rise = canopy_rise;
  if (forces::lift_by_tethers(spec)) {
    const double drag = spec.house.drag + st.balloons_attached * (spec.balloons.drag + spec.strings.drag);
    can_rise += drag > 0.0 ? spec.thrust.max / drag : std::numeric_limits<double>::infinity();
  }
  const bool lifted = !spec.house.fixed && st.balloons_attached > 0;
  outrun_lag = lifted ? std::max(0.0, outrun_lag + (rise - can_rise) * spec.dt) : 0.0;
  char buf[200];
  if (overlap_steps > kGarbageSteps) {
    std::snprintf(buf, sizeof buf, "overlap %.0f%% of a radius, past the %.0f%% bound for %d steps",
                  100.0 * st.max_penetration_ratio, 100.0 * kGarbageOverlap, overlap_steps);
    return {"balloons", buf};
  }
  if (stretch_steps > kGarbageSteps) {
    std::snprintf(buf, sizeof buf, "stretched to %.3g times their length, past %.3g for %d steps",
                  1.0 + st.max_string_stretch, 1.0 + kGarbageStretch, stretch_steps);
    return {"strings", buf};
  }
  if (energy_steps > kGarbageSteps) {
    std::snprintf(buf, sizeof buf,
                  "kinetic energy %.4g, past the %.4g the scene's forces can give, for %d steps",
                  st.kinetic_energy, bound, energy_steps);
    return {"world", buf};
  }
  if (outrun_lag > kOutrunLag * max_reach) {
    std::snprintf(buf, sizeof buf,
                  "rises at %.3g, faster than its balloons can (%.3g at its altitude), and has left them "
                  "%.3g behind (past %.0f%% of their reach): the lift of %d balloons outruns the canopy it comes from",
                  rise, can_rise, outrun_lag, 100.0 * kOutrunLag, st.balloons_attached);
    return {"house", buf};
  }
  return {};
}

}  // namespace lahaut
