// The files a scene names that shape its physics, read into its SceneSpec before anything is
// built (the physics reads no files): canopy.shape's triangles (canopy_mesh.hpp) and the house
// mesh's collider, chimney and windows ([meshes] house, house_mesh_fit.hpp). Every way into a
// scene calls it: the commands (scene_options), the sandbox's scene loader and Python's
// Simulation, so one scene file flies the same everywhere.
#pragma once

#include <string>
#include <vector>

#include "physics/scene_spec.hpp"

namespace lahaut {

// Reads the files `spec` names and returns its notices (one line each, for stderr, the status
// line or Python's warnings): the house fit's (no chimney or windows found) and scene_notices'.
// A house whose hull is already given is fitted already (a scene written from a fitted one, or
// Python's Simulation.scene) and is left as it is: fitting is not idempotent (the chimney,
// once in the house frame, is no longer the mesh's). `house_named_by`: the scene key or option
// that named the house mesh, for a load error's message. Throws SceneError (one line naming
// the file) for a file that does not load or fit.
std::vector<std::string> read_scene_files(SceneSpec& spec, const std::string& house_named_by = "");

}  // namespace lahaut
