// BalloonBatch: all balloons in a fixed number of instanced draws, whatever their count: per
// instance a model matrix (position, orientation, radius) and a colour, in one buffer sorted by
// level of detail (render/balloon_lod.hpp): the balloons that look big on screen get the
// detailed mesh, the middle ones the low mesh, the small ones an impostor (a camera-facing quad
// that impostor.frag ray-casts as the balloon's egg, writing its true depth). The colour pass is
// three draws (detailed, low, impostor), the shadow pass two (the low mesh for the mesh levels,
// sun-facing octagons for the impostors), each level front to back. Non-finite instances are
// left out.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <vector>

#include "physics/snapshot.hpp"
#include "render/balloon_lod.hpp"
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
  BalloonBatch(const MeshData& mesh, const MeshData& low_mesh);
  ~BalloonBatch();
  BalloonBatch(const BalloonBatch&) = delete;
  BalloonBatch& operator=(const BalloonBatch&) = delete;

  // eye: the camera; pixels_per_unit: see balloon_lod.hpp. Fills the balloon counts of stats.
  void upload(const WorldSnapshot& snapshot, FrameStats& stats, const glm::vec3& eye, float pixels_per_unit,
              const LodThresholds& lod);
  // Each level is always issued (an empty one draws nothing), so the number of draw calls
  // depends neither on the count nor on how near the camera is.
  void draw_meshes(FrameStats& stats) const;           // 2 draws; balloon.vert/frag bound
  void draw_impostors(FrameStats& stats) const;        // 1 draw; impostor.vert/frag bound
  void draw_shadow_meshes(FrameStats& stats) const;    // 1 draw; shadow_instanced.vert bound
  void draw_shadow_impostors(FrameStats& stats) const; // 1 draw; impostor_shadow.vert bound
  int count() const { return count_; }
  int at_level(BalloonLevel level) const { return level_count_[static_cast<int>(level)]; }

 private:
  void attach_instances(unsigned vao, size_t first_instance) const;
  int first(BalloonLevel level) const;
  GpuMesh mesh_, low_mesh_;
  unsigned instance_vbo_ = 0;
  size_t capacity_ = 0;
  int count_ = 0;
  std::array<int, kBalloonLevels> level_count_{};
  struct SortKey {
    int level;
    float distance;
    int index;
  };
  std::vector<BalloonInstance> scratch_, sorted_;
  std::vector<SortKey> order_;
  // GL 3.3 has no base instance: each level reads the instance buffer through a VAO of its own
  // whose instance attributes start at that level's first instance.
  unsigned low_vao_ = 0;       // the low mesh's vertices, instances from the low level on
  unsigned impostor_vao_ = 0;  // no vertices (gl_VertexID makes the quad), the impostor level
};

}  // namespace lahaut::render
