#include "render/texture.hpp"

#include <epoxy/gl.h>
#include <stb_image.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>

#include "render/render_error.hpp"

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

namespace {

// stb_image's terse reasons, in words a user can act on.
std::string decode_failure(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return "file not found";
  if (std::filesystem::file_size(file, ec) == 0) return "empty file";
  const std::string why = stbi_failure_reason() != nullptr ? stbi_failure_reason() : "";
  if (why == "unknown image type") return "not an image (no PNG, JPEG, BMP, TGA, GIF, HDR or PNM header)";
  if (why == "outofdata" || why == "bad zlib header" || why.rfind("bad ", 0) == 0)
    return "truncated or corrupt image (" + why + ")";
  if (why == "outofmem" || why == "too large") return "image too large (" + why + ")";
  return why.empty() ? "unreadable" : why;
}

}  // namespace

Image load_image(const std::filesystem::path& file) {
  int w = 0, h = 0, channels = 0;
  stbi_set_flip_vertically_on_load(0);
  unsigned char* data = stbi_load(file.string().c_str(), &w, &h, &channels, 3);
  if (data == nullptr) throw RenderError("cannot load texture " + file.string() + ": " + decode_failure(file));
  Image img{w, h, std::vector<uint8_t>(data, data + static_cast<size_t>(w) * h * 3)};
  stbi_image_free(data);
  return img;
}

Texture make_texture(const Image& image, bool srgb) {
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

Texture make_cubemap(const std::array<Image, 6>& faces, bool srgb) {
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

Image make_image(int width, int height, const std::function<glm::vec3(float, float)>& texel) {
  Image img{width, height, std::vector<uint8_t>(static_cast<size_t>(width) * height * 3)};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const glm::vec3 c = glm::clamp(texel((x + 0.5f) / width, (y + 0.5f) / height), 0.0f, 1.0f);
      for (int k = 0; k < 3; ++k)
        img.rgb[(static_cast<size_t>(y) * width + x) * 3 + k] = static_cast<uint8_t>(std::lround(c[k] * 255.0f));
    }
  return img;
}

std::array<Image, 6> make_cube_faces(int size, const std::function<glm::vec3(const glm::vec3&)>& colour) {
  // Direction of texel (s, t) of each face, from the GL spec's cube map selection table.
  const auto dir = [](int face, float s, float t) -> glm::vec3 {
    const float sc = 2 * s - 1, tc = 2 * t - 1;
    switch (face) {
      case 0: return {1, -tc, -sc};
      case 1: return {-1, -tc, sc};
      case 2: return {sc, 1, tc};
      case 3: return {sc, -1, -tc};
      case 4: return {sc, -tc, 1};
      default: return {-sc, -tc, -1};
    }
  };
  std::array<Image, 6> faces;
  for (int f = 0; f < 6; ++f)
    faces[f] = make_image(size, size, [&](float s, float t) { return colour(glm::normalize(dir(f, s, t))); });
  return faces;
}

}  // namespace lahaut::render
