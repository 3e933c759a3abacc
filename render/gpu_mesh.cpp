#include "render/gpu_mesh.hpp"

#include <epoxy/gl.h>

#include <cstddef>
#include <utility>

namespace lahaut::render {

GpuMesh::GpuMesh(const assets::MeshData& data, bool dynamic) : parts_(data.parts), min_(data.bounds_min), max_(data.bounds_max) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, data.vertices.size() * sizeof(assets::Vertex), data.vertices.data(),
               dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, data.indices.size() * sizeof(uint32_t), data.indices.data(),
               dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  attach_vertices();
  glBindVertexArray(0);
  index_count_ = static_cast<uint32_t>(data.indices.size());
  vertex_capacity_ = data.vertices.size();
  index_capacity_ = data.indices.size();
  for (const assets::MeshPart& p : parts_)
    textures_.push_back(p.material.texture.empty() ? Texture() : make_texture(assets::load_image(p.material.texture)));
}

void GpuMesh::attach_vertices() const {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(assets::Vertex), reinterpret_cast<void*>(offsetof(assets::Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(assets::Vertex), reinterpret_cast<void*>(offsetof(assets::Vertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(assets::Vertex), reinterpret_cast<void*>(offsetof(assets::Vertex, uv)));
}

void GpuMesh::release() {
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
  if (vbo_ != 0) glDeleteBuffers(1, &vbo_);
  if (ebo_ != 0) glDeleteBuffers(1, &ebo_);
  vao_ = vbo_ = ebo_ = 0;
}

GpuMesh::~GpuMesh() { release(); }

GpuMesh::GpuMesh(GpuMesh&& o) noexcept
    : vao_(std::exchange(o.vao_, 0)),
      vbo_(std::exchange(o.vbo_, 0)),
      ebo_(std::exchange(o.ebo_, 0)),
      index_count_(o.index_count_),
      vertex_capacity_(o.vertex_capacity_),
      index_capacity_(o.index_capacity_),
      parts_(std::move(o.parts_)),
      textures_(std::move(o.textures_)),
      min_(o.min_),
      max_(o.max_) {}

GpuMesh& GpuMesh::operator=(GpuMesh&& o) noexcept {
  if (this != &o) {
    release();
    vao_ = std::exchange(o.vao_, 0);
    vbo_ = std::exchange(o.vbo_, 0);
    ebo_ = std::exchange(o.ebo_, 0);
    index_count_ = o.index_count_;
    vertex_capacity_ = o.vertex_capacity_;
    index_capacity_ = o.index_capacity_;
    parts_ = std::move(o.parts_);
    textures_ = std::move(o.textures_);
    min_ = o.min_;
    max_ = o.max_;
  }
  return *this;
}

void GpuMesh::update_vertices(const std::vector<assets::Vertex>& vertices) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  if (vertices.size() > vertex_capacity_) {
    glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(assets::Vertex), vertices.data(), GL_DYNAMIC_DRAW);
    vertex_capacity_ = vertices.size();
  } else {
    glBufferSubData(GL_ARRAY_BUFFER, 0, vertices.size() * sizeof(assets::Vertex), vertices.data());
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuMesh::update(const assets::MeshData& data) {
  update_vertices(data.vertices);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  if (data.indices.size() > index_capacity_) {
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, data.indices.size() * sizeof(uint32_t), data.indices.data(), GL_DYNAMIC_DRAW);
    index_capacity_ = data.indices.size();
  } else {
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, data.indices.size() * sizeof(uint32_t), data.indices.data());
  }
  glBindVertexArray(0);
  index_count_ = static_cast<uint32_t>(data.indices.size());
  parts_ = data.parts;
  min_ = data.bounds_min;
  max_ = data.bounds_max;
}

void GpuMesh::bind() const { glBindVertexArray(vao_); }

void GpuMesh::draw_part(FrameStats& s, size_t part) const {
  if (part >= parts_.size() || parts_[part].index_count == 0) return;
  gl::draw_elements(s, GL_TRIANGLES, static_cast<GLsizei>(parts_[part].index_count), parts_[part].first_index);
}

void GpuMesh::draw_all(FrameStats& s) const {
  if (index_count_ > 0) gl::draw_elements(s, GL_TRIANGLES, static_cast<GLsizei>(index_count_), 0);
}

void GpuMesh::draw_instanced(FrameStats& s, int instances) const {
  if (index_count_ > 0 && instances > 0)
    gl::draw_elements_instanced(s, GL_TRIANGLES, static_cast<GLsizei>(index_count_), 0, instances);
}

}  // namespace lahaut::render
