#include "canopy_shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <string>
#include <utility>

#include <glm/common.hpp>

#include "canopy_builtin_shapes.hpp"
#include "scene_error.hpp"

namespace lahaut {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

std::string point_text(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", p.x, p.y, p.z);
  return buf;
}

[[noreturn]] void fail(const SceneSpec& spec, const std::string& why) {
  throw SceneError("canopy.shape " + spec.canopy.shape + ": " + why);
}

struct Less {
  bool operator()(const Vec3& a, const Vec3& b) const {
    return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
  }
};

// Corners welded by position (a loader may split a corner by its normals or uvs): the mesh is a
// solid when each edge between welded corners borders exactly two triangles, once each way.
void check_closed(const SceneSpec& spec, const std::vector<Vec3>& tri) {
  std::map<Vec3, int, Less> ids;
  std::vector<Vec3> at;
  auto id = [&](const Vec3& p) {
    auto [it, fresh] = ids.emplace(p, static_cast<int>(at.size()));
    if (fresh) at.push_back(p);
    return it->second;
  };
  std::map<std::pair<int, int>, int> directed;
  for (size_t t = 0; t + 2 < tri.size(); t += 3) {
    const int v[3] = {id(tri[t]), id(tri[t + 1]), id(tri[t + 2])};
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;  // a degenerate sliver bounds nothing
    for (int e = 0; e < 3; ++e) ++directed[{v[e], v[(e + 1) % 3]}];
  }
  for (const auto& [e, n] : directed) {
    const auto back = directed.find({e.second, e.first});
    const int other = back == directed.end() ? 0 : back->second;
    const Vec3 mid = 0.5 * (at[e.first] + at[e.second]);
    if (n + other == 1)
      fail(spec, "the mesh is open (an edge of only one triangle at " + point_text(mid) +
                     "); a canopy shape must be a closed surface");
    if (n + other > 2)
      fail(spec, "the mesh is not manifold (an edge of " + std::to_string(n + other) + " triangles at " +
                     point_text(mid) + ")");
    if (n != 1)
      fail(spec, "the mesh is not manifold (two triangles wound the same way on the edge at " +
                     point_text(mid) + ")");
  }
}

}  // namespace

CanopyShape::CanopyShape(const SceneSpec& spec) {
  const CanopySpec& c = spec.canopy;
  // A built-in shape (a name without a file extension) is built here; a file's triangles are the
  // app's to load.
  const std::vector<Vec3> builtin = c.triangles.empty() && canopy_shapes::is_builtin(c.shape)
                                        ? canopy_shapes::triangles(c.shape)
                                        : std::vector<Vec3>{};
  const std::vector<Vec3>& triangles = builtin.empty() ? c.triangles : builtin;
  if (triangles.empty()) fail(spec, "no mesh was loaded (the app reads the file before a build)");
  if (triangles.size() % 3 != 0) fail(spec, "the triangle list is not a multiple of 3 corners");
  check_closed(spec, triangles);

  Vec3 mlo{1e300}, mhi{-1e300};
  for (const Vec3& p : triangles) mlo = glm::min(mlo, p), mhi = glm::max(mhi, p);
  const Vec3 ext = mhi - mlo;
  const double e = std::max({ext.x, ext.y, ext.z});
  double v6 = 0.0;  // six times the signed volume (the divergence theorem over the triangles)
  for (size_t t = 0; t < triangles.size(); t += 3)
    v6 += dot(triangles[t] - mlo, cross(triangles[t + 1] - mlo, triangles[t + 2] - mlo));
  if (!(e > 0.0) || !(std::abs(v6) / 6.0 > 1e-6 * e * e * e))
    fail(spec, "the shape has no volume (its triangles enclose " + std::to_string(std::abs(v6) / 6.0) +
                   " cubic units in a box " + point_text(ext) + ")");

  // Placed: the largest extent is `size`, the bounds' centre `offset` above the anchor.
  const double k = c.size / e;
  const Vec3 centre = spec.house.chimney + c.offset, mid = 0.5 * (mlo + mhi);
  std::vector<Vec3> tri(triangles.size());
  for (size_t i = 0; i < tri.size(); ++i) tri[i] = centre + k * (triangles[i] - mid);
  lo_ = centre - 0.5 * k * ext;
  hi_ = centre + 0.5 * k * ext;
  volume_ = std::abs(v6) / 6.0 * k * k * k;
  std::map<Vec3, int, Less> seen;
  for (const Vec3& p : tri)
    if (seen.emplace(p, 0).second) corners_.push_back(p);
  build_columns(tri);
  build_field(0.5 * spec.balloons.radius * spec.balloons.scale_min);
  if (!any_inside_)
    fail(spec, "the shape is thinner than its voxels (a " + std::to_string(kVoxels) +
                   "th of its size) everywhere: it holds no balloon");
}

