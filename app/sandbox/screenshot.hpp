// Screenshots of the sandbox window: the back buffer read after the panels are drawn (what the
// user sees), written as PNG.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lahaut::sandbox {

// lahaut_YYYYmmdd_HHMMSS.png in the current directory (_2, _3, ... if taken twice in a second).
std::filesystem::path timestamped_screenshot_name();
// The bound read framebuffer (the window's back buffer), width*height*3 bytes, rows top down.
std::vector<uint8_t> read_back_buffer(int width, int height);
// Throws std::runtime_error naming the file when it cannot be written.
void write_png(const std::filesystem::path& file, int width, int height,
               const std::vector<uint8_t>& rgb);

}  // namespace lahaut::sandbox
