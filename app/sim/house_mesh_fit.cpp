// fit_house_mesh: a house mesh's fitted vertices into the scene's house numbers (size, hull,
// chimney, curtain rods), by the rules of docs/assets.md "A house mesh in the physics".
#include "sim/house_mesh_fit.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "asset_io/asset_error.hpp"
#include "physics/scene_error.hpp"

namespace lahaut {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

Vec3 to_vec(const glm::vec3& v) { return {v.x, v.y, v.z}; }

std::string vec_text(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", v.x, v.y, v.z);
  return buf;
}

struct Box {
  Vec3 lo{0.0}, hi{0.0};
  Vec3 top_centre() const { return {0.5 * (lo.x + hi.x), hi.y, 0.5 * (lo.z + hi.z)}; }
};

// The named parts whose name passes `match`, fitted, one per distinct box (a node and its one
// mesh often share a name and a box).
template <class Match>
std::vector<Box> parts_named(const assets::MeshData& mesh, const HouseFit& fit, Match match) {
  std::vector<Box> out;
  for (const assets::NamedPart& p : mesh.named) {
    if (!match(lower(p.name))) continue;
    const Box b{fit.apply(to_vec(p.bounds_min)), fit.apply(to_vec(p.bounds_max))};
    const bool seen = std::any_of(out.begin(), out.end(),
                                  [&](const Box& o) { return o.lo == b.lo && o.hi == b.hi; });
    if (!seen) out.push_back(b);
  }
  return out;
}

// The support point (farthest vertex) of `fitted` along `dir`; the first on a tie.
const Vec3& support(const std::vector<Vec3>& fitted, const Vec3& dir) {
  size_t best = 0;
  for (size_t i = 1; i < fitted.size(); ++i)
    if (glm::dot(fitted[i], dir) > glm::dot(fitted[best], dir)) best = i;
  return fitted[best];
}

// The outward planes (normal, offset) of the convex hull of `points`; empty when it is flat.
std::vector<std::pair<Vec3, double>> hull_planes(const std::vector<Vec3>& points) {
  std::vector<double> coords;
  for (const Vec3& p : points) coords.insert(coords.end(), {p.x, p.y, p.z});
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * sizeof(double), static_cast<int>(points.size()), 0.0, 0.0);
  std::vector<std::pair<Vec3, double>> planes;
  for (int f = 0; f < hull.faces.size(); ++f) {
    // Newell's normal over the face's loop of edges.
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* e = first;
    Vec3 n(0.0), centre(0.0);
    int corners = 0;
    do {
      const btVector3 &a = hull.vertices[e->getSourceVertex()],
                      &b = hull.vertices[e->getTargetVertex()];
      n += Vec3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                (a.x() - b.x()) * (a.y() + b.y()));
      centre += Vec3(a.x(), a.y(), a.z());
      ++corners;
      e = e->getNextEdgeOfFace();
    } while (e != first && corners < 1000);
    if (glm::length(n) <= 0.0) continue;
    n = glm::normalize(n);
    centre /= static_cast<double>(corners);
    planes.emplace_back(n, glm::dot(n, centre));
  }
  return planes;
}

// At most kMaxHullPoints vertices of the fitted mesh whose hull holds the mesh as closely as that
// many can: the farthest along the six axes and the eight diagonals (so their bounds are the
// mesh's), then, one at a time, the vertex farthest outside the hull of those chosen (measured:
// on the duck of assimp's test models, axis directions alone left the roof 3.7 cm under the mesh,
// where balloons sank into it on Bullet).
constexpr double kSideWeight = 0.3;
std::vector<Vec3> hull_points(const std::vector<Vec3>& fitted) {
  std::vector<Vec3> out;
  const auto add = [&](const Vec3& p) {
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  };
  for (int a = 0; a < 3; ++a)
    for (const double sign : {1.0, -1.0}) {
      Vec3 d(0.0);
      d[a] = sign;
      add(support(fitted, d));
    }
  for (int i = 0; i < 8; ++i)
    add(support(fitted, Vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1)));
  Vec3 lo = fitted.front(), hi = fitted.front();
  for (const Vec3& p : fitted) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const double enough = 1e-6 * glm::length(hi - lo);
  while (out.size() < kMaxHullPoints) {
    const auto planes = hull_planes(out);
    if (planes.empty()) break;
    size_t far = 0;
    double farthest = enough;
    for (size_t i = 0; i < fitted.size(); ++i) {
      double outside = -INFINITY;
      for (const auto& [n, d] : planes)
        outside = std::max(outside, (glm::dot(n, fitted[i]) - d) * (n.y > 0.3 ? 1.0 : kSideWeight));
      if (outside > farthest) farthest = outside, far = i;
    }
    const size_t had = out.size();
    if (farthest > enough) add(fitted[far]);
    if (out.size() == had) break;  // every vertex is inside (or on) the hull
  }
  return out;
}

