#include "render/bird_batch.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "asset_io/asset_paths.hpp"
#include "render/render_error.hpp"

namespace lahaut::render {

namespace {

// Per vertex: both morph targets.
struct BirdVertex {
  glm::vec3 position_up, normal_up, position_down, normal_down;
};

constexpr GLuint kPosUp = 0, kNormalUp = 1, kPosDown = 2, kNormalDown = 3;
constexpr GLuint kInstancePos = 4, kInstanceRot = 5, kInstanceFlap = 6;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

std::vector<BirdInstance> bird_instances(const AnimSnapshot& s, int* skipped) {
  std::vector<BirdInstance> out;
  out.reserve(s.birds.size());
  int bad = 0;
  for (const AnimBird& b : s.birds) {
    const glm::quat q = b.orientation;
    const float qn = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!finite(b.position) || !std::isfinite(qn) || !std::isfinite(b.flap) || !std::isfinite(b.scale) ||
        b.scale <= 0.0f || std::abs(b.position.x) > 1e6f || std::abs(b.position.y) > 1e6f ||
        std::abs(b.position.z) > 1e6f) {
      ++bad;
      continue;
    }
    const glm::vec4 r = qn > 1e-6f ? glm::vec4(q.x, q.y, q.z, q.w) / qn : glm::vec4(0, 0, 0, 1);
    out.push_back({glm::vec4(b.position, b.scale), r, std::clamp(b.flap, -4.0f, 5.0f)});
  }
  if (skipped != nullptr) *skipped = bad;
  return out;
}

BirdMesh make_procedural_bird() {
  // A flat bird: a body diamond along z and two wing triangles raised or lowered at the tips.
  BirdMesh m;
  const auto build = [](float tip_y) {
    assets::MeshData d;
    const glm::vec3 p[] = {{0, 0, 0.28f},    {0.06f, 0, 0}, {0, 0, -0.3f}, {-0.06f, 0, 0},
                           {0.5f, tip_y, -0.05f}, {0.05f, 0, 0.08f}, {0.05f, 0, -0.1f},
                           {-0.5f, tip_y, -0.05f}, {-0.05f, 0, 0.08f}, {-0.05f, 0, -0.1f}};
    const uint32_t tri[][3] = {{0, 1, 2}, {0, 2, 3}, {5, 4, 6}, {8, 9, 7}};
    for (const auto& t : tri) {
      const glm::vec3 n = glm::normalize(glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]) + glm::vec3(0, 1e-6f, 0));
      for (uint32_t k : t) {
        d.indices.push_back(static_cast<uint32_t>(d.vertices.size()));
        d.vertices.push_back({p[k], n, {0, 0}});
      }
    }
    assets::MeshPart part;
    part.index_count = static_cast<uint32_t>(d.indices.size());
    part.material.name = "bird";
    part.material.color = {0.05f, 0.05f, 0.06f};
    d.parts.push_back(part);
    d.source = "procedural bird";
    d.compute_bounds();
    return d;
  };
  m.up = build(0.3f);
  m.down = build(-0.3f);
  return m;
}

namespace {

// The generated bird's wingspan (assets/meshes/bird_down.obj, wings down): a user's pair is
// scaled so that its widest pose spans this much, its bounds centred on the origin.
constexpr float kBirdSpan = 0.86f;

void check_pair(const BirdMesh& m) {
  if (m.up.vertices.size() != m.down.vertices.size() || m.up.vertices.empty())
    throw RenderError("bird meshes " + m.up.source + " and " + m.down.source + " differ: " +
                      std::to_string(m.up.vertices.size()) + " vs " + std::to_string(m.down.vertices.size()) +
                      " vertices (morph targets need the same vertex order)");
}

void fit_bird(BirdMesh& m) {
  const glm::vec3 lo = glm::min(m.up.bounds_min, m.down.bounds_min);
  const glm::vec3 hi = glm::max(m.up.bounds_max, m.down.bounds_max);
  const float span = std::max(hi.x - lo.x, hi.z - lo.z);
  const float s = span > 0.0f && std::isfinite(span) ? kBirdSpan / span : 1.0f;
  const glm::vec3 centre = 0.5f * (lo + hi);
  for (assets::MeshData* d : {&m.up, &m.down}) {
    for (assets::Vertex& v : d->vertices) v.position = (v.position - centre) * s;
    d->compute_bounds();
  }
}

}  // namespace

