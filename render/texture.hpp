// Texture: a 2D texture or a cubemap owned by RAII. Colour images are uploaded as sRGB so the
// GPU decodes them to linear before lighting. Loading uses stb_image.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

namespace lahaut::render {

class Texture {
 public:
  Texture() = default;
  Texture(unsigned id, unsigned target) : id_(id), target_(target) {}
  ~Texture();
  Texture(Texture&& o) noexcept;
  Texture& operator=(Texture&& o) noexcept;
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  void bind(int unit) const;
  unsigned id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  unsigned id_ = 0;
  unsigned target_ = 0;
};

// 8-bit RGB pixels, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

// Throws RenderError "cannot load texture FILE: reason" when the file exists but cannot be decoded.
Image load_image(const std::filesystem::path& file);
// Mipmapped, repeating, anisotropic where the GL has it. srgb: colour data (decoded to linear).
Texture make_texture(const Image& image, bool srgb = true);
// Six faces in the order +x, -x, +y, -y, +z, -z (GL's), each square and the same size.
Texture make_cubemap(const std::array<Image, 6>& faces, bool srgb = true);

// Procedural images for missing files. `texel(u, v)` returns linear-ish colour in [0, 1].
Image make_image(int width, int height, const std::function<glm::vec3(float u, float v)>& texel);
// A cubemap face by direction: colour(dir) for each texel of each face, following GL's face layout.
std::array<Image, 6> make_cube_faces(int size, const std::function<glm::vec3(const glm::vec3& dir)>& colour);

}  // namespace lahaut::render
