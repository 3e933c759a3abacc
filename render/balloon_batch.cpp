#include "render/balloon_batch.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace lahaut::render {

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

constexpr GLuint kModelAttrib = 3;  // 3..6: the matrix's columns
constexpr GLuint kColorAttrib = 7;
// The egg holds the unit sphere; the low mesh's flat faces come within 0.928 of its centre.
constexpr float kInnerRadius = 0.92f;

}  // namespace

std::vector<BalloonInstance> balloon_instances(const WorldSnapshot& s, int* skipped) {
  std::vector<BalloonInstance> out;
  out.reserve(s.balloons.size());
  int bad = 0;
  for (const BalloonView& b : s.balloons) {
    glm::quat q = b.orientation;
    const float qn = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!finite(b.position) || !std::isfinite(b.radius) || b.radius <= 0.0f || b.radius > 1e4f ||
        !std::isfinite(qn) || std::abs(b.position.x) > 1e6f || std::abs(b.position.y) > 1e6f ||
        std::abs(b.position.z) > 1e6f) {
      ++bad;
      continue;
    }
    q = qn > 1e-6f ? q / qn : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    glm::mat4 m = glm::translate(glm::mat4(1.0f), b.position) * glm::mat4_cast(q);
    m = glm::scale(m, glm::vec3(b.radius));
    const glm::vec3 c = finite(b.color) ? glm::clamp(b.color, 0.0f, 1.0f) : glm::vec3(0.8f);
    out.push_back({m, glm::vec4(c, b.attached ? 1.0f : 0.0f)});
  }
  if (skipped != nullptr) *skipped = bad;
  return out;
}

OcclusionSphere balloon_inner_sphere(const BalloonInstance& b) {
  return {glm::vec3(b.model[3]), kInnerRadius * glm::length(glm::vec3(b.model[0]))};
}

OcclusionSphere balloon_inner_shadow_caster(const BalloonInstance& b, BalloonLevel level) {
  if (level != BalloonLevel::kImpostor) return balloon_inner_sphere(b);
  const float inradius = 1.05f * std::cos(3.14159265f / 8.0f);
  return {glm::vec3(b.model * glm::vec4(0.0f, -0.225f, 0.0f, 1.0f)), inradius * glm::length(glm::vec3(b.model[0])), true};
}

OcclusionSphere balloon_bounding_sphere(const BalloonInstance& b, BalloonLevel level) {
  // Spans y in [lo, 1] of the unit balloon, 1 wide: centred at (lo + 1) / 2, reaching (1 - lo) / 2.
  const float lo = level == BalloonLevel::kImpostor ? -1.45f : -1.755f;
  return {glm::vec3(b.model * glm::vec4(0.0f, 0.5f * (lo + 1.0f), 0.0f, 1.0f)),
          0.5f * (1.0f - lo) * glm::length(glm::vec3(b.model[0]))};
}

BalloonBatch::BalloonBatch(const assets::MeshData& mesh, const assets::MeshData& low_mesh) : mesh_(mesh), low_mesh_(low_mesh) {
  glGenBuffers(1, &instance_vbo_);
  glGenVertexArrays(1, &low_vao_);
  glBindVertexArray(low_vao_);
  low_mesh_.attach_vertices();
  glGenVertexArrays(1, &shadow_low_vao_);
  glBindVertexArray(shadow_low_vao_);
  low_mesh_.attach_vertices();
  glGenVertexArrays(1, &impostor_vao_);
  glGenVertexArrays(1, &shadow_impostor_vao_);
  glBindVertexArray(0);
  for (unsigned vao : {mesh_.vao(), low_vao_, impostor_vao_, shadow_low_vao_, shadow_impostor_vao_})
    attach_instances(vao, 0);
}

BalloonBatch::~BalloonBatch() {
  glDeleteBuffers(1, &instance_vbo_);
  glDeleteVertexArrays(1, &low_vao_);
  glDeleteVertexArrays(1, &impostor_vao_);
  glDeleteVertexArrays(1, &shadow_low_vao_);
  glDeleteVertexArrays(1, &shadow_impostor_vao_);
}

