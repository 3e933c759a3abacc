// AnimSnapshot: what the renderer draws of the animation layer, as plain data (glm and std
// only), so that lahaut_render depends on no class of lahaut_anim. AnimWorld::snapshot fills
// it after each step; SceneRenderer::draw takes it (optional) beside the WorldSnapshot.
#pragma once

#include <array>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace lahaut {

// Radius samples per pipe, evenly spaced from the base (s = 0) to the mouth (s = 1): one per
// ring of the pipe mesh the vertex shader deforms (render's kPipeRings must match).
inline constexpr int kAnimPipeRings = 32;

struct AnimBird {
  glm::vec3 position{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // model +z forward (beak), +y up
  float flap = 0.0f;   // morph weight: 0 wings up, 1 wings down (overshoots by the extrapolation)
  float scale = 1.0f;  // the bird mesh's wingspan is about 1
  glm::vec3 velocity{0.0f};  // for readers of the state (the Python module); not drawn
};

struct AnimPipe {
  glm::vec3 base{0.0f};                // world, s = 0 (on the house wall)
  glm::vec3 axis{0.0f, 0.0f, -1.0f};   // unit, base to mouth
  float radius = 0.05f;                // rest radius r0
  float length = 0.3f;
  std::array<float, kAnimPipeRings> profile{};  // radius / r0 at each ring (bulges, bell)
};

struct AnimBillboard {
  glm::vec3 position{0.0f};
  float size = 0.0f;          // side of the camera-facing quad
  glm::vec4 color{0.0f};      // linear RGB, alpha
  float glow = 0.0f;          // 0 smoke (lit by the sky and the sun), 1 flame (emits light)
};

struct AnimSnapshot {
  std::vector<AnimBird> birds;
  std::vector<AnimPipe> pipes;
  std::vector<AnimBillboard> billboards;  // smoke and flames, in no particular order
  bool motor_on = false;
  float bell = 0.0f;  // 0 closed .. 1 open

  void clear() {
    birds.clear();
    pipes.clear();
    billboards.clear();
    motor_on = false;
    bell = 0.0f;
  }
};

}  // namespace lahaut
