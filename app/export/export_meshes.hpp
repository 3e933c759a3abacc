// The meshes an export carries, loaded without GL from lahaut_assets as the renderer loads them:
// the generated house, balloon and bird pair from assets/meshes (procedural stand-ins when a
// file is missing), or the user's files, which must load. A user's house is fitted to the house's
// footprint and a user's bird pair to the generated bird's span, as the renderer draws them
// (render/scene_renderer.cpp, render/bird_batch.cpp), so an export and a picture agree.
#pragma once

#include <filesystem>
#include <glm/vec3.hpp>

#include "asset_io/mesh_data.hpp"

namespace lahaut::exporter {

struct MeshPaths {
  std::filesystem::path house, balloon, bird_up, bird_down;  // empty: the generated ones
};

struct ExportMeshes {
  assets::MeshData house;    // house frame: base centre at the origin, fitted to house_size
  assets::MeshData balloon;  // big sphere of radius 1 at the origin
  assets::MeshData bird_up, bird_down;  // same vertex count and order: the wing poses
  assets::MeshData pipe;     // open cylinder along +y, radius 1, length 1
};

// Throws assets::AssetError (a file that does not load, a bird pair whose vertex counts differ).
ExportMeshes load_export_meshes(const MeshPaths& paths, const glm::vec3& house_size);

}  // namespace lahaut::exporter
