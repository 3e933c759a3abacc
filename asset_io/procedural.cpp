// The procedural meshes (procedural.hpp): CPU geometry, no GL.
#include "asset_io/procedural.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace lahaut::assets {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

struct Builder {
  MeshData mesh;
  std::vector<uint32_t> part_indices;
  Material material;

  void quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec2 uv_scale = {1, 1}) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, d - a));
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    const float w = glm::length(b - a) * uv_scale.x, h = glm::length(d - a) * uv_scale.y;
    mesh.vertices.push_back({a, n, {0, 0}});
    mesh.vertices.push_back({b, n, {w, 0}});
    mesh.vertices.push_back({c, n, {w, h}});
    mesh.vertices.push_back({d, n, {0, h}});
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) part_indices.push_back(base + i);
  }
  void triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back({a, n, {a.x, a.y}});
    mesh.vertices.push_back({b, n, {b.x, b.y}});
    mesh.vertices.push_back({c, n, {c.x, c.y}});
    for (uint32_t i : {0u, 1u, 2u}) part_indices.push_back(base + i);
  }
  // Axis-aligned box, outward faces (no bottom when open_bottom).
  void box(glm::vec3 lo, glm::vec3 hi, bool open_bottom = false) {
    const glm::vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                            {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    quad(p[4], p[5], p[6], p[7]);  // +z
    quad(p[1], p[0], p[3], p[2]);  // -z
    quad(p[5], p[1], p[2], p[6]);  // +x
    quad(p[0], p[4], p[7], p[3]);  // -x
    quad(p[7], p[6], p[2], p[3]);  // +y
    if (!open_bottom) quad(p[0], p[1], p[5], p[4]);
  }
  void end_part(Material m) {
    if (part_indices.empty()) return;
    MeshPart part;
    part.first_index = static_cast<uint32_t>(mesh.indices.size());
    part.index_count = static_cast<uint32_t>(part_indices.size());
    part.material = std::move(m);
    mesh.indices.insert(mesh.indices.end(), part_indices.begin(), part_indices.end());
    part_indices.clear();
    mesh.parts.push_back(std::move(part));
  }
};

Material named(const char* name, glm::vec3 color, float specular = 0.05f) {
  Material m;
  m.name = name;
  m.color = color;
  m.specular = specular;
  return m;
}

}  // namespace

MeshData make_box_house(const glm::vec3& size) {
  Builder b;
  const float hx = size.x / 2, h = size.y, hz = size.z / 2;
  const float ridge = h + 1.0f, eave = 0.25f;
  b.box({-hx, -0.2f, -hz}, {hx, h, hz}, true);
  b.triangle({-hx, h, hz}, {hx, h, hz}, {0, ridge, hz});  // front gable
  b.triangle({hx, h, -hz}, {-hx, h, -hz}, {0, ridge, -hz});
  b.end_part(named("walls", {0.55f, 0.66f, 0.70f}));
  // Roof slopes overhang the walls.
  const float rx = hx + eave, rz = hz + eave, drop = eave * (ridge - h) / hx;
  b.quad({-rx, h - drop, rz}, {0, ridge, rz}, {0, ridge, -rz}, {-rx, h - drop, -rz});
  b.quad({0, ridge, rz}, {rx, h - drop, rz}, {rx, h - drop, -rz}, {0, ridge, -rz});
  b.end_part(named("roof", {0.30f, 0.22f, 0.20f}));
  b.box({-0.6f, 2.6f, 0.6f}, {-0.2f, 3.35f, 1.0f});
  b.end_part(named("brick", {0.45f, 0.15f, 0.10f}));
  b.box({-0.35f, 0.0f, hz}, {0.35f, 1.7f, hz + 0.03f});
  b.end_part(named("door", {0.62f, 0.20f, 0.12f}));
  for (float x : {-1.1f, 1.1f}) b.box({x - 0.45f, 0.85f, hz}, {x + 0.45f, 2.05f, hz + 0.02f});
  b.end_part(named("trim", {0.92f, 0.90f, 0.84f}));
  Material glass = named("glass", {0.35f, 0.45f, 0.55f}, 0.8f);
  glass.glass = true;
  glass.opacity = 0.7f;
  glass.shininess = 80.0f;
  for (float x : {-1.1f, 1.1f}) b.quad({x - 0.38f, 0.92f, hz + 0.04f}, {x + 0.38f, 0.92f, hz + 0.04f},
                                       {x + 0.38f, 1.98f, hz + 0.04f}, {x - 0.38f, 1.98f, hz + 0.04f});
  b.end_part(glass);
  b.mesh.source = "procedural box house";
  b.mesh.compute_bounds();
  return std::move(b.mesh);
}

