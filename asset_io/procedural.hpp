// Procedural meshes: the ground slab, the sky cube, and the fallbacks drawn when a generated
// mesh file is missing (box house, egg-shaped balloon, open pipe). Same frames as the files.
#pragma once

#include "asset_io/mesh_data.hpp"

namespace lahaut::assets {

// House frame: base centre at the origin, front +z, walls x in [-w/2, w/2], z in [-d/2, d/2],
// y in [0, h]; a gable roof to h + 1, a chimney, two front windows (glass part) and a door.
MeshData make_box_house(const glm::vec3& size = {4.4f, 2.4f, 3.0f});
// Big sphere of radius 1 at the origin, narrowing below into a knot at y = -1.75.
MeshData make_balloon(int segments = 24, int rings = 16);
// Open cylinder along +y, y in [0, 1], radius 1, `rings` rings of vertices (ring i at y = i/(rings-1)).
MeshData make_pipe(int rings = 32, int segments = 20);
// A slab of side `size` whose top is at y = top; uv in world units / tile.
MeshData make_ground(float size, float top, float tile);
// A unit square in the xy plane, normal +z (used for debugging and the sky's fallback).
MeshData make_quad();

}  // namespace lahaut::assets
