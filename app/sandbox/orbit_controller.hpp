// OrbitController: the sandbox camera. Left drag orbits (yaw, pitch) around a target, the wheel
// zooms (distance), right drag pans the target in the view plane. In follow mode (the default)
// the target rides with the house and its canopy, smoothed, and a pan is kept as an offset
// from it, so a rising house stays in the picture.
#pragma once

#include <glm/vec3.hpp>

#include "physics/snapshot.hpp"
#include "render/camera.hpp"

namespace lahaut::sandbox {

class OrbitController {
 public:
  enum class Drag { kNone, kOrbit, kPan };

  // The renderer's "default" preset for this snapshot, as yaw, pitch, distance and target.
  void frame(const WorldSnapshot& snapshot, float aspect);
  // Mouse, in window pixels; the viewport height scales pan and orbit speed.
  void begin_drag(Drag kind, double x, double y);
  void end_drag() { drag_ = Drag::kNone; }
  void move_to(double x, double y, int viewport_height);
  void zoom(double wheel_steps);
  // Per frame: follows the house when on.
  void update(const WorldSnapshot& snapshot, double wall_dt);

  render::Camera camera() const;
  Drag dragging() const { return drag_; }
  bool follow() const { return follow_; }
  void set_follow(bool on);
  bool framed() const { return framed_; }

 private:
  static glm::vec3 follow_point(const WorldSnapshot& snapshot);
  float yaw_ = 32.0f, pitch_ = 4.0f, distance_ = 20.0f;
  glm::vec3 target_{0.0f, 3.0f,
                    0.0f};  // what the camera looks at (follow point + pan_ in follow mode)
  glm::vec3 followed_{0.0f, 3.0f, 0.0f};  // the smoothed follow point
  glm::vec3 pan_{0.0f};
  bool follow_ = true, framed_ = false;
  Drag drag_ = Drag::kNone;
  double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace lahaut::sandbox
