// Where the generated assets live: $LAHAUT_ASSETS if set, else the source tree's assets/
// (LAHAUT_ASSET_DIR, a compile definition of lahaut_assets). Also the one sink for warnings
// about missing optional assets, shared by the loaders here and the renderer's fallbacks.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

namespace lahaut::assets {

std::filesystem::path asset_dir();
std::filesystem::path asset_path(std::string_view relative);  // asset_dir() / relative

// Where warnings about missing optional assets go (fallback geometry, textures). Defaults to
// std::cerr; set to nullptr to silence them (tests, fuzzers).
void set_warning_stream(std::ostream* out);
void warn(const std::string& message);

}  // namespace lahaut::assets
