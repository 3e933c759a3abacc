// Camera: a look-at camera (eye, target, vertical field of view) and the named presets, each a
// function of the snapshot (the house's box and the canopy's bounding box), so every frame of a
// rising house is framed.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "physics/snapshot.hpp"

namespace lahaut::render {

struct Camera {
  glm::vec3 eye{0.0f, 3.0f, 20.0f};
  glm::vec3 target{0.0f, 3.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_deg = 40.0f;
  float near_plane = 0.1f;
  float far_plane = 600.0f;

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

struct Bounds {
  glm::vec3 min{0.0f}, max{0.0f};
  bool empty = true;
  void add(const glm::vec3& p);
  void add(const Bounds& b);
  glm::vec3 centre() const { return 0.5f * (min + max); }
  glm::vec3 size() const { return max - min; }
};

// The house in world space: its walls (snapshot.house_size) plus roof and porch margins.
Bounds house_bounds(const WorldSnapshot& snapshot);
// Attached balloons (big spheres) in world space; a few far-off strays are left out
// (the 2nd..98th percentile per axis) so one runaway balloon does not shrink the picture.
Bounds canopy_bounds(const WorldSnapshot& snapshot);

// "default", "front", "side", "top", "follow", "back" (close on the exhaust pipes).
const std::vector<std::string>& camera_preset_names();
// nullopt for an unknown name. aspect = width / height.
std::optional<Camera> camera_preset(std::string_view name, const WorldSnapshot& snapshot, float aspect);

// A camera looking at target from yaw (around +y, 0 = from +z), pitch (up from the horizon),
// both in degrees, at distance; for the sandbox's orbit control.
Camera orbit_camera(const glm::vec3& target, float yaw_deg, float pitch_deg, float distance, float fov_y_deg = 40.0f);
struct Sphere {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
};
// The camera at that direction, looking at target, whose frustum holds every sphere with a
// margin (a fraction of the frame on each side).
Camera fit_camera(const std::vector<Sphere>& spheres, const glm::vec3& target, float yaw_deg, float pitch_deg,
                  float aspect, float margin = 0.06f, float fov_y_deg = 40.0f);
Camera fit_camera(const Bounds& bounds, const glm::vec3& target, float yaw_deg, float pitch_deg, float aspect,
                  float margin = 0.06f, float fov_y_deg = 40.0f);
// What the presets frame: the house box's corners and the canopy's balloons (strays left out).
std::vector<Sphere> framing_spheres(const WorldSnapshot& snapshot);

// Where a world point lands in a width x height image: x right, y down (pixel rows from the
// top), z the window depth in [0, 1]; nullopt behind the camera.
std::optional<glm::vec3> project_to_pixel(const Camera& camera, int width, int height, const glm::vec3& world);

}  // namespace lahaut::render
