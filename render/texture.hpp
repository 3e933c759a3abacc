// Texture: a 2D texture or a cubemap owned by RAII, uploaded from the images the asset library
// decodes or makes (asset_io/image.hpp). Colour images are uploaded as sRGB so the GPU decodes
// them to linear before lighting. GL upload only: no decoding here.
#pragma once

#include <array>

#include "asset_io/image.hpp"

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

// Mipmapped, repeating, anisotropic where the GL has it. srgb: colour data (decoded to linear).
Texture make_texture(const assets::Image& image, bool srgb = true);
// Six faces in the order +x, -x, +y, -y, +z, -z (GL's), each square and the same size.
Texture make_cubemap(const std::array<assets::Image, 6>& faces, bool srgb = true);

}  // namespace lahaut::render
