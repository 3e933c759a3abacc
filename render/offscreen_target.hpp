// OffscreenTarget: a multisampled framebuffer (colour + depth) of a given size, resolved into a
// single-sample texture before the pixels are read back or drawn elsewhere (ScaledView). Draw
// between bind() and read_rgb() / resolve().
#pragma once

#include <cstdint>
#include <vector>

namespace lahaut::render {

class OffscreenTarget {
 public:
  // Needs a current context. Throws RenderError for a size the GL cannot make.
  OffscreenTarget(int width, int height, int samples = 4);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  void bind() const;  // binds the multisampled FBO for drawing and sets the viewport
  // Resolves the samples and returns width*height*3 bytes, rows top to bottom.
  std::vector<uint8_t> read_rgb() const;
  void read_rgb(std::vector<uint8_t>& out) const;
  // Resolves the samples into resolved_texture() (RGBA8, linear filtering, clamped edges).
  void resolve() const;
  unsigned resolved_texture() const { return resolve_color_; }

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  unsigned fbo() const { return msaa_fbo_; }

 private:
  int width_, height_, samples_;
  unsigned msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;
  unsigned resolve_fbo_ = 0, resolve_color_ = 0;  // the colour: a texture
};

}  // namespace lahaut::render
