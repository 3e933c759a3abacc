// GpuMesh: a MeshData uploaded to a VAO (attributes 0 position, 1 normal, 2 uv; 3.. are free
// for per-instance data) with its parts, and the textures its materials name.
#pragma once

#include <vector>

#include "render/frame_stats.hpp"
#include "asset_io/mesh_data.hpp"
#include "render/texture.hpp"

namespace lahaut::render {

class GpuMesh {
 public:
  GpuMesh() = default;
  // Loads the textures the materials name (a texture that exists but cannot be decoded throws).
  explicit GpuMesh(const assets::MeshData& data, bool dynamic = false);
  ~GpuMesh();
  GpuMesh(GpuMesh&& o) noexcept;
  GpuMesh& operator=(GpuMesh&& o) noexcept;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  // Replaces the vertices (same count or fewer); for dynamic meshes (curtains).
  void update_vertices(const std::vector<assets::Vertex>& vertices);
  void update(const assets::MeshData& data);  // new vertices and indices, same single part layout

  unsigned vao() const { return vao_; }
  unsigned vbo() const { return vbo_; }
  unsigned ebo() const { return ebo_; }
  // Points attributes 0..2 of the bound VAO at this mesh's buffers (another VAO over the same data).
  void attach_vertices() const;
  const std::vector<assets::MeshPart>& parts() const { return parts_; }
  const Texture* texture(size_t part) const { return part < textures_.size() && textures_[part] ? &textures_[part] : nullptr; }
  glm::vec3 bounds_min() const { return min_; }
  glm::vec3 bounds_max() const { return max_; }
  uint32_t index_count() const { return index_count_; }

  void bind() const;
  void draw_part(FrameStats& s, size_t part) const;
  void draw_all(FrameStats& s) const;  // one call for the whole index range
  void draw_instanced(FrameStats& s, int instances) const;

 private:
  void release();
  unsigned vao_ = 0, vbo_ = 0, ebo_ = 0;
  uint32_t index_count_ = 0;
  size_t vertex_capacity_ = 0, index_capacity_ = 0;
  std::vector<assets::MeshPart> parts_;
  std::vector<Texture> textures_;
  glm::vec3 min_{0.0f}, max_{0.0f};
};

}  // namespace lahaut::render
