#include "sim/run_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "physics/divergence.hpp"
#include "physics/forces.hpp"

namespace lahaut {

std::string hex64(uint64_t v) {
  char buf[19];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

nlohmann::json RunSummary::to_json(const Simulation& sim) const {
  const StepStats st = sim.stats();
  const WorldSnapshot& snap = sim.snapshot();
  const auto vec = [](const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  nlohmann::json j;
  j["scene"] = sim.spec().name;
  j["backend"] = sim.backend_name();
  j["seed"] = sim.spec().seed;
  j["steps"] = sim.steps();
  j["dt"] = sim.spec().dt;
  j["sim_seconds"] = sim.time();
  j["wall_ms_per_step"] = median(sim.step_ms());
  j["wall_ms_p95"] = percentile(sim.step_ms(), 0.95);
  j["house_altitude"] = snap.house_position.y;
  j["house_position"] = vec(snap.house_position);
  j["house_velocity"] = vec(snap.house_velocity);
  {
    // Where the strings are tied and the collider's box, world (what a house mesh made of them).
    const Vec3 p(snap.house_position), size = sim.spec().house.size;
    const Vec3 anchor = p + sim.spec().house.chimney, lo = p - Vec3(size.x, 0.0, size.z) * 0.5,
               hi = p + Vec3(size.x * 0.5, size.y, size.z * 0.5);
    j["house_anchor"] = {anchor.x, anchor.y, anchor.z};
    j["house_bounds"] = {{lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z}};
  }
  j["balloons_attached"] = st.balloons_attached;
  {
    // The attached balloons' lift in balloons of the mean size (canopy.size_by_height: each lifts
    // (s / s_mean)^3 of one; else their count): what the canopy's total lift is stated in.
    double units = 0.0;
    for (const BalloonView& b : snap.balloons)
      if (b.attached) units += forces::balloon_lift_factor(sim.spec(), b.radius);
    j["balloon_lift_units"] = units;
  }
  j["balloons_free"] = st.balloons_free;
  j["max_string_stretch"] = sim.maxima().string_stretch;
  j["max_penetration"] = sim.maxima().penetration;
  j["max_penetration_ratio"] = sim.maxima().penetration_ratio;
  // Strings as capsules of strings.radius into other balloons' spheres, in string radii
  // (strings.collide says whether they are pushed out).
  j["max_string_penetration"] = sim.maxima().string_penetration;
  j["final_string_penetration"] = st.max_string_penetration;
  j["strings_collide"] = sim.spec().strings.collide;
  j["final_string_stretch"] = st.max_string_stretch;
  j["final_penetration"] = st.max_penetration;
  j["strings_awake"] = st.strings_awake;
  j["kinetic_energy"] = st.kinetic_energy;
  j["house_pull"] = nlohmann::json::array({st.house_pull.x, st.house_pull.y, st.house_pull.z});
  j["lift_model"] = sim.spec().house.lift_model;
  j["diverged"] = st.diverged;
  // Sound or said: a run past the accuracy bounds says so even where it is not garbage.
  std::string exceeded;
  if (sim.maxima().penetration_ratio > kAccuracyOverlap) exceeded = "overlap";
  if (sim.maxima().string_stretch > kAccuracyStretch) exceeded += exceeded.empty() ? "stretch" : ", stretch";
  j["within_bounds"] = exceeded.empty() && !st.diverged;
  j["bounds_exceeded"] = exceeded;
  j["divergence"] = st.divergence;
  j["state_hash"] = hex64(sim.state_hash());  // the physics, and the flock's and exhaust's parameters
  j["physics_hash"] = hex64(sim.backend().state_hash());  // the physics alone
  // The flock against the house, when there is one (the animation layer: no effect on the
  // physics).
  if (sim.anim().has_birds()) {
    const anim::FlockFigures f = sim.anim().flock_figures();
    j["birds"] = f.birds;
    j["min_bird_distance"] = f.min_bird_distance;
    j["mean_distance_to_house"] = f.mean_distance_to_house;
    j["birds_below_ground"] = f.birds_below_ground;
    j["birds_inside_house"] = f.birds_inside_house;
    j["abrupt_turns"] = f.abrupt_turns;
  }
  return j;
}

}  // namespace lahaut
