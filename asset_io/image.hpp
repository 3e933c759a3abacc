// Images on the CPU: 8-bit RGB pixels decoded with stb_image, PNGs written with stb_image_write,
// and procedural images for missing files. No GL: the renderer uploads what load_image returns
// (render/texture.hpp).
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

namespace lahaut::assets {

// 8-bit RGB pixels, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

// Throws AssetError "cannot load texture FILE: reason" when the file is missing or cannot be decoded.
Image load_image(const std::filesystem::path& file);

// Writes rows top to bottom (as OffscreenTarget::read_rgb returns them).
// Throws AssetError "cannot write FILE" when the file cannot be written.
void write_png(const std::filesystem::path& file, int width, int height, const std::vector<uint8_t>& rgb);

// Procedural images for missing files. `texel(u, v)` returns linear-ish colour in [0, 1].
Image make_image(int width, int height, const std::function<glm::vec3(float u, float v)>& texel);
// A cubemap face by direction: colour(dir) for each texel of each face, in GL's face order
// (+x, -x, +y, -y, +z, -z) and layout.
std::array<Image, 6> make_cube_faces(int size, const std::function<glm::vec3(const glm::vec3& dir)>& colour);

}  // namespace lahaut::assets
