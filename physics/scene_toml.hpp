// Loading scenes: by name from the registry, or from a TOML file that may `extends` a named
// scene or another file and override any field. Every error is a SceneError naming the file,
// the key and the reason.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scene_error.hpp"
#include "scene_spec.hpp"

namespace lahaut {

// A registered scene name ("seed", "balloon", ...) or a path to a .toml file.
SceneSpec resolve_scene(std::string_view name_or_path);
SceneSpec load_scene_file(const std::filesystem::path& file);
// `source` names the text in error messages; `base_dir` resolves a relative `extends`.
SceneSpec load_scene_string(std::string_view toml_text, const std::string& source,
                            const std::filesystem::path& base_dir);
// Checks every value for sense (finite, positive where it must be, counts that fit in memory).
// `where` prefixes the message (a file name or "scene NAME").
void validate_scene(const SceneSpec& spec, const std::string& where);
// The memory a scene holds once built and stepping, in bytes, on the named backend ("custom",
// "bullet"; "" for both at once, as `lahaut compare` runs them), calibrated on measured resident
// memory (scene_validate.cpp), with a margin: it errs high.
double estimate_scene_bytes(const SceneSpec& spec, std::string_view backend = "");
// The memory a scene may need before validate_scene refuses it: the machine's physical memory,
// capped at 16 GiB.
double scene_memory_limit_bytes();
// A byte count for messages: "4.0 GiB", "155 GiB".
std::string bytes_text(double bytes);
// The whole spec as TOML, every key given, loadable again with load_scene_string.
std::string scene_to_toml(const SceneSpec& spec);
// Field by field over every key of the format (NaN equals NaN). On a difference, names the first
// key that differs ("balloons.count") in *first_difference.
bool scene_equal(const SceneSpec& a, const SceneSpec& b, std::string* first_difference = nullptr);

}  // namespace lahaut
