// CurtainMesh: the snapshot's curtain grids as one deforming triangle mesh, normals recomputed
// from the grid every frame (the fragment shader lights both sides).
#pragma once

#include "physics/snapshot.hpp"
#include "render/gpu_mesh.hpp"

namespace lahaut::render {

// All curtains in one mesh: uv (col/(cols-1), row/(rows-1)), normals from central differences
// across the grid; non-finite points are replaced by a finite neighbour (the rod point).
assets::MeshData build_curtain_mesh(const std::vector<CurtainView>& curtains);

class CurtainMesh {
 public:
  void upload(const WorldSnapshot& snapshot, FrameStats& stats);
  void draw(FrameStats& stats) const;

 private:
  GpuMesh mesh_;
  bool has_mesh_ = false;
  size_t layout_ = 0;  // hash of the grid sizes: indices are rebuilt when it changes
  assets::MeshData data_;
};

}  // namespace lahaut::render
