// ThrustControl: the motor as the arrow keys (and the Controls' arrow buttons) drive it.
// Each press or key repeat of an arrow adds +-thrust.per_event along its axis (left/right: x,
// up/down: z), capped at +-thrust.max per axis; an axis drops back to zero as soon as neither
// of its two arrows is held. Header-only and GL-free, so tests include it directly.
#pragma once

#include <algorithm>
#include <array>

#include "physics/scene_spec.hpp"

namespace lahaut::sandbox {

enum class Arrow { kLeft = 0, kRight = 1, kUp = 2, kDown = 3 };

class ThrustControl {
 public:
  // A key press or an auto-repeat of a held key: one "key event" of the original.
  void press(Arrow a, const ThrustSpec& t) {
    held_[index(a)] = true;
    double& axis = component(a);
    axis = std::clamp(axis + sign(a) * t.per_event, -t.max, t.max);
  }
  void release(Arrow a) {
    held_[index(a)] = false;
    const bool horizontal = a == Arrow::kLeft || a == Arrow::kRight;
    if (horizontal && !held(Arrow::kLeft) && !held(Arrow::kRight)) thrust_.x = 0.0;
    if (!horizontal && !held(Arrow::kUp) && !held(Arrow::kDown)) thrust_.z = 0.0;
  }
  // Focus lost, scene reset: nothing is held any more.
  void clear() {
    held_.fill(false);
    thrust_ = Vec3{0.0};
  }
  bool held(Arrow a) const { return held_[index(a)]; }
  bool firing() const { return thrust_.x != 0.0 || thrust_.z != 0.0; }
  const Vec3& thrust() const { return thrust_; }

 private:
  static int index(Arrow a) { return static_cast<int>(a); }
  // Up pushes away from the default camera (which looks down -z), down towards it.
  static double sign(Arrow a) { return (a == Arrow::kRight || a == Arrow::kDown) ? 1.0 : -1.0; }
  double& component(Arrow a) {
    return (a == Arrow::kLeft || a == Arrow::kRight) ? thrust_.x : thrust_.z;
  }

  std::array<bool, 4> held_{};
  Vec3 thrust_{0.0};
};

}  // namespace lahaut::sandbox
