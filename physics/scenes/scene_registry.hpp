// The named scenes, in one explicit table. Builders are used by the app, the benchmarks and
// the tests alike.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene_spec.hpp"

namespace lahaut {

struct SceneEntry {
  std::string name;
  std::string description;
  SceneSpec (*build)();
};

const std::vector<SceneEntry>& scene_registry();
// nullptr when no scene has this name.
const SceneEntry* find_scene(std::string_view name);

}  // namespace lahaut
