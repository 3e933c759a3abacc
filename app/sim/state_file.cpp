#include "sim/state_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include "physics/scene_error.hpp"

namespace lahaut {
namespace {

constexpr char kMagic[] = "LAHAUT-STATE 1\n";
constexpr size_t kMagicSize = sizeof kMagic - 1;

}  // namespace

void write_state_file(const std::string& path, const std::vector<uint8_t>& state) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw SceneError(path + ": cannot write the state file");
  out.write(kMagic, kMagicSize);
  out.write(reinterpret_cast<const char*>(state.data()), static_cast<std::streamsize>(state.size()));
  if (!out.flush()) throw SceneError(path + ": cannot write the state file");
}

std::vector<uint8_t> read_state_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot read the state file");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kMagicSize || std::memcmp(bytes.data(), kMagic, kMagicSize) != 0)
    throw SceneError(path + ": not a lahaut state file (written by lahaut step --save-state)");
  bytes.erase(bytes.begin(), bytes.begin() + kMagicSize);
  return bytes;
}

}  // namespace lahaut
