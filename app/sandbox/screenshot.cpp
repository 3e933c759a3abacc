#include "sandbox/screenshot.hpp"

#include <epoxy/gl.h>
#include <stb_image_write.h>

#include <algorithm>
#include <ctime>
#include <stdexcept>

namespace lahaut::sandbox {

std::filesystem::path timestamped_screenshot_name() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d_%H%M%S", &local);
  std::filesystem::path name = std::string("lahaut_") + stamp + ".png";
  for (int i = 2; std::filesystem::exists(name); ++i)
    name = std::string("lahaut_") + stamp + "_" + std::to_string(i) + ".png";
  return name;
}

std::vector<uint8_t> read_back_buffer(int width, int height) {
  std::vector<uint8_t> bottom_up(static_cast<size_t>(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  std::vector<uint8_t> rgb(bottom_up.size());
  const size_t row = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::copy_n(bottom_up.data() + (height - 1 - y) * row, row, rgb.data() + y * row);
  return rgb;
}

void write_png(const std::filesystem::path& file, int width, int height,
               const std::vector<uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() < static_cast<size_t>(width) * height * 3)
    throw std::runtime_error(file.string() + ": nothing to write (empty window)");
  if (stbi_write_png(file.string().c_str(), width, height, 3, rgb.data(), width * 3) == 0)
    throw std::runtime_error(file.string() + ": cannot write the PNG file");
}

}  // namespace lahaut::sandbox
