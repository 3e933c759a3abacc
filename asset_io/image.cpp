// Image decoding and writing through stb (image.hpp); the procedural images.
#include "asset_io/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <string>

#include "asset_io/asset_error.hpp"

namespace lahaut::assets {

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
  if (data == nullptr) throw AssetError("cannot load texture " + file.string() + ": " + decode_failure(file));
  Image img{w, h, std::vector<uint8_t>(data, data + static_cast<size_t>(w) * h * 3)};
  stbi_image_free(data);
  return img;
}

namespace {

struct PngOut {
  std::FILE* file;
  bool failed = false;
};

}  // namespace

void write_png(const std::filesystem::path& file, int width, int height, const std::vector<uint8_t>& rgb) {
  if (rgb.size() < static_cast<size_t>(width) * height * 3) throw AssetError("cannot write " + file.string() + ": short image");
  stbi_flip_vertically_on_write(0);  // read_rgb already turned GL's bottom-up rows top-down
  // Through our own FILE, not stbi_write_png: that one ignores fwrite's result, so a full disk
  // or the file size limit would leave a cut PNG that reports success.
  PngOut out{std::fopen(file.c_str(), "wb")};
  if (out.file == nullptr) throw AssetError("cannot write " + file.string());
  const auto put = [](void* context, void* data, int size) {
    auto* o = static_cast<PngOut*>(context);
    if (!o->failed && std::fwrite(data, 1, static_cast<size_t>(size), o->file) != static_cast<size_t>(size))
      o->failed = true;
  };
  const bool encoded = stbi_write_png_to_func(put, &out, width, height, 3, rgb.data(), width * 3) != 0;
  const bool closed = std::fclose(out.file) == 0;
  if (!encoded || out.failed || !closed) throw AssetError("cannot write " + file.string());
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

}  // namespace lahaut::assets
