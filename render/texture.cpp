// GL textures from decoded images (texture.hpp).
#include "render/texture.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <string>
#include <utility>

namespace lahaut::render {

Texture::~Texture() {
  if (id_ != 0) glDeleteTextures(1, &id_);
}

Texture::Texture(Texture&& o) noexcept : id_(std::exchange(o.id_, 0)), target_(o.target_) {}

Texture& Texture::operator=(Texture&& o) noexcept {
  if (this != &o) {
    if (id_ != 0) glDeleteTextures(1, &id_);
    id_ = std::exchange(o.id_, 0);
    target_ = o.target_;
  }
  return *this;
}

void Texture::bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(target_, id_);
}

namespace {

// Anisotropic filtering sharpens the lawn towards the horizon on a GPU, but Mesa's software
// rasterisers do it in a slow loop (it made a 320x180 frame take 1.8 s instead of 0.13 s under
// llvmpipe), so there it is off.
float anisotropy() {
  static const float level = [] {
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string name = r != nullptr ? r : "";
    if (name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos) return 1.0f;
    if (!epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic") && epoxy_gl_version() < 46) return 1.0f;
    GLfloat max_aniso = 1.0f;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &max_aniso);
    return std::min(8.0f, max_aniso);
  }();
  return level;
}

}  // namespace

Texture make_texture(const assets::Image& image, bool srgb) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // GL's first row is t = 0, and a mesh's v = 0 is the bottom of its image: upload bottom row first.
  const size_t row = static_cast<size_t>(image.width) * 3;
  std::vector<uint8_t> flipped(image.rgb.size());
  for (int y = 0; y < image.height; ++y)
    std::copy_n(&image.rgb[(image.height - 1 - y) * row], row, &flipped[y * row]);
  glTexImage2D(GL_TEXTURE_2D, 0, srgb ? GL_SRGB8 : GL_RGB8, image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
               flipped.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  if (const float aniso = anisotropy(); aniso > 1.0f) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, aniso);
  glBindTexture(GL_TEXTURE_2D, 0);
  return Texture(id, GL_TEXTURE_2D);
}

Texture make_cubemap(const std::array<assets::Image, 6>& faces, bool srgb) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_CUBE_MAP, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Cubemap faces are addressed with t = 0 at the first row: images go in as they are stored.
  for (int i = 0; i < 6; ++i)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, 0, srgb ? GL_SRGB8 : GL_RGB8, faces[i].width, faces[i].height, 0,
                 GL_RGB, GL_UNSIGNED_BYTE, faces[i].rgb.data());
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, w, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  return Texture(id, GL_TEXTURE_CUBE_MAP);
}

}  // namespace lahaut::render
