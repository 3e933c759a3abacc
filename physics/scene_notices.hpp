// Notices about a valid scene that will not do what its author may expect (one line each, for the
// CLI's stderr and the sandbox's status line): today, strings so heavy that the balloons can never
// lift the house.
#pragma once

#include <string>
#include <vector>

#include "scene_spec.hpp"

namespace lahaut {

std::vector<std::string> scene_notices(const SceneSpec& s);

}  // namespace lahaut
