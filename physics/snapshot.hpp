// WorldSnapshot: what the renderer, the animation layer and the tools read of a world.
// Both backends fill it the same way, so readers never know which one runs.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace lahaut {

struct BalloonView {
  glm::vec3 position;     // centre of the big sphere
  glm::quat orientation;  // rotates +y onto the balloon's axis (knot below, along -axis)
  float radius;           // big sphere
  float small_radius;     // small sphere, centred `offset` below the big one along the axis
  float offset;
  glm::vec3 color;        // linear RGB
  bool attached;
  glm::vec3 velocity;     // of the big sphere's centre; for readers of the state, not drawn
};

struct CurtainView {
  int rows = 0, cols = 0;
  std::vector<glm::vec3> points;  // row-major, row 0 is pinned to the rod
};

struct WorldSnapshot {
  double time = 0.0;
  glm::vec3 house_position{0.0f};  // centre of the base
  glm::vec3 house_velocity{0.0f};
  glm::vec3 house_size{1.0f};
  glm::vec3 thrust{0.0f};
  std::vector<BalloonView> balloons;
  // String polylines packed one after another: string i is
  // string_points[string_offsets[i] .. string_offsets[i+1]). A sleeping string has 2 points.
  std::vector<glm::vec3> string_points;
  std::vector<uint32_t> string_offsets;
  std::vector<CurtainView> curtains;

  void clear() {
    balloons.clear();
    string_points.clear();
    string_offsets.assign(1, 0);
    curtains.clear();
  }
};

}  // namespace lahaut
