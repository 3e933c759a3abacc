// Setting one scene key from a TOML value outside a file (the Python module's
// `scene["balloons.count"] = 50`): the same lookup, type checks, range checks and messages as a
// scene file's line, so a key is checked in one place whoever sets it.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <string_view>

#include "scene_spec.hpp"

namespace lahaut {

// Sets `full_key` ("balloons.count", "dt") to `value` as a scene file would, then validates the
// whole scene. Throws SceneError "WHERE: reason" with the loader's wording (an unknown key with
// its did-you-mean, "'balloons.count' must be an integer, got float", "'dt' ... must be > 0");
// on any error `spec` is left as it was.
void set_scene_key(SceneSpec& spec, std::string_view full_key, const toml::node& value,
                   const std::string& where);

namespace scene_keys {
struct Key;
}
// The key named `full_key`, or a SceneError "WHERE: unknown key 'x' (did you mean 'y'?)".
const scene_keys::Key& find_scene_key(std::string_view full_key, const std::string& where);

}  // namespace lahaut
