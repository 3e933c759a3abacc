#include "render/balloon_batch.hpp"

#include <epoxy/gl.h>

#include <cmath>
#include <algorithm>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace lahaut::render {

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

constexpr GLuint kModelAttrib = 3;  // 3..6: the matrix's columns
constexpr GLuint kColorAttrib = 7;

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

BalloonBatch::BalloonBatch(const MeshData& mesh, const MeshData& shadow_mesh) : mesh_(mesh), shadow_mesh_(shadow_mesh) {
  glGenBuffers(1, &instance_vbo_);
  // A second VAO over the low mesh's buffers: GL 3.3 has no base instance, so the low level of
  // detail reads the instance buffer from an offset of its own.
  glGenVertexArrays(1, &low_vao_);
  glBindVertexArray(low_vao_);
  shadow_mesh_.attach_vertices();
  glBindVertexArray(0);
  attach_instances(mesh_.vao(), 0);
  attach_instances(shadow_mesh_.vao(), 0);
  attach_instances(low_vao_, 0);
}

BalloonBatch::~BalloonBatch() {
  glDeleteBuffers(1, &instance_vbo_);
  glDeleteVertexArrays(1, &low_vao_);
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

void BalloonBatch::upload(const WorldSnapshot& snapshot, FrameStats& stats, const glm::vec3& eye,
                          float pixels_per_unit, float lod_pixels) {
  int skipped = 0;
  detailed_ = 0;
  scratch_ = balloon_instances(snapshot, &skipped);
  count_ = static_cast<int>(scratch_.size());
  // Detailed ones first, then the low ones.
  sorted_.clear();
  for (int pass = 0; pass < 2; ++pass)
    for (const BalloonInstance& b : scratch_) {
      const glm::vec3 centre(b.model[3]);
      const float radius = glm::length(glm::vec3(b.model[0]));
      const float pixels = radius * pixels_per_unit / std::max(glm::length(centre - eye), 1e-3f);
      if ((pixels > lod_pixels) == (pass == 0)) sorted_.push_back(b);
      if (pass == 0 && pixels > lod_pixels) ++detailed_;
    }
  scratch_.swap(sorted_);
  stats.balloons_drawn = count_;
  stats.balloons_skipped = skipped;
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  const size_t bytes = scratch_.size() * sizeof(BalloonInstance);
  if (scratch_.size() > capacity_) {
    capacity_ = std::max<size_t>(scratch_.size(), capacity_ * 2);
    glBufferData(GL_ARRAY_BUFFER, capacity_ * sizeof(BalloonInstance), nullptr, GL_STREAM_DRAW);
  }
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, scratch_.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  attach_instances(low_vao_, static_cast<size_t>(detailed_));
  stats.balloons_detailed = detailed_;
}

void BalloonBatch::draw(FrameStats& stats) const {
  if (count_ == 0) return;
  // Both levels are always issued (an empty one draws nothing), so the number of draw calls
  // does not depend on the count, nor on how near the camera is.
  mesh_.bind();
  gl::draw_elements_instanced(stats, GL_TRIANGLES, static_cast<GLsizei>(mesh_.index_count()), 0, detailed_);
  glBindVertexArray(low_vao_);
  gl::draw_elements_instanced(stats, GL_TRIANGLES, static_cast<GLsizei>(shadow_mesh_.index_count()), 0,
                              count_ - detailed_);
}

void BalloonBatch::draw_shadow(FrameStats& stats) const {
  if (count_ == 0) return;
  shadow_mesh_.bind();
  shadow_mesh_.draw_instanced(stats, count_);
}

}  // namespace lahaut::render
