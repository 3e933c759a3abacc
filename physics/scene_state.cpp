#include "scene_state.hpp"

#include <exception>
#include <string>

#include "scene_toml.hpp"

namespace lahaut {

void put_scene(StateWriter& w, const SceneSpec& spec) { w.put(scene_to_toml(spec)); }

SceneSpec get_scene(StateReader& r) {
  std::string toml;
  r.get(toml);
  try {
    return load_scene_string(toml, "saved state", {});
  } catch (const std::exception& e) {
    throw StateError(std::string("state's scene does not load: ") + e.what());
  }
}

}  // namespace lahaut
