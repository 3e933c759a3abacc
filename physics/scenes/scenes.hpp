// Builders of the named scenes (one file each); registered in scene_registry.cpp.
#pragma once

#include "scene_spec.hpp"

namespace lahaut {

SceneSpec seed_scene();
SceneSpec balloon_scene();
SceneSpec curtain_scene();
SceneSpec up_scene();
SceneSpec film_scene();
SceneSpec liftoff_scene();
SceneSpec flock_scene();

}  // namespace lahaut
