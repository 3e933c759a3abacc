#include "render/image_io.hpp"

#include <stb_image_write.h>

#include "render/render_error.hpp"

namespace lahaut::render {

void write_png(const std::filesystem::path& file, int width, int height, const std::vector<uint8_t>& rgb) {
  if (rgb.size() < static_cast<size_t>(width) * height * 3) throw RenderError("cannot write " + file.string() + ": short image");
  stbi_flip_vertically_on_write(0);  // read_rgb already turned GL's bottom-up rows top-down
  if (stbi_write_png(file.string().c_str(), width, height, 3, rgb.data(), width * 3) == 0)
    throw RenderError("cannot write " + file.string());
}

}  // namespace lahaut::render
