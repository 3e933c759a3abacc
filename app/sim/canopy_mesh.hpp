// The art-directed canopy's mesh (canopy.shape) read for the physics, which reads no files: the
// mesh is loaded with the asset library (any format assimp reads) and handed over as plain
// triangles in SceneSpec::canopy.triangles, then checked as a solid (closed, manifold, with
// volume: CanopyShape), so a bad shape is refused before anything is built.
#pragma once

#include "physics/scene_spec.hpp"

namespace lahaut {

// Where a canopy.shape is looked for: as given (a scene file resolves it against its own folder
// when it is there), else among the shipped shapes (assets/meshes/canopy/). Nothing to do when
// the scene has no shape or a built-in one (canopy_builtin_shapes.hpp: the physics builds it). Throws SceneError (one line naming canopy.shape and the file).
void load_canopy_mesh(SceneSpec& spec);

}  // namespace lahaut
