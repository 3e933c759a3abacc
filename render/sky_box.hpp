// SkyBox: the sky cubemap (assets/textures/sky_{px,nx,py,ny,pz,nz}.png, or a procedural blue
// gradient with a pale horizon when they are missing), drawn as a full-screen triangle behind
// everything. Its horizon colour is the fog colour of the rest of the scene.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/frame_stats.hpp"
#include "render/shader_program.hpp"
#include "render/texture.hpp"

namespace lahaut::render {

class SkyBox {
 public:
  SkyBox();  // loads the cubemap (warns and falls back when a face is missing) and its shader
  ~SkyBox();
  SkyBox(const SkyBox&) = delete;
  SkyBox& operator=(const SkyBox&) = delete;

  void draw(FrameStats& stats, const glm::mat4& view, const glm::mat4& projection, const glm::vec3& towards_sun) const;
  void bind_cubemap(int unit) const { cubemap_.bind(unit); }
  glm::vec3 horizon_color() const { return horizon_; }  // linear
  glm::vec3 zenith_color() const { return zenith_; }    // linear
  bool procedural() const { return procedural_; }

 private:
  Texture cubemap_;
  ShaderProgram program_;
  unsigned vao_ = 0;
  glm::vec3 horizon_{0.7f, 0.82f, 0.95f}, zenith_{0.2f, 0.45f, 0.9f};
  bool procedural_ = false;
};

// The procedural sky's colour in a direction (linear): deep blue above, pale at the horizon,
// a soft greenish-grey below.
glm::vec3 procedural_sky(const glm::vec3& dir);

}  // namespace lahaut::render
