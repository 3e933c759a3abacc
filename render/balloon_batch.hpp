// BalloonBatch: all balloons in a fixed number of instanced draws, whatever their count: per
// instance a model matrix (position, orientation, radius) and a colour, in one buffer. The
// colour pass draws the balloons that look big on screen with the detailed mesh and the rest
// with the low one (two draws, one per level of detail); the shadow pass draws them all with
// the low mesh (one draw). Non-finite instances are left out.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <vector>

#include "physics/snapshot.hpp"
#include "render/gpu_mesh.hpp"

namespace lahaut::render {

struct BalloonInstance {
  glm::mat4 model;
  glm::vec4 color;  // linear rgb, a = 1 attached / 0 free
};

// The instances of a snapshot's balloons; skipped counts the non-finite ones left out.
std::vector<BalloonInstance> balloon_instances(const WorldSnapshot& snapshot, int* skipped = nullptr);

class BalloonBatch {
 public:
  BalloonBatch(const MeshData& mesh, const MeshData& shadow_mesh);
  ~BalloonBatch();
  BalloonBatch(const BalloonBatch&) = delete;
  BalloonBatch& operator=(const BalloonBatch&) = delete;

  // eye: the camera; pixels_per_unit: vertical pixels a unit length covers at distance 1
  // (viewport height / (2 tan(fov/2))); balloons with a projected radius above lod_pixels get
  // the detailed mesh.
  void upload(const WorldSnapshot& snapshot, FrameStats& stats, const glm::vec3& eye, float pixels_per_unit,
              float lod_pixels);
  void draw(FrameStats& stats) const;         // two draw calls (detailed, low), whatever the count
  void draw_shadow(FrameStats& stats) const;  // one draw call
  int count() const { return count_; }
  int detailed() const { return detailed_; }

 private:
  void attach_instances(unsigned vao, size_t first_instance) const;
  GpuMesh mesh_, shadow_mesh_;
  unsigned instance_vbo_ = 0;
  size_t capacity_ = 0;
  int count_ = 0, detailed_ = 0;
  std::vector<BalloonInstance> scratch_, sorted_;
  unsigned low_vao_ = 0;  // the low mesh with instance attributes starting after the detailed ones
};

}  // namespace lahaut::render
