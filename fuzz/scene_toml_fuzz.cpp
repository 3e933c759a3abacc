// libFuzzer target: bytes as a scene TOML file, through the whole loader (toml++ parse, `extends`,
// key table, type checks) and the validator. A SceneError is the expected answer to bad input;
// anything else (another exception, a sanitizer report, a hang) is a finding. A file that loads is
// written back (scene_to_toml) and must load again to the same scene.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "physics/scene_toml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  lahaut::SceneSpec spec;
  try {
    // A relative `extends` file resolves against the directory the fuzzer runs in; a
    // registered name ("seed", "up", ...) builds that scene.
    spec = lahaut::load_scene_string(text, "fuzz.toml", std::filesystem::path());
  } catch (const lahaut::SceneError&) {
    return 0;
  }
  const std::string written = lahaut::scene_to_toml(spec);
  std::string difference;
  try {
    const lahaut::SceneSpec again = lahaut::load_scene_string(written, "written.toml", std::filesystem::path());
    if (lahaut::scene_equal(spec, again, &difference)) return 0;
  } catch (const lahaut::SceneError& e) {
    difference = e.what();
  }
  std::fprintf(stderr, "a loaded scene did not survive scene_to_toml: %s\n--- written:\n%s\n", difference.c_str(),
               written.c_str());
  std::abort();
}
