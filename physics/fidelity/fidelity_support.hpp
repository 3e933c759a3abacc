// What the fidelity cases share: the one-balloon test scene, a world built with its balloon
// placed where a case wants it (through the hot swap's build_from, so both backends start from
// the same numbers), and the balloon's mechanics in closed form.
#pragma once

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <string_view>

#include "backend.hpp"
#include "fidelity/fidelity.hpp"
#include "scenes/scenes.hpp"

namespace lahaut::fidelity {

constexpr double kPi = 3.14159265358979323846;

// One balloon on a string over a fixed house, in uniform air (scale_height 0: the buoyancy is the
// same at every height), weightless strings, nothing else in the scene.
inline SceneSpec one_balloon() {
  SceneSpec s = balloon_scene();
  s.air.scale_height = 0.0;
  s.strings.mass = 0.0;
  s.strings.drag = 0.0;
  s.curtains.count = 0;
  s.birds.count = 0;
  return s;
}

// A small `up`: 24 balloons lifting a house of 20 (drag 2) to about 9.4 units, no curtains, each
// string weighing `string_mass`. The tethers' altitude step flies it, and so do the tethers'
// and the canopy's tests (tether_lift_test, canopy_size_by_height_test).
inline SceneSpec small_up(double string_mass) {
  SceneSpec s = up_scene();
  s.balloons.count = 24;
  s.balloons.capacity = 0;
  s.house.mass = 20.0;
  s.house.drag = 2.0;
  s.curtains.count = 0;
  s.strings.mass = string_mass;
  return s;
}

inline double net_lift(const SceneSpec& s) {
  return s.balloons.buoyancy - s.balloons.mass * std::abs(s.gravity.y);
}

// Where the first balloon is tied (world) and how far its centre can be from there.
struct Tie {
  Vec3 anchor{0.0};
  double reach = 0.0;       // string + offset + small radius: the pendulum's length
  double knot_below = 0.0;  // knot below the centre along the axis
  double string_length = 0.0;
};

inline Tie tie_of(const WorldState& w) {
  const BalloonState& b = w.balloons.at(0);
  Tie t;
  t.anchor = w.house_position + b.anchor;
  t.knot_below = b.offset + b.small_radius;
  t.string_length = b.string_length;
  t.reach = t.string_length + t.knot_below;
  return t;
}

// The orientation that turns +y onto the unit vector u (u not -y).
inline glm::dquat up_onto(const Vec3& u) {
  const Vec3 y{0.0, 1.0, 0.0};
  const Vec3 axis = glm::cross(y, u);
  return glm::normalize(glm::dquat(1.0 + glm::dot(y, u), axis.x, axis.y, axis.z));
}

// Builds spec on the backend, then rebuilds it with balloon 0 at rest, its centre at `centre`
// and its axis `axis`, its string straight from the anchor to the knot.
inline std::unique_ptr<Backend> build_placed(std::string_view backend, const SceneSpec& spec,
                                             const Vec3& centre, const Vec3& axis) {
  std::unique_ptr<Backend> b = make_backend(backend);
  b->build(spec);
  WorldState w = b->export_state();
  const Tie t = tie_of(w);
  BalloonState& bs = w.balloons.at(0);
  bs.position = centre;
  bs.velocity = bs.angular_velocity = Vec3{0.0};
  bs.orientation = up_onto(glm::normalize(axis));
  const Vec3 knot = centre - glm::normalize(axis) * t.knot_below;
  const int n = w.string_points;
  for (int k = 0; k < n; ++k) {
    const double f = n > 1 ? static_cast<double>(k) / (n - 1) : 0.0;
    w.string_x.at(k) = t.anchor + f * (knot - t.anchor);
    w.string_v.at(k) = Vec3{0.0};
  }
  b->build_from(spec, w);
  return b;
}

inline Tie tie_in(std::string_view backend, const SceneSpec& spec) {
  std::unique_ptr<Backend> b = make_backend(backend);
  b->build(spec);
  return tie_of(b->export_state());
}

inline int steps_for(const SceneSpec& s, double seconds) {
  return static_cast<int>(std::lround(seconds / s.dt));
}

inline Vec3 to_d(const glm::vec3& v) { return Vec3{v.x, v.y, v.z}; }

}  // namespace lahaut::fidelity
