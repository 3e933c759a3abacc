// StringBatch: every string polyline of the snapshot as one GL_LINES draw.
#pragma once

#include <glm/vec3.hpp>

#include <vector>

#include "physics/snapshot.hpp"
#include "render/frame_stats.hpp"
#include "render/occlusion_culler.hpp"

namespace lahaut::render {

// Segment end points (two per segment) of all strings; non-finite segments are left out.
std::vector<glm::vec3> string_segments(const WorldSnapshot& snapshot);

class StringBatch {
 public:
  StringBatch();
  ~StringBatch();
  StringBatch(const StringBatch&) = delete;
  StringBatch& operator=(const StringBatch&) = delete;

  // hidden: an occlusion buffer of this frame's camera; the segments it hides (inside the
  // canopy) are left out (counted in stats.string_segments_culled).
  void upload(const WorldSnapshot& snapshot, FrameStats& stats, const OcclusionCuller* hidden = nullptr);
  void draw(FrameStats& stats) const;

 private:
  unsigned vao_ = 0, vbo_ = 0;
  size_t capacity_ = 0;
  int vertices_ = 0;
};

}  // namespace lahaut::render
