// BillboardBatch: the smoke and flame particles of an AnimSnapshot as camera-facing quads in
// one instanced draw (a triangle strip of 4 corners per instance, made in the vertex shader
// from the camera's right and up). Soft round alpha; sorted back to front on the CPU each frame
// and blended with premultiplied alpha, so the puffs layer right from every side: smoke
// covers what is behind it, flames add light (their glow keeps part of their colour out of the
// alpha). Depth test on, depth write off: drawn after the opaque passes.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <utility>
#include <vector>

#include "anim/anim_snapshot.hpp"
#include "render/frame_stats.hpp"

namespace lahaut::render {

struct BillboardInstance {
  glm::vec4 position_size;  // xyz world, w side length
  glm::vec4 color;          // linear rgb, alpha
  float glow;               // 0 smoke, 1 flame
};

// The snapshot's finite billboards with a positive size, farthest from eye first (ties keep
// their order).
void sorted_billboards(const AnimSnapshot& snapshot, const glm::vec3& eye, std::vector<BillboardInstance>& out);

class BillboardBatch {
 public:
  BillboardBatch();
  ~BillboardBatch();
  BillboardBatch(const BillboardBatch&) = delete;
  BillboardBatch& operator=(const BillboardBatch&) = delete;

  void upload(const AnimSnapshot* snapshot, const glm::vec3& eye, FrameStats& stats);
  void draw(FrameStats& stats) const;  // one draw call (none without particles)
  int count() const { return count_; }

 private:
  unsigned vao_ = 0, instance_vbo_ = 0;
  size_t capacity_ = 0;
  int count_ = 0;
  std::vector<BillboardInstance> scratch_;
};

}  // namespace lahaut::render