void CanopyShape::build_columns(const std::vector<Vec3>& tri) {
  const Vec3 ext = hi_ - lo_;
  column_step_ = std::max(ext.y, ext.z) / kColumns;
  ny_ = static_cast<int>(ext.y / column_step_) + 1;
  nz_ = static_cast<int>(ext.z / column_step_) + 1;
  // Column lines a little off the cell centres, so that they do not pass through the vertices
  // and edges of a mesh made on a regular grid (a crossing counted twice flips the parity).
  const double off = 0.5 + 0.0123456789;
  std::vector<std::vector<double>> cols(static_cast<size_t>(ny_) * nz_);
  for (size_t t = 0; t < tri.size(); t += 3) {
    const Vec3 &a = tri[t], &b = tri[t + 1], &c = tri[t + 2];
    const double by = b.y - a.y, bz = b.z - a.z, cy = c.y - a.y, cz = c.z - a.z;
    const double d = by * cz - bz * cy;
    if (std::abs(d) < 1e-18) continue;  // edge-on to the rays
    const int j0 = std::max(0, static_cast<int>(std::floor((std::min({a.y, b.y, c.y}) - lo_.y) / column_step_ - off)));
    const int j1 = std::min(ny_ - 1, static_cast<int>(std::ceil((std::max({a.y, b.y, c.y}) - lo_.y) / column_step_ - off)));
    const int k0 = std::max(0, static_cast<int>(std::floor((std::min({a.z, b.z, c.z}) - lo_.z) / column_step_ - off)));
    const int k1 = std::min(nz_ - 1, static_cast<int>(std::ceil((std::max({a.z, b.z, c.z}) - lo_.z) / column_step_ - off)));
    for (int j = j0; j <= j1; ++j)
      for (int k = k0; k <= k1; ++k) {
        const double py = lo_.y + (j + off) * column_step_ - a.y, pz = lo_.z + (k + off) * column_step_ - a.z;
        const double u = (py * cz - pz * cy) / d, v = (by * pz - bz * py) / d;
        if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
        cols[static_cast<size_t>(j) * nz_ + k].push_back(a.x + u * (b.x - a.x) + v * (c.x - a.x));
      }
  }
  start_.assign(cols.size() + 1, 0);
  for (size_t i = 0; i < cols.size(); ++i) {
    std::sort(cols[i].begin(), cols[i].end());
    start_[i + 1] = start_[i] + static_cast<int>(cols[i].size());
    xs_.insert(xs_.end(), cols[i].begin(), cols[i].end());
  }
}

bool CanopyShape::contains(const Vec3& p) const {
  const int j = static_cast<int>(std::floor((p.y - lo_.y) / column_step_));
  const int k = static_cast<int>(std::floor((p.z - lo_.z) / column_step_));
  if (j < 0 || k < 0 || j >= ny_ || k >= nz_ || !(p.x >= lo_.x && p.x <= hi_.x)) return false;
  const size_t c = static_cast<size_t>(j) * nz_ + k;
  const auto first = xs_.begin() + start_[c], last = xs_.begin() + start_[c + 1];
  return (std::lower_bound(first, last, p.x) - first) % 2 == 1;
}

// From the seed voxels outward, each voxel takes the nearest seed centre its neighbours know of
// (a wavefront that revisits a voxel when a nearer one reaches it): within a voxel or so of the
// true nearest, which is all a soft force needs. Returns the squared distances.
std::vector<double> CanopyShape::propagate(const std::vector<uint8_t>& seed) {
  const size_t n = seed.size();
  std::vector<double> best(n, 1e300);
  std::deque<int> queue;
  for (size_t i = 0; i < n; ++i)
    if (seed[i]) target_[i] = centre(static_cast<int>(i)), best[i] = 0.0, queue.push_back(static_cast<int>(i));
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const int x = i / (dim_[1] * dim_[2]), y = (i / dim_[2]) % dim_[1], z = i % dim_[2];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const int X = x + dx, Y = y + dy, Z = z + dz;
          if (X < 0 || Y < 0 || Z < 0 || X >= dim_[0] || Y >= dim_[1] || Z >= dim_[2]) continue;
          const int j = (X * dim_[1] + Y) * dim_[2] + Z;
          if (seed[j]) continue;
          const Vec3 d = centre(j) - target_[i];
          const double d2 = dot(d, d);
          if (d2 >= best[j] - 1e-12) continue;
          best[j] = d2, target_[j] = target_[i];
          queue.push_back(j);
        }
  }
  return best;
}

