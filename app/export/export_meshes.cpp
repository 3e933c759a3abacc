#include "export/export_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

#include "asset_io/asset_error.hpp"
#include "asset_io/asset_paths.hpp"
#include "asset_io/mesh_fit.hpp"
#include "asset_io/procedural.hpp"

namespace lahaut::exporter {

namespace fs = std::filesystem;

namespace {

// The generated bird's wingspan (render/bird_batch.cpp's kBirdSpan): a user's pair is scaled so
// that its widest pose spans this much, its bounds centred on the origin.
constexpr float kBirdSpan = 0.86f;

assets::MeshData generated(const char* relative, const char* what, assets::MeshData (*fallback)(),
                           const assets::MeshLoadOptions& options = {}) {
  const fs::path path = assets::asset_path(relative);
  if (!fs::exists(path)) {
    assets::MeshData m = fallback();
    assets::warn(std::string(what) + " mesh " + path.string() + " not found: exporting a " + m.source);
    return m;
  }
  return assets::load_mesh(path, options);
}

assets::MeshData box_house() { return assets::make_box_house(); }
assets::MeshData egg_balloon() { return assets::make_balloon(); }
assets::MeshData open_pipe() { return assets::make_pipe(); }

// A user's house: its footprint scaled uniformly into the house's box, base on the ground
// (render/scene_renderer.cpp's house_model, baked into the vertices).
void fit_house(assets::MeshData& m, const glm::vec3& size) {
  m.compute_bounds();
  const glm::vec3 lo = m.bounds_min, hi = m.bounds_max, ext = glm::max(hi - lo, glm::vec3(1e-6f));
  const float k = std::min(size.x / ext.x, size.z / ext.z);
  const glm::vec3 shift{-(lo.x + hi.x) * 0.5f, -lo.y, -(lo.z + hi.z) * 0.5f};
  for (assets::Vertex& v : m.vertices) v.position = (v.position + shift) * k;
  m.compute_bounds();
}

void fit_bird(assets::MeshData& up, assets::MeshData& down) {
  const glm::vec3 lo = glm::min(up.bounds_min, down.bounds_min), hi = glm::max(up.bounds_max, down.bounds_max);
  const float span = std::max(hi.x - lo.x, hi.z - lo.z);
  const float s = span > 0.0f && std::isfinite(span) ? kBirdSpan / span : 1.0f;
  const glm::vec3 centre = 0.5f * (lo + hi);
  for (assets::MeshData* d : {&up, &down}) {
    for (assets::Vertex& v : d->vertices) v.position = (v.position - centre) * s;
    d->compute_bounds();
  }
}

}  // namespace

ExportMeshes load_export_meshes(const MeshPaths& p, const glm::vec3& house_size) {
  ExportMeshes m;
  if (p.house.empty()) {
    m.house = generated("meshes/house.obj", "house", box_house);
  } else {
    m.house = assets::load_mesh(p.house);
    fit_house(m.house, house_size);
  }
  if (p.balloon.empty()) {
    m.balloon = generated("meshes/balloon.obj", "balloon", egg_balloon);
  } else {
    m.balloon = assets::load_mesh(p.balloon);
    assets::fit_balloon(m.balloon);  // as the renderer draws it (asset_io/mesh_fit.hpp)
  }
  m.pipe = generated("meshes/pipe.obj", "pipe", open_pipe);
  assets::MeshLoadOptions keep;
  keep.join_vertices = false;  // morph targets: the vertex order must stay as written
  const bool user_bird = !p.bird_up.empty() || !p.bird_down.empty();
  m.bird_up = assets::load_mesh(p.bird_up.empty() ? assets::asset_path("meshes/bird_up.obj") : p.bird_up, keep);
  m.bird_down = assets::load_mesh(p.bird_down.empty() ? assets::asset_path("meshes/bird_down.obj") : p.bird_down, keep);
  if (m.bird_up.vertices.size() != m.bird_down.vertices.size())
    throw assets::AssetError("bird meshes " + m.bird_up.source + " and " + m.bird_down.source + " differ: " +
                             std::to_string(m.bird_up.vertices.size()) + " vs " +
                             std::to_string(m.bird_down.vertices.size()) +
                             " vertices (morph targets need the same vertices in the same order)");
  if (user_bird) fit_bird(m.bird_up, m.bird_down);
  return m;
}

}  // namespace lahaut::exporter
