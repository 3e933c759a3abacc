// Build-time helpers of the balloon layouts (BalloonFactory, canopy_layout): placed spheres in a
// dense uniform grid for overlap checks, and a sphere's gap to the house box. Not used in a step.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "scene_spec.hpp"

namespace lahaut::layout {

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Placed spheres in a dense uniform grid over the layout's bounding box, for its overlap checks
// (build time only). Cells are linked lists through the sphere arrays.
class SphereGrid {
 public:
  SphereGrid(const Vec3& lo, const Vec3& hi, double cell) : lo_(lo), inv_(1.0 / cell) {
    for (int a = 0; a < 3; ++a) dim_[a] = std::max(1, static_cast<int>((hi[a] - lo[a]) * inv_) + 1);
    head_.assign(static_cast<size_t>(dim_[0]) * dim_[1] * dim_[2], -1);
  }
  void add(const Vec3& c, double r) {
    const int id = static_cast<int>(c_.size());
    c_.push_back(c);
    r_.push_back(r);
    int x, y, z;
    coords(c, x, y, z);
    int& h = head_[index(x, y, z)];
    link_.push_back(h);
    h = id;
  }
  // True when a sphere (c, r) comes closer than `clearance` to a placed one. Spheres are at most
  // half a cell in radius, so the 27 cells around c hold every candidate.
  bool hits(const Vec3& c, double r, double clearance) const {
    int x, y, z;
    coords(c, x, y, z);
    for (int ix = std::max(0, x - 1); ix <= std::min(dim_[0] - 1, x + 1); ++ix)
      for (int iy = std::max(0, y - 1); iy <= std::min(dim_[1] - 1, y + 1); ++iy)
        for (int iz = std::max(0, z - 1); iz <= std::min(dim_[2] - 1, z + 1); ++iz)
          for (int id = head_[index(ix, iy, iz)]; id >= 0; id = link_[id]) {
            const Vec3 d = c_[id] - c;
            const double rr = r + r_[id] + clearance;
            if (dot(d, d) < rr * rr) return true;
          }
    return false;
  }

 private:
  void coords(const Vec3& c, int& x, int& y, int& z) const {
    auto one = [&](int a) { return std::clamp(static_cast<int>(std::floor((c[a] - lo_[a]) * inv_)), 0, dim_[a] - 1); };
    x = one(0), y = one(1), z = one(2);
  }
  size_t index(int x, int y, int z) const { return (static_cast<size_t>(x) * dim_[1] + y) * dim_[2] + z; }
  Vec3 lo_;
  double inv_;
  int dim_[3];
  std::vector<int> head_, link_;
  std::vector<Vec3> c_;
  std::vector<double> r_;
};

// Distance from a sphere centre to the house box, minus its radius (< 0: inside).
inline double box_gap(const Vec3& c, double r, const Vec3& base, const Vec3& size) {
  const Vec3 lo{base.x - 0.5 * size.x, base.y, base.z - 0.5 * size.z};
  const Vec3 hi{base.x + 0.5 * size.x, base.y + size.y, base.z + 0.5 * size.z};
  const Vec3 q{std::clamp(c.x, lo.x, hi.x), std::clamp(c.y, lo.y, hi.y), std::clamp(c.z, lo.z, hi.z)};
  const Vec3 d = c - q;
  return std::sqrt(dot(d, d)) - r;
}

}  // namespace lahaut::layout