Vec3 CanopyShape::centre(int i) const {
  const int x = i / (dim_[1] * dim_[2]), y = (i / dim_[2]) % dim_[1], z = i % dim_[2];
  return field_lo_ + voxel_ * Vec3{x + 0.5, y + 0.5, z + 0.5};
}

// The shaper's target is the shape's core: the inside voxels at least `margin` from the outside
// (half the smallest balloon's radius), so that a balloon it pulls back rests with its centre
// inside the shape, not on its surface, where any push would put it out again.
void CanopyShape::build_field(double margin) {
  const Vec3 ext = hi_ - lo_;
  const double e = std::max({ext.x, ext.y, ext.z}), pad = 0.25 * e;
  voxel_ = (e + 2.0 * pad) / kVoxels;
  field_lo_ = lo_ - Vec3{pad};
  for (int a = 0; a < 3; ++a) dim_[a] = static_cast<int>(std::ceil((ext[a] + 2.0 * pad) / voxel_));
  const size_t n = static_cast<size_t>(dim_[0]) * dim_[1] * dim_[2];
  std::vector<uint8_t> in(n, 0), out(n, 0);
  target_.assign(n, Vec3{0.0});
  for (size_t i = 0; i < n; ++i) in[i] = contains(centre(static_cast<int>(i))), out[i] = !in[i];
  // Depth: from the outside voxels inward (an outside centre lies about half a voxel out).
  const std::vector<double> depth2 = propagate(out);
  const double need = margin + 0.5 * voxel_;
  inside_.assign(n, 0);
  for (size_t i = 0; i < n; ++i) inside_[i] = in[i] && depth2[i] >= need * need;
  any_inside_ = std::any_of(in.begin(), in.end(), [](uint8_t f) { return f != 0; });
  if (std::none_of(inside_.begin(), inside_.end(), [](uint8_t f) { return f != 0; })) inside_ = in;
  propagate(inside_);
}

int CanopyShape::voxel(const Vec3& p) const {
  int c[3];
  for (int a = 0; a < 3; ++a)
    c[a] = std::clamp(static_cast<int>(std::floor((p[a] - field_lo_[a]) / voxel_)), 0, dim_[a] - 1);
  return (c[0] * dim_[1] + c[1]) * dim_[2] + c[2];
}

bool CanopyShape::voxel_inside(const Vec3& p) const {
  for (int a = 0; a < 3; ++a)
    if (!(p[a] >= field_lo_[a] && p[a] < field_lo_[a] + dim_[a] * voxel_)) return false;
  return inside_[voxel(p)] != 0;
}

Vec3 CanopyShape::nearest_inside(const Vec3& p) const { return voxel_inside(p) ? p : target_[voxel(p)]; }

// Outside the core, the targets blended trilinearly between the eight voxel centres around p (p
// clamped to the centres' span first); p itself in a core voxel. A core voxel's target is its own
// centre, so the pull still starts at hold times half a voxel where the core ends, as
// nearest_inside's (a step normal to the core's face: it gives back on the way in what it took
// on the way out), but it no longer jumps from one outside voxel to the next, where the nearest
// core voxel changes sideways. Those jumps (up to hold times a voxel, about 110 at the film's
// size and hold 300, against a balloon's lift of 5) did work around a loop: a balloon that
// crossed voxel faces was kicked each time, and the film's pressed cloud canopy churned.
Vec3 CanopyShape::pull_target(const Vec3& p) const {
  if (voxel_inside(p)) return p;
  int i0[3], i1[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double u = std::clamp((p[a] - field_lo_[a]) / voxel_ - 0.5, 0.0, dim_[a] - 1.0);
    i0[a] = std::min(static_cast<int>(u), dim_[a] - 1);
    i1[a] = std::min(i0[a] + 1, dim_[a] - 1);
    f[a] = u - i0[a];
  }
  Vec3 q{0.0};
  for (int c = 0; c < 8; ++c) {
    const int x = c & 4 ? i1[0] : i0[0], y = c & 2 ? i1[1] : i0[1], z = c & 1 ? i1[2] : i0[2];
    const double w = (c & 4 ? f[0] : 1.0 - f[0]) * (c & 2 ? f[1] : 1.0 - f[1]) * (c & 1 ? f[2] : 1.0 - f[2]);
    if (w != 0.0) q += w * target_[(x * dim_[1] + y) * dim_[2] + z];
  }
  return q;
}

}  // namespace lahaut