BirdMesh load_bird_meshes(const std::filesystem::path& up_mesh, const std::filesystem::path& down_mesh) {
  assets::MeshLoadOptions keep;
  keep.join_vertices = false;  // morph targets: the vertex order must stay as written
  if (!up_mesh.empty() || !down_mesh.empty()) {
    // A user's pair (an empty side is the generated mesh): both must load and match.
    BirdMesh m{assets::load_mesh(up_mesh.empty() ? assets::asset_path("meshes/bird_up.obj") : up_mesh, keep),
               assets::load_mesh(down_mesh.empty() ? assets::asset_path("meshes/bird_down.obj") : down_mesh, keep)};
    check_pair(m);
    fit_bird(m);
    return m;
  }
  const auto up = assets::asset_path("meshes/bird_up.obj"), down = assets::asset_path("meshes/bird_down.obj");
  if (!std::filesystem::exists(up) || !std::filesystem::exists(down)) {
    assets::warn("bird mesh " + up.string() + " or " + down.string() + " not found: drawing a procedural bird");
    return make_procedural_bird();
  }
  return {assets::load_mesh(up, keep), assets::load_mesh(down, keep)};
}

BirdBatch::BirdBatch(const BirdMesh& mesh) {
  check_pair(mesh);
  std::vector<BirdVertex> verts(mesh.up.vertices.size());
  for (size_t i = 0; i < verts.size(); ++i)
    verts[i] = {mesh.up.vertices[i].position, mesh.up.vertices[i].normal, mesh.down.vertices[i].position,
                mesh.down.vertices[i].normal};
  if (!mesh.up.parts.empty()) material_ = mesh.up.parts[0].material;
  index_count_ = static_cast<unsigned>(mesh.up.indices.size());

  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glGenBuffers(1, &instance_vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(BirdVertex)), verts.data(),
               GL_STATIC_DRAW);
  const auto attrib = [](GLuint loc, size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, 3, GL_FLOAT, GL_FALSE, sizeof(BirdVertex), reinterpret_cast<void*>(offset));
  };
  attrib(kPosUp, offsetof(BirdVertex, position_up));
  attrib(kNormalUp, offsetof(BirdVertex, normal_up));
  attrib(kPosDown, offsetof(BirdVertex, position_down));
  attrib(kNormalDown, offsetof(BirdVertex, normal_down));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.up.indices.size() * sizeof(uint32_t)),
               mesh.up.indices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  const auto instance = [](GLuint loc, int n, size_t offset) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, sizeof(BirdInstance), reinterpret_cast<void*>(offset));
    glVertexAttribDivisor(loc, 1);
  };
  instance(kInstancePos, 4, offsetof(BirdInstance, position_scale));
  instance(kInstanceRot, 4, offsetof(BirdInstance, rotation));
  instance(kInstanceFlap, 1, offsetof(BirdInstance, flap));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

BirdBatch::~BirdBatch() {
  glDeleteBuffers(1, &instance_vbo_);
  glDeleteBuffers(1, &ebo_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void BirdBatch::upload(const AnimSnapshot* snapshot, FrameStats& stats) {
  if (snapshot == nullptr) {
    count_ = 0;
    stats.birds_drawn = 0;
    return;
  }
  scratch_ = bird_instances(*snapshot);
  count_ = static_cast<int>(scratch_.size());
  stats.birds_drawn = count_;
  if (count_ == 0) return;
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  if (scratch_.size() > capacity_) {
    capacity_ = std::max<size_t>(scratch_.size(), capacity_ * 2);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_ * sizeof(BirdInstance)), nullptr,
                 GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(scratch_.size() * sizeof(BirdInstance)),
                  scratch_.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void BirdBatch::draw(FrameStats& stats) const {
  if (count_ == 0) return;
  glBindVertexArray(vao_);
  gl::draw_elements_instanced(stats, GL_TRIANGLES, static_cast<GLsizei>(index_count_), 0, count_);
}

void BirdBatch::draw_shadow(FrameStats& stats) const { draw(stats); }

}  // namespace lahaut::render
