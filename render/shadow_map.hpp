// ShadowMap: the sun's depth map. An orthographic light frustum is fitted each frame around the
// shadow casters (house, canopy) and where their shadows land on the ground.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/camera.hpp"

namespace lahaut::render {

class ShadowMap {
 public:
  explicit ShadowMap(int size = 2048);
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  // towards_sun: unit vector from the scene to the sun; ground_y: the plane shadows fall on.
  void fit(const Bounds& casters, const glm::vec3& towards_sun, float ground_y);
  void begin() const;  // binds the depth FBO, clears it, sets the viewport and polygon offset
  void end() const;    // restores the polygon offset (the caller rebinds its target)
  void bind_texture(int unit) const;

  const glm::mat4& light_matrix() const { return light_matrix_; }  // world -> light clip space
  int size() const { return size_; }
  float world_texel() const { return world_texel_; }  // world size of one texel

 private:
  int size_;
  unsigned fbo_ = 0, depth_ = 0;
  glm::mat4 light_matrix_{1.0f};
  float world_texel_ = 0.01f;
};

}  // namespace lahaut::render