void BalloonBatch::attach_instances(unsigned vao, size_t first_instance) const {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  const size_t base = first_instance * sizeof(BalloonInstance);
  for (GLuint col = 0; col < 4; ++col) {
    glEnableVertexAttribArray(kModelAttrib + col);
    glVertexAttribPointer(kModelAttrib + col, 4, GL_FLOAT, GL_FALSE, sizeof(BalloonInstance),
                          reinterpret_cast<void*>(base + offsetof(BalloonInstance, model) + col * sizeof(glm::vec4)));
    glVertexAttribDivisor(kModelAttrib + col, 1);
  }
  glEnableVertexAttribArray(kColorAttrib);
  glVertexAttribPointer(kColorAttrib, 4, GL_FLOAT, GL_FALSE, sizeof(BalloonInstance),
                        reinterpret_cast<void*>(base + offsetof(BalloonInstance, color)));
  glVertexAttribDivisor(kColorAttrib, 1);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void BalloonBatch::cull(const BalloonCulling& c, FrameStats& stats) {
  to_camera_.assign(scratch_.size(), 1);
  to_sun_.assign(scratch_.size(), 1);
  camera_culled_ = c.camera_on;
  if (!c.camera_on && !c.sun_on) return;
  inner_.resize(scratch_.size());
  sun_inner_.resize(scratch_.size());
  bound_.resize(scratch_.size());
  for (const SortKey& k : order_) {
    const BalloonInstance& b = scratch_[k.index];
    const auto level = static_cast<BalloonLevel>(k.level);
    inner_[k.index] = balloon_inner_sphere(b);
    sun_inner_[k.index] = balloon_inner_shadow_caster(b, level);
    bound_[k.index] = balloon_bounding_sphere(b, level);  // holds the octagon too (1.225 > 1.05)
  }
  if (c.camera_on) stats.balloons_culled = camera_culler_.cull(c.camera, inner_, bound_, to_camera_);
  if (c.sun_on)
    stats.shadow_balloons_culled =
        sun_culler_.cull(parallel_occlusion_view(c.towards_sun, c.sun_buffer), sun_inner_, bound_, to_sun_);
}

void BalloonBatch::upload(const WorldSnapshot& snapshot, FrameStats& stats, const glm::vec3& eye,
                          float pixels_per_unit, const LodThresholds& lod, const BalloonCulling& culling) {
  int skipped = 0;
  scratch_ = balloon_instances(snapshot, &skipped);
  count_ = static_cast<int>(scratch_.size());
  // Sorted by level (detailed, low, impostors), and front to back within a level, so the depth
  // test rejects the hidden fragments of a dense canopy before they are shaded.
  order_.resize(scratch_.size());
  level_count_.fill(0);
  for (size_t i = 0; i < scratch_.size(); ++i) {
    const glm::vec3 centre(scratch_[i].model[3]);
    const float radius = glm::length(glm::vec3(scratch_[i].model[0]));
    const float distance = glm::length(centre - eye);
    const BalloonLevel level = balloon_level(projected_pixels(radius, distance, pixels_per_unit), lod);
    order_[i] = {static_cast<int>(level), distance, static_cast<int>(i)};
    ++level_count_[static_cast<int>(level)];
  }
  cull(culling, stats);
  std::sort(order_.begin(), order_.end(), [](const SortKey& a, const SortKey& b) {
    return a.level != b.level ? a.level < b.level : a.distance < b.distance;
  });
  // The colour pass's part (what the camera sees, by level), then the shadow pass's (what the
  // sun sees: mesh levels, impostors).
  sorted_.clear();
  const auto append = [&](auto keep) {
    const size_t before = sorted_.size();
    for (const SortKey& k : order_)
      if (keep(k)) sorted_.push_back(scratch_[k.index]);
    return static_cast<int>(sorted_.size() - before);
  };
  constexpr int kImpostor = static_cast<int>(BalloonLevel::kImpostor);
  for (int level = 0; level < kBalloonLevels; ++level) {
    first_[level] = static_cast<int>(sorted_.size());
    drawn_[level] = append([&](const SortKey& k) { return k.level == level && to_camera_[k.index] != 0; });
  }
  shadow_first_ = static_cast<int>(sorted_.size());
  shadow_meshes_ = append([&](const SortKey& k) { return k.level != kImpostor && to_sun_[k.index] != 0; });
  shadow_impostors_ = append([&](const SortKey& k) { return k.level == kImpostor && to_sun_[k.index] != 0; });

  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  if (sorted_.size() > capacity_) {
    capacity_ = std::max<size_t>(sorted_.size(), capacity_ * 2);
    glBufferData(GL_ARRAY_BUFFER, capacity_ * sizeof(BalloonInstance), nullptr, GL_STREAM_DRAW);
  }
  if (!sorted_.empty()) glBufferSubData(GL_ARRAY_BUFFER, 0, sorted_.size() * sizeof(BalloonInstance), sorted_.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  attach_instances(low_vao_, static_cast<size_t>(first_[1]));
  attach_instances(impostor_vao_, static_cast<size_t>(first_[2]));
  attach_instances(shadow_low_vao_, static_cast<size_t>(shadow_first_));
  attach_instances(shadow_impostor_vao_, static_cast<size_t>(shadow_first_ + shadow_meshes_));
  stats.balloons_drawn = count_;
  stats.balloons_skipped = skipped;
  stats.balloons_detailed = at_level(BalloonLevel::kMesh);
  stats.balloons_impostor = at_level(BalloonLevel::kImpostor);
}

void BalloonBatch::draw_meshes(FrameStats& stats) const {
  if (count_ == 0) return;
  mesh_.bind();
  gl::draw_elements_instanced(stats, GL_TRIANGLES, static_cast<GLsizei>(mesh_.index_count()), 0, drawn_[0]);
  glBindVertexArray(low_vao_);
  gl::draw_elements_instanced(stats, GL_TRIANGLES, static_cast<GLsizei>(low_mesh_.index_count()), 0, drawn_[1]);
}

void BalloonBatch::draw_impostors(FrameStats& stats) const {
  if (count_ == 0) return;
  glBindVertexArray(impostor_vao_);
  gl::draw_arrays_instanced(stats, GL_TRIANGLE_STRIP, 0, 4, drawn_[2]);
}

void BalloonBatch::draw_shadow_meshes(FrameStats& stats) const {
  if (count_ == 0) return;
  glBindVertexArray(shadow_low_vao_);  // issued even when empty, like the colour pass's levels
  gl::draw_elements_instanced(stats, GL_TRIANGLES, static_cast<GLsizei>(low_mesh_.index_count()), 0, shadow_meshes_);
}

void BalloonBatch::draw_shadow_impostors(FrameStats& stats) const {
  if (count_ == 0) return;
  glBindVertexArray(shadow_impostor_vao_);
  gl::draw_arrays_instanced(stats, GL_TRIANGLE_STRIP, 0, 8, shadow_impostors_);
}

}  // namespace lahaut::render
