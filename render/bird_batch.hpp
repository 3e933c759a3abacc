// BirdBatch: every bird of an AnimSnapshot in one instanced draw (and one more in the shadow
// pass), whatever their count. The mesh carries both morph targets as vertex attributes
// (0 position_up, 1 normal_up, 2 position_down, 3 normal_down: bird_up.obj and bird_down.obj
// list the same vertices in the same order); per instance a position + scale, an orientation
// quaternion and the flap weight, with which bird.vert blends positions and normals.
#pragma once

#include <glm/vec4.hpp>

#include <vector>

#include "anim/anim_snapshot.hpp"
#include "render/frame_stats.hpp"
#include "asset_io/mesh_data.hpp"

namespace lahaut::render {

struct BirdInstance {
  glm::vec4 position_scale;  // xyz world position, w uniform scale
  glm::vec4 rotation;        // quaternion x, y, z, w
  float flap;                // 0 wings up, 1 wings down (may overshoot both)
};

// The instances of the snapshot's birds; non-finite ones are left out (skipped counts them).
std::vector<BirdInstance> bird_instances(const AnimSnapshot& snapshot, int* skipped = nullptr);

// Two morph targets of one mesh: same vertex count and order, the indices of `up`.
// Throws RenderError when they do not match.
struct BirdMesh {
  assets::MeshData up, down;
};
BirdMesh make_procedural_bird();  // a stand-in when the generated meshes are missing
// Both paths empty: assets/meshes/bird_up.obj and bird_down.obj, vertex order kept; the
// procedural bird (and a warning) when either file is missing. A user's pair (an empty side is
// the generated mesh) must load and have the same vertex count (RenderError "bird meshes UP and
// DOWN differ: ..."), and is scaled uniformly to the generated bird's wingspan, centred.
BirdMesh load_bird_meshes(const std::filesystem::path& up = {}, const std::filesystem::path& down = {});

class BirdBatch {
 public:
  explicit BirdBatch(const BirdMesh& mesh);
  ~BirdBatch();
  BirdBatch(const BirdBatch&) = delete;
  BirdBatch& operator=(const BirdBatch&) = delete;

  void upload(const AnimSnapshot* snapshot, FrameStats& stats);
  void draw(FrameStats& stats) const;  // one draw call (none without birds)
  void draw_shadow(FrameStats& stats) const;
  int count() const { return count_; }
  const assets::Material& material() const { return material_; }

 private:
  unsigned vao_ = 0, vbo_ = 0, ebo_ = 0, instance_vbo_ = 0;
  unsigned index_count_ = 0;
  size_t capacity_ = 0;
  int count_ = 0;
  assets::Material material_;
  std::vector<BirdInstance> scratch_;
};

}  // namespace lahaut::render