// The strings' anchor: the top of a part named chimney (or house.chimney_node), on the mesh's top
// surface over its centre; else house.chimney in mesh coordinates; else the highest point.
void place_chimney(SceneSpec& spec, const assets::MeshData& mesh, const HouseFit& fit,
                   const std::vector<Vec3>& fitted, std::vector<std::string>& notices) {
  HouseSpec& h = spec.house;
  const std::string node = lower(h.chimney_node);
  const std::vector<Box> chimneys = parts_named(mesh, fit, [&](const std::string& name) {
    return node.empty() ? name.find("chimney") != std::string::npos : name == node;
  });
  if (!node.empty() && chimneys.empty()) {
    std::string names;
    for (const assets::NamedPart& p : mesh.named)
      if (names.size() < 200 && names.find("'" + p.name + "'") == std::string::npos)
        names += (names.empty() ? "" : ", ") + ("'" + p.name + "'");
    throw SceneError("house.chimney_node: '" + h.chimney_node + "' is not a part of house mesh " +
                     mesh.source +
                     (names.empty() ? " (it has no named parts)" : " (its parts: " + names + ")"));
  }
  if (!chimneys.empty()) {
    Box all = chimneys.front();
    for (const Box& b : chimneys) all.lo = glm::min(all.lo, b.lo), all.hi = glm::max(all.hi, b.hi);
    Vec3 a = all.top_centre();
    // On the surface there (a hollow flue: its floor), unless that lies below the chimney.
    double y = 0.0;
    const HouseFit inverse{1.0 / fit.scale, Vec3(0.0)};
    const Vec3 raw = inverse.apply(a) - fit.shift;
    if (surface_top(mesh, raw.x, raw.z, y) && fit.apply(Vec3(raw.x, y, raw.z)).y >= all.lo.y - 1e-9)
      a.y = fit.apply(Vec3(raw.x, y, raw.z)).y;
    if (h.chimney_in_mesh)
      notices.push_back("house mesh " + mesh.source +
                        " names a chimney: house.chimney is not used");
    h.chimney = a;
  } else if (h.chimney_in_mesh) {
    h.chimney = fit.apply(h.chimney);
  } else {
    Vec3 top = fitted.front();
    for (const Vec3& p : fitted)
      if (p.y > top.y) top = p;
    h.chimney = top;
    notices.push_back(
        "house mesh " + mesh.source + " has no part named chimney: the strings are tied to its " +
        "highest point " + vec_text(top) + " (name a part chimney, or give house.chimney with " +
        "house.chimney_in_mesh = true)");
  }
  h.chimney_in_mesh = false;  // house frame from here on (a saved state carries it so)
}

// Keeps a curtain of width w and height ht on rod r inside the house's walls.
Vec3 inside_walls(Vec3 r, double w, double ht, const Vec3& size) {
  const double half_x = std::max(0.0, 0.5 * (size.x - w));
  r.x = std::clamp(r.x, -half_x, half_x);
  r.y = std::clamp(r.y, std::min(ht, size.y), size.y);
  r.z = std::clamp(r.z, -0.5 * size.z, 0.5 * size.z);
  return r;
}

// Curtains at the mesh's windows (parts named window*: rods at their top centres, each curtain
// its own window's width and height, curtains.sizes), else at curtains.rods in mesh coordinates
// (sized by curtains.sizes or width x height), else none.
void place_curtains(SceneSpec& spec, const assets::MeshData& mesh, const HouseFit& fit,
                    std::vector<std::string>& notices) {
  CurtainSpec& c = spec.curtains;
  const bool in_mesh = c.rods_in_mesh;
  c.rods_in_mesh = false;
  if (c.count <= 0) return;  // the scene has no curtains
  std::vector<Box> windows =
      parts_named(mesh, fit, [](const std::string& name) { return name.rfind("window", 0) == 0; });
  const size_t all_windows = windows.size();
  // Rods run along x: a window in a side wall (deeper than wide) cannot hold one.
  windows.erase(std::remove_if(windows.begin(), windows.end(),
                               [](const Box& b) { return b.hi.z - b.lo.z > b.hi.x - b.lo.x; }),
                windows.end());
  if (windows.size() < all_windows)
    notices.push_back("house mesh " + mesh.source + ": " +
                      std::to_string(all_windows - windows.size()) +
                      " window(s) in a side wall get no curtain (rods run along x)");
  // A window with no height (a flat part) has no room for a cloth.
  const size_t upright = windows.size();
  windows.erase(std::remove_if(windows.begin(), windows.end(),
                               [&](const Box& b) { return !(b.hi.y - b.lo.y > 1e-6 * spec.house.size.y); }),
                windows.end());
  if (windows.size() < upright)
    notices.push_back("house mesh " + mesh.source + ": " + std::to_string(upright - windows.size()) +
                      " window(s) with no height get no curtain");
  if (!windows.empty()) {
    c.rods.clear();
    c.sizes.clear();
    for (const Box& b : windows) {
      const Vec2 size{b.hi.x - b.lo.x, b.hi.y - b.lo.y};
      c.rods.push_back(inside_walls(b.top_centre(), size.x, size.y, spec.house.size));
      c.sizes.push_back(size);
    }
    c.count = static_cast<int>(c.rods.size());
  } else if (in_mesh) {
    for (size_t i = 0; i < c.rods.size(); ++i) {
      const Vec2 size = c.size_of(static_cast<int>(i));
      c.rods[i] = inside_walls(fit.apply(c.rods[i]), size.x, size.y, spec.house.size);
    }
  } else {
    notices.push_back(
        "house mesh " + mesh.source + " has no part named window*: no curtains (name its " +
        "windows window..., or give curtains.rods with curtains.rods_in_mesh = true)");
    c.count = 0;
    c.rods.clear();
    c.sizes.clear();
  }
}

}  // namespace

