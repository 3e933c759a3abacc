// BalloonBatch: all balloons in a fixed number of instanced draws, whatever their count: per
// instance a model matrix (position, orientation, radius) and a colour, in one buffer sorted by
// level of detail (render/balloon_lod.hpp): the balloons that look big on screen get the
// detailed mesh, the middle ones the low mesh, the small ones an impostor (a camera-facing quad
// that impostor.frag ray-casts as the balloon's egg, writing its true depth). The colour pass is
// three draws (detailed, low, impostor), the shadow pass two (the low mesh for the mesh levels,
// sun-facing octagons for the impostors), each level front to back. Non-finite instances are
// left out, and so are the balloons others hide (render/occlusion_culler.hpp): from the camera in
// the colour pass, from the sun in the shadow pass (a dense canopy shows only its outer layers).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <vector>

#include "physics/snapshot.hpp"
#include "render/balloon_lod.hpp"
#include "render/gpu_mesh.hpp"
#include "render/occlusion_culler.hpp"

namespace lahaut::render {

struct BalloonInstance {
  glm::mat4 model;
  glm::vec4 color;  // linear rgb, a = 1 attached / 0 free
};

// The instances of a snapshot's balloons; skipped counts the non-finite ones left out.
std::vector<BalloonInstance> balloon_instances(const WorldSnapshot& snapshot, int* skipped = nullptr);

// What upload() culls against; each view off: nothing culled from its pass.
struct BalloonCulling {
  bool camera_on = false;
  OcclusionView camera;  // perspective, the viewport's aspect
  bool sun_on = false;   // the shadow pass's
  glm::vec3 towards_sun{0.0f, 1.0f, 0.0f};
  int sun_buffer = 512;  // pixels a side of the sun's buffer
};

// The spheres the occlusion culler works with: inside every level (the egg holds the unit sphere
// at the balloon's origin, the low mesh's faces a little less) and around what the level draws:
// the meshes with their knot (balloon.obj spans y in [-1.755, 1]), the impostor's egg without it
// (y in [-1.45, 1]).
OcclusionSphere balloon_inner_sphere(const BalloonInstance& b);
// Inside what the shadow pass draws: the same for the mesh levels, the disc inside an impostor's
// sun-facing octagon (impostor_shadow.vert: 1.05 r round the egg's middle) at the octagon's depth.
OcclusionSphere balloon_inner_shadow_caster(const BalloonInstance& b, BalloonLevel level);
OcclusionSphere balloon_bounding_sphere(const BalloonInstance& b, BalloonLevel level);

class BalloonBatch {
 public:
  BalloonBatch(const assets::MeshData& mesh, const assets::MeshData& low_mesh);
  ~BalloonBatch();
  BalloonBatch(const BalloonBatch&) = delete;
  BalloonBatch& operator=(const BalloonBatch&) = delete;

  // eye: the camera; pixels_per_unit: see balloon_lod.hpp. Fills the balloon counts of stats.
  void upload(const WorldSnapshot& snapshot, FrameStats& stats, const glm::vec3& eye, float pixels_per_unit,
              const LodThresholds& lod, const BalloonCulling& culling = {});
  // Each level is always issued (an empty one draws nothing), so the number of draw calls
  // depends neither on the count nor on how near the camera is.
  void draw_meshes(FrameStats& stats) const;           // 2 draws; balloon.vert/frag bound
  void draw_impostors(FrameStats& stats) const;        // 1 draw; impostor.vert/frag bound
  void draw_shadow_meshes(FrameStats& stats) const;    // 1 draw; shadow_instanced.vert bound
  void draw_shadow_impostors(FrameStats& stats) const; // 1 draw; impostor_shadow.vert bound
  int count() const { return count_; }
  // The camera's occlusion buffer of the last upload (what strings can be culled against), or
  // null when that upload did not cull.
  const OcclusionCuller* camera_occlusion() const { return camera_culled_ ? &camera_culler_ : nullptr; }
  // Balloons at that level, drawn or culled.
  int at_level(BalloonLevel level) const { return level_count_[static_cast<int>(level)]; }

 private:
  void attach_instances(unsigned vao, size_t first_instance) const;
  void cull(const BalloonCulling& culling, FrameStats& stats);  // after order_ holds the levels
  GpuMesh mesh_, low_mesh_;
  unsigned instance_vbo_ = 0;
  size_t capacity_ = 0;
  int count_ = 0;
  std::array<int, kBalloonLevels> level_count_{};
  // The instance buffer: the colour pass's balloons by level, then the shadow pass's (mesh
  // levels, impostors); what each draw reads starts at its first_ entry.
  std::array<int, kBalloonLevels> drawn_{}, first_{};
  int shadow_meshes_ = 0, shadow_impostors_ = 0, shadow_first_ = 0;
  OcclusionCuller camera_culler_, sun_culler_;
  bool camera_culled_ = false;
  std::vector<OcclusionSphere> inner_, sun_inner_, bound_;
  std::vector<uint8_t> to_camera_, to_sun_;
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
  unsigned shadow_low_vao_ = 0, shadow_impostor_vao_ = 0;  // the same for the shadow pass's part
};

}  // namespace lahaut::render
