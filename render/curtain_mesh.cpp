#include "render/curtain_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace lahaut::render {

namespace {
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

assets::MeshData build_curtain_mesh(const std::vector<CurtainView>& curtains) {
  assets::MeshData m;
  for (const CurtainView& c : curtains) {
    if (c.rows < 2 || c.cols < 2 || c.points.size() < static_cast<size_t>(c.rows) * c.cols) continue;
    const auto base = static_cast<uint32_t>(m.vertices.size());
    const auto at = [&](int r, int k) -> glm::vec3 {
      r = std::clamp(r, 0, c.rows - 1);
      k = std::clamp(k, 0, c.cols - 1);
      const glm::vec3& p = c.points[static_cast<size_t>(r) * c.cols + k];
      if (finite(p)) return p;
      const glm::vec3& rod = c.points[static_cast<size_t>(k)];
      return finite(rod) ? rod : glm::vec3(0.0f);
    };
    for (int r = 0; r < c.rows; ++r)
      for (int k = 0; k < c.cols; ++k) {
        assets::Vertex v;
        v.position = at(r, k);
        const glm::vec3 du = at(r, k + 1) - at(r, k - 1);
        const glm::vec3 dv = at(r + 1, k) - at(r - 1, k);
        const glm::vec3 n = glm::cross(dv, du);
        const float len = glm::length(n);
        v.normal = len > 1e-9f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
        v.uv = {static_cast<float>(k) / (c.cols - 1), static_cast<float>(r) / (c.rows - 1)};
        m.vertices.push_back(v);
      }
    for (int r = 0; r + 1 < c.rows; ++r)
      for (int k = 0; k + 1 < c.cols; ++k) {
        const uint32_t a = base + r * c.cols + k, b = a + c.cols;
        for (uint32_t i : {a, b, a + 1, a + 1, b, b + 1}) m.indices.push_back(i);
      }
  }
  assets::MeshPart part;
  part.index_count = static_cast<uint32_t>(m.indices.size());
  part.material.name = "curtain";
  m.parts.push_back(part);
  m.source = "curtains";
  m.compute_bounds();
  return m;
}

void CurtainMesh::upload(const WorldSnapshot& snapshot, FrameStats& stats) {
  data_ = build_curtain_mesh(snapshot.curtains);
  size_t layout = snapshot.curtains.size();
  for (const CurtainView& c : snapshot.curtains) layout = layout * 1000003u + c.rows * 1009u + c.cols;
  stats.curtain_triangles = static_cast<int>(data_.indices.size() / 3);
  if (!has_mesh_) {
    mesh_ = GpuMesh(data_, true);
    has_mesh_ = true;
  } else if (layout != layout_) {
    mesh_.update(data_);
  } else {
    mesh_.update_vertices(data_.vertices);
  }
  layout_ = layout;
}

void CurtainMesh::draw(FrameStats& stats) const {
  if (!has_mesh_ || mesh_.index_count() == 0) return;
  mesh_.bind();
  mesh_.draw_all(stats);
}

}  // namespace lahaut::render
