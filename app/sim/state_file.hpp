// A Simulation's saved state on disk (`lahaut step --save-state FILE` / `--load-state FILE`):
// the bytes of Simulation::save_state behind a magic line, so that any other file is refused with
// one line naming it instead of being read as a state.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lahaut {

// Both throw SceneError ("FILE: reason") when the file cannot be written or read, or is not a
// saved state.
void write_state_file(const std::string& path, const std::vector<uint8_t>& state);
std::vector<uint8_t> read_state_file(const std::string& path);

}  // namespace lahaut
