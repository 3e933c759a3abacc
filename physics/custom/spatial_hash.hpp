// SpatialHash: the broad phase of balloon contacts. Spheres are counting-sorted into a dense
// uniform grid whose cells are as wide as the largest possible contact distance, so every
// candidate pair lies in the same or an adjacent cell: O(n) work instead of O(n^2).
//
// The grid covers where the spheres are (their mean plus or minus four standard deviations on
// each axis, at most the bounding box); a sphere outside is counted in the nearest border cell.
// Clamping keeps neighbours neighbours (it never moves two cells further apart), so a stray
// balloon far from the canopy costs a few checks instead of a grid stretched out to reach it.
// Spheres and cells are visited in cell order, so the inner loops read memory sequentially.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "scene_spec.hpp"

namespace lahaut::custom {

class Worker;

struct SpherePair {
  int32_t a;  // a < b
  int32_t b;
};

class SpatialHash {
 public:
  // Every pair i < j with |c_i - c_j| < r_i + r_j + margin, into `out` (cleared first). The order
  // is deterministic (it depends only on the input), not sorted. With a worker, the neighbour
  // walk runs in two slabs of the grid on two threads, the second's pairs appended after the
  // first's: the same pairs in the same order as with one.
  void find_pairs(std::span<const Vec3> centres, std::span<const double> radii, double margin,
                  std::vector<SpherePair>& out, Worker* worker = nullptr);

  // Cells along each axis of the last call's grid (for tests and benchmarks).
  const int* dims() const { return dim_; }
  // The last call's spheres in cell order (cells numbered z fastest, then y, then x): a
  // spatially coherent order.
  const std::vector<uint32_t>& cell_order() const { return sorted_; }

 private:
  int dim_[3] = {0, 0, 0};
  std::vector<uint32_t> cell_;    // per sphere: its cell
  std::vector<uint32_t> start_;   // cell -> first position in cell order (counting sort)
  std::vector<uint32_t> sorted_;  // position in cell order -> sphere index
  std::vector<Vec3> s_centre_;    // the same in cell order
  std::vector<double> s_radius_;
  std::vector<SpherePair> second_;  // the second slab's pairs (two threads)
};

}  // namespace lahaut::custom