HouseFit house_fit(const assets::MeshData& mesh, const Vec3& size) {
  const Vec3 lo = to_vec(mesh.bounds_min), hi = to_vec(mesh.bounds_max);
  const Vec3 ext = glm::max(hi - lo, Vec3(1e-6));  // as the renderer's house_model
  HouseFit f;
  f.scale = std::min(size.x / ext.x, size.z / ext.z);
  f.shift = {-(lo.x + hi.x) * 0.5, -lo.y, -(lo.z + hi.z) * 0.5};
  return f;
}

bool surface_top(const assets::MeshData& mesh, double x, double z, double& y) {
  bool hit = false;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3& a = mesh.vertices[mesh.indices[t]].position;
    const glm::vec3& b = mesh.vertices[mesh.indices[t + 1]].position;
    const glm::vec3& c = mesh.vertices[mesh.indices[t + 2]].position;
    const double d =
        (double(b.z) - c.z) * (double(a.x) - c.x) + (double(c.x) - b.x) * (double(a.z) - c.z);
    if (std::abs(d) < 1e-18) continue;  // seen edge on from above
    const double u = ((double(b.z) - c.z) * (x - c.x) + (double(c.x) - b.x) * (z - c.z)) / d;
    const double v = ((double(c.z) - a.z) * (x - c.x) + (double(a.x) - c.x) * (z - c.z)) / d;
    const double w = 1.0 - u - v, eps = -1e-7;
    if (u < eps || v < eps || w < eps) continue;
    const double h = u * a.y + v * b.y + w * c.y;
    if (!hit || h > y) y = h;
    hit = true;
  }
  return hit;
}

void fit_house_mesh(SceneSpec& spec, const assets::MeshData& mesh,
                    std::vector<std::string>& notices) {
  if (mesh.vertices.empty() || mesh.indices.empty())
    throw SceneError("house mesh " + mesh.source + ": no triangles");
  const Vec3 ext = to_vec(mesh.bounds_max) - to_vec(mesh.bounds_min);
  if (!(std::max(ext.x, ext.z) > 1e-6) || !(ext.y > 1e-6))
    throw SceneError("house mesh " + mesh.source + ": it is flat (bounds " + vec_text(ext) +
                     "), a house needs a footprint and a height");
  const HouseFit fit = house_fit(mesh, spec.house.size);
  std::vector<Vec3> fitted;
  fitted.reserve(mesh.vertices.size());
  for (const assets::Vertex& v : mesh.vertices) fitted.push_back(fit.apply(to_vec(v.position)));
  Vec3 lo = fitted.front(), hi = fitted.front();
  for (const Vec3& p : fitted) lo = glm::min(lo, p), hi = glm::max(hi, p);
  spec.house.size = hi - lo;  // base centre at the house position: lo = (-x/2, 0, -z/2)
  spec.house.hull = hull_points(fitted);
  place_chimney(spec, mesh, fit, fitted, notices);
  place_curtains(spec, mesh, fit, notices);
}

void apply_house_mesh(SceneSpec& spec, const std::string& path, const std::string& named_by,
                      std::vector<std::string>& notices) {
  assets::MeshData mesh;
  try {
    mesh = assets::load_mesh(path);
  } catch (const assets::AssetError& e) {
    if (named_by.empty()) throw;
    std::string m = e.what();  // as SceneMeshes::explain: the key that named the file added
    while (!m.empty() && m.back() == '.') m.pop_back();
    throw assets::AssetError(m + " (" + named_by + ")");
  }
  fit_house_mesh(spec, mesh, notices);
}

}  // namespace lahaut
