// A SceneSpec inside a saved state: as its TOML (scene_to_toml writes every key, numbers that
// read back to the very same doubles), read back with the loader's checks.
#pragma once

#include "scene_spec.hpp"
#include "state_io.hpp"

namespace lahaut {

void put_scene(StateWriter& w, const SceneSpec& spec);
// Throws StateError when the scene does not load.
SceneSpec get_scene(StateReader& r);

}  // namespace lahaut
