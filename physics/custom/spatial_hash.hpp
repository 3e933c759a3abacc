// SpatialHash: the broad phase of balloon contacts. Spheres are counting-sorted into a hashed
// uniform grid whose cells are as wide as the largest possible contact distance, so every
// candidate pair lies in the same or an adjacent cell: O(n) work instead of O(n^2).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "scene_spec.hpp"

namespace lahaut::custom {

struct SpherePair {
  int32_t a;  // a < b
  int32_t b;
};

class SpatialHash {
 public:
  // Every pair i < j with |c_i - c_j| < r_i + r_j + margin, into `out` (cleared first). The order
  // is deterministic (it depends only on the input), not sorted.
  void find_pairs(std::span<const Vec3> centres, std::span<const double> radii, double margin,
                  std::vector<SpherePair>& out);

 private:
  // Per sphere, then the same in bucket order (sorted_ maps back to the input index), so the
  // inner loops read memory sequentially.
  std::vector<uint64_t> key_;     // packed cell coordinates
  std::vector<uint32_t> bucket_;  // hash bucket
  std::vector<uint32_t> start_;   // bucket -> first position in bucket order (counting sort)
  std::vector<uint32_t> sorted_;  // position in bucket order -> sphere index
  std::vector<uint64_t> s_key_;
  std::vector<Vec3> s_centre_;
  std::vector<double> s_radius_;
};

}  // namespace lahaut::custom
