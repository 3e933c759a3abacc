#include "render/billboard_batch.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <numeric>

namespace lahaut::render {

namespace {

constexpr GLuint kPositionSize = 0, kColor = 1, kGlow = 2;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

void sorted_billboards(const AnimSnapshot& s, const glm::vec3& eye, std::vector<BillboardInstance>& out) {
  std::vector<std::pair<float, uint32_t>> keys;
  keys.reserve(s.billboards.size());
  for (uint32_t i = 0; i < s.billboards.size(); ++i) {
    const AnimBillboard& b = s.billboards[i];
    if (!finite(b.position) || !std::isfinite(b.size) || b.size <= 0.0f || b.size > 1e4f ||
        !std::isfinite(b.color.a) || b.color.a <= 0.0f)
      continue;
    const glm::vec3 d = b.position - eye;
    keys.emplace_back(-glm::dot(d, d), i);
  }
  std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  out.clear();
  out.reserve(keys.size());
  for (const auto& k : keys) {
    const AnimBillboard& b = s.billboards[k.second];
    const glm::vec4 c = glm::clamp(b.color, glm::vec4(0.0f), glm::vec4(1.0f));
    out.push_back({glm::vec4(b.position, b.size), c, std::clamp(b.glow, 0.0f, 1.0f)});
  }
}

BillboardBatch::BillboardBatch() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &instance_vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  const auto instance = [](GLuint loc, int n, size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, sizeof(BillboardInstance), reinterpret_cast<void*>(offset));
    glVertexAttribDivisor(loc, 1);
  };
  instance(kPositionSize, 4, offsetof(BillboardInstance, position_size));
  instance(kColor, 4, offsetof(BillboardInstance, color));
  instance(kGlow, 1, offsetof(BillboardInstance, glow));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

BillboardBatch::~BillboardBatch() {
  glDeleteBuffers(1, &instance_vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void BillboardBatch::upload(const AnimSnapshot* snapshot, const glm::vec3& eye, FrameStats& stats) {
  count_ = 0;
  stats.billboards_drawn = 0;
  if (snapshot == nullptr) return;
  sorted_billboards(*snapshot, eye, scratch_);
  count_ = static_cast<int>(scratch_.size());
  stats.billboards_drawn = count_;
  if (count_ == 0) return;
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  if (scratch_.size() > capacity_) {
    capacity_ = std::max<size_t>(scratch_.size(), capacity_ * 2);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_ * sizeof(BillboardInstance)), nullptr,
                 GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(scratch_.size() * sizeof(BillboardInstance)),
                  scratch_.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void BillboardBatch::draw(FrameStats& stats) const {
  if (count_ == 0) return;
  glBindVertexArray(vao_);
  gl::draw_arrays_instanced(stats, GL_TRIANGLE_STRIP, 0, 4, count_);
}

}  // namespace lahaut::render
