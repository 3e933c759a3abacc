// The asset directory lookup and the warning sink (asset_paths.hpp).
#include "asset_io/asset_paths.hpp"

#include <cstdlib>
#include <iostream>

namespace lahaut::assets {

namespace {
std::ostream* g_warnings = &std::cerr;
}

std::filesystem::path asset_dir() {
  if (const char* env = std::getenv("LAHAUT_ASSETS"); env != nullptr && *env != '\0') return env;
  return LAHAUT_ASSET_DIR;
}

std::filesystem::path asset_path(std::string_view relative) { return asset_dir() / std::filesystem::path(relative); }

void set_warning_stream(std::ostream* out) { g_warnings = out; }

void warn(const std::string& message) {
  if (g_warnings != nullptr) *g_warnings << "lahaut: warning: " << message << "\n";
}

}  // namespace lahaut::assets
