#include "sandbox/orbit_controller.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace lahaut::sandbox {

namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

glm::vec3 OrbitController::follow_point(const WorldSnapshot& s) {
  render::Bounds all = render::house_bounds(s);
  all.add(render::canopy_bounds(s));
  return all.empty ? glm::vec3(0.0f) : all.centre();
}

void OrbitController::frame(const WorldSnapshot& snapshot, float aspect) {
  const auto preset = render::camera_preset("default", snapshot, aspect);
  if (!preset) return;
  const glm::vec3 d = preset->eye - preset->target;
  distance_ = std::max(0.5f, glm::length(d));
  pitch_ = glm::degrees(std::asin(std::clamp(d.y / distance_, -1.0f, 1.0f)));
  yaw_ = glm::degrees(std::atan2(d.x, d.z));
  target_ = preset->target;
  followed_ = follow_point(snapshot);
  pan_ = target_ - followed_;
  framed_ = true;
}

void OrbitController::set_follow(bool on) {
  follow_ = on;
  pan_ = target_ - followed_;  // no jump either way
}

void OrbitController::begin_drag(Drag kind, double x, double y) {
  drag_ = kind;
  last_x_ = x;
  last_y_ = y;
}

void OrbitController::move_to(double x, double y, int viewport_height) {
  const double dx = x - last_x_, dy = y - last_y_;
  last_x_ = x;
  last_y_ = y;
  if (drag_ == Drag::kOrbit) {
    const float deg_per_px = 180.0f / static_cast<float>(std::max(200, viewport_height));
    yaw_ -= static_cast<float>(dx) * deg_per_px;
    pitch_ = std::clamp(pitch_ + static_cast<float>(dy) * deg_per_px, -85.0f, 89.0f);
    yaw_ = std::fmod(yaw_, 360.0f);
  } else if (drag_ == Drag::kPan) {
    // One pixel moves the target by what one pixel covers at the target's depth.
    const render::Camera c = camera();
    const float units_per_px = 2.0f * distance_ * std::tan(glm::radians(c.fov_y_deg) * 0.5f) /
                               static_cast<float>(std::max(1, viewport_height));
    const glm::vec3 forward = glm::normalize(c.target - c.eye);
    glm::vec3 right = glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f));
    right = glm::length(right) > 1e-4f ? glm::normalize(right) : glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 up = glm::cross(right, forward);
    const glm::vec3 shift =
        (-static_cast<float>(dx) * right + static_cast<float>(dy) * up) * units_per_px;
    target_ += shift;
    pan_ += shift;
  }
}

void OrbitController::zoom(double wheel_steps) {
  distance_ = std::clamp(distance_ * static_cast<float>(std::pow(0.88, wheel_steps)), 0.5f, 800.0f);
}

void OrbitController::update(const WorldSnapshot& snapshot, double wall_dt) {
  if (!follow_) return;
  const glm::vec3 p = follow_point(snapshot);
  if (!finite(p)) return;
  // Critically smoothed: the camera trails a fast climb by a fraction of a second, no jitter.
  const float k = 1.0f - static_cast<float>(std::exp(-6.0 * std::clamp(wall_dt, 0.0, 0.5)));
  followed_ += (p - followed_) * k;
  target_ = followed_ + pan_;
}

render::Camera OrbitController::camera() const {
  render::Camera c = render::orbit_camera(target_, yaw_, pitch_, distance_);
  c.near_plane = std::max(0.05f, distance_ * 0.01f);
  c.far_plane = distance_ * 4.0f + 400.0f;
  return c;
}

}  // namespace lahaut::sandbox
