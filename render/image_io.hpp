// Writing pictures: PNG files through stb_image_write (rows top to bottom, as
// OffscreenTarget::read_rgb returns them).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace lahaut::render {

// Throws RenderError "cannot write FILE" when the file cannot be written.
void write_png(const std::filesystem::path& file, int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace lahaut::render