MeshData make_balloon(int segments, int rings) {
  MeshData m;
  // Profile r(y): a sphere of radius 1 above the equator, an egg's narrowing below, then a knot.
  std::vector<glm::vec2> profile;  // (radius, y) from the top down
  for (int i = 0; i <= rings; ++i) {
    const float t = kPi * static_cast<float>(i) / rings;  // polar angle from +y
    float r = std::sin(t), y = std::cos(t);
    if (y < 0.0f) y *= 1.45f;  // egg: longer below, wider at the top
    profile.push_back({r, y});
  }
  profile.back() = {0.10f, -1.45f};
  profile.push_back({0.14f, -1.58f});
  profile.push_back({0.10f, -1.72f});
  profile.push_back({0.0f, -1.75f});
  const int n = static_cast<int>(profile.size());
  for (int i = 0; i < n; ++i) {
    // Normal of the profile curve from its neighbours.
    const glm::vec2 a = profile[std::max(i - 1, 0)], c = profile[std::min(i + 1, n - 1)];
    const glm::vec2 tangent = c - a;
    glm::vec2 nrm = glm::normalize(glm::vec2(-tangent.y, tangent.x));
    if (nrm.x < 0) nrm = -nrm;
    if (i == 0) nrm = {0, 1};
    if (i == n - 1) nrm = {0, -1};
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2 * kPi * static_cast<float>(s) / segments;
      const glm::vec3 dir{std::cos(phi), 0, -std::sin(phi)};
      Vertex v;
      v.position = glm::vec3(dir.x * profile[i].x, profile[i].y, dir.z * profile[i].x);
      v.normal = glm::normalize(glm::vec3(dir.x * nrm.x, nrm.y, dir.z * nrm.x));
      v.uv = {static_cast<float>(s) / segments, static_cast<float>(i) / (n - 1)};
      m.vertices.push_back(v);
    }
  }
  for (int i = 0; i + 1 < n; ++i)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = i * (segments + 1) + s, b = a + segments + 1;
      for (uint32_t k : {a, b, a + 1, a + 1, b, b + 1}) m.indices.push_back(k);
    }
  MeshPart part;
  part.index_count = static_cast<uint32_t>(m.indices.size());
  part.material.name = "balloon";
  m.parts.push_back(part);
  m.source = "procedural balloon";
  m.compute_bounds();
  return m;
}

MeshData make_pipe(int rings, int segments) {
  MeshData m;
  for (int i = 0; i < rings; ++i) {
    const float y = static_cast<float>(i) / (rings - 1);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2 * kPi * static_cast<float>(s) / segments;
      const glm::vec3 n{std::cos(phi), 0, -std::sin(phi)};
      m.vertices.push_back({glm::vec3(n.x, y, n.z), n, {static_cast<float>(s) / segments, y}});
    }
  }
  for (int i = 0; i + 1 < rings; ++i)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = i * (segments + 1) + s, b = a + segments + 1;
      for (uint32_t k : {a, a + 1, b, a + 1, b + 1, b}) m.indices.push_back(k);
    }
  MeshPart part;
  part.index_count = static_cast<uint32_t>(m.indices.size());
  part.material = named("pipe", {0.35f, 0.33f, 0.32f}, 0.5f);
  m.parts.push_back(part);
  m.source = "procedural pipe";
  m.compute_bounds();
  return m;
}

MeshData make_ground(float size, float top, float tile) {
  Builder b;
  const float h = size / 2, bottom = top - 0.6f, s = 1.0f / tile;
  // The top face carries world-space uvs so the texture tiles at a fixed size.
  const auto base = static_cast<uint32_t>(b.mesh.vertices.size());
  const glm::vec3 up{0, 1, 0};
  b.mesh.vertices.push_back({{-h, top, h}, up, {-h * s, -h * s}});
  b.mesh.vertices.push_back({{h, top, h}, up, {h * s, -h * s}});
  b.mesh.vertices.push_back({{h, top, -h}, up, {h * s, h * s}});
  b.mesh.vertices.push_back({{-h, top, -h}, up, {-h * s, h * s}});
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) b.part_indices.push_back(base + i);
  b.quad({-h, bottom, h}, {h, bottom, h}, {h, top, h}, {-h, top, h}, {s, s});
  b.quad({h, bottom, -h}, {-h, bottom, -h}, {-h, top, -h}, {h, top, -h}, {s, s});
  b.quad({h, bottom, h}, {h, bottom, -h}, {h, top, -h}, {h, top, h}, {s, s});
  b.quad({-h, bottom, -h}, {-h, bottom, h}, {-h, top, h}, {-h, top, -h}, {s, s});
  b.end_part(named("ground", {1.0f, 1.0f, 1.0f}, 0.02f));
  b.mesh.source = "procedural ground";
  b.mesh.compute_bounds();
  return std::move(b.mesh);
}

MeshData make_quad() {
  Builder b;
  b.quad({-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0});
  b.end_part(named("quad", {1, 1, 1}));
  b.mesh.source = "procedural quad";
  b.mesh.compute_bounds();
  return std::move(b.mesh);
}

}  // namespace lahaut::assets
