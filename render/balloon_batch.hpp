// BalloonBatch: every balloon in one instanced draw. Per instance: a model matrix (position,
// orientation, radius) and a colour, in one buffer shared by the detailed mesh (colour pass)
// and the low one (shadow pass). Non-finite instances are left out.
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

  void upload(const WorldSnapshot& snapshot, FrameStats& stats);
  void draw(FrameStats& stats) const;         // one draw call, whatever the count
  void draw_shadow(FrameStats& stats) const;  // one draw call
  int count() const { return count_; }

 private:
  void attach_instances(unsigned vao) const;
  GpuMesh mesh_, shadow_mesh_;
  unsigned instance_vbo_ = 0;
  size_t capacity_ = 0;
  int count_ = 0;
  std::vector<BalloonInstance> scratch_;
};

}  // namespace lahaut::render
