#include "render/scaled_view.hpp"

#include <epoxy/gl.h>

#include <algorithm>

namespace lahaut::render {

ScaledView::ScaledView() : program_(ShaderProgram::from_assets("upscale", "upscale")) { glGenVertexArrays(1, &vao_); }

ScaledView::~ScaledView() { glDeleteVertexArrays(1, &vao_); }

Viewport ScaledView::begin(int width, int height, int samples) {
  width = std::max(1, width);
  height = std::max(1, height);
  if (!target_ || target_->width() != width || target_->height() != height || samples != samples_asked_) {
    target_.reset();
    target_.emplace(width, height, samples);
    samples_asked_ = samples;
  }
  target_->bind();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  return {0, 0, width, height};
}

void ScaledView::end(unsigned fbo, const Viewport& dst) {
  target_->resolve();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(dst.x, dst.y, dst.width, dst.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  program_.use();
  program_.set("u_image", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, target_->resolved_texture());
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace lahaut::render
