// ScaledView: a scene drawn at a fraction of a viewport's pixels, then stretched over the
// viewport (linear filtering): the resolution scale of the sandbox, for big scenes under a
// software renderer, whose cost is mostly per pixel. Draw between begin() and end(); any
// framebuffer can take the result (a multisampled window too: it is drawn, not blitted).
#pragma once

#include <optional>

#include "render/offscreen_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/shader_program.hpp"

namespace lahaut::render {

class ScaledView {
 public:
  ScaledView();  // needs a current context
  ~ScaledView();
  ScaledView(const ScaledView&) = delete;
  ScaledView& operator=(const ScaledView&) = delete;

  // Binds a width x height target of `samples` MSAA (remade when either changes), cleared, and
  // returns its viewport. Throws RenderError for a size the GL cannot make.
  Viewport begin(int width, int height, int samples);
  // Resolves the target and draws it over `dst` of the framebuffer `fbo`, which stays bound.
  void end(unsigned fbo, const Viewport& dst);

 private:
  std::optional<OffscreenTarget> target_;
  int samples_asked_ = -1;
  unsigned vao_ = 0;  // none of its own: the quad comes from gl_VertexID
  ShaderProgram program_;
};

}  // namespace lahaut::render
