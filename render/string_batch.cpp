#include "render/string_batch.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

namespace lahaut::render {

namespace {
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

std::vector<glm::vec3> string_segments(const WorldSnapshot& s) {
  std::vector<glm::vec3> out;
  const size_t n_points = s.string_points.size();
  for (size_t i = 0; i + 1 < s.string_offsets.size(); ++i) {
    const size_t begin = s.string_offsets[i], end = std::min<size_t>(s.string_offsets[i + 1], n_points);
    for (size_t k = begin; k + 1 < end; ++k) {
      const glm::vec3 &a = s.string_points[k], &b = s.string_points[k + 1];
      if (!finite(a) || !finite(b)) continue;
      out.push_back(a);
      out.push_back(b);
    }
  }
  return out;
}

StringBatch::StringBatch() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

StringBatch::~StringBatch() {
  glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(1, &vbo_);
}

void StringBatch::upload(const WorldSnapshot& snapshot, FrameStats& stats, const OcclusionCuller* hidden) {
  std::vector<glm::vec3> points = string_segments(snapshot);
  if (hidden != nullptr) {
    size_t kept = 0;
    for (size_t k = 0; k + 1 < points.size(); k += 2) {
      if (hidden->segment_hidden(points[k], points[k + 1])) continue;
      points[kept++] = points[k];
      points[kept++] = points[k + 1];
    }
    stats.string_segments_culled = static_cast<int>((points.size() - kept) / 2);
    points.resize(kept);
  }
  vertices_ = static_cast<int>(points.size());
  stats.string_segments = vertices_ / 2;
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  if (points.size() > capacity_) {
    capacity_ = std::max(points.size(), capacity_ * 2);
    glBufferData(GL_ARRAY_BUFFER, capacity_ * sizeof(glm::vec3), nullptr, GL_STREAM_DRAW);
  }
  if (!points.empty()) glBufferSubData(GL_ARRAY_BUFFER, 0, points.size() * sizeof(glm::vec3), points.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void StringBatch::draw(FrameStats& stats) const {
  if (vertices_ == 0) return;
  glBindVertexArray(vao_);
  gl::draw_arrays(stats, GL_LINES, 0, vertices_);
}

}  // namespace lahaut::render
