// Uniform-grid neighbour search: points are counting-sorted into cells over their bounding
// box, and a query visits only the cells its radius overlaps. The buffers are kept between
// builds, so stepping a flock allocates nothing once it has reached its size.
#pragma once

#include <algorithm>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace lahaut::anim {

class NeighbourGrid {
 public:
  // Sort the points (and, if given, one vec3 of payload per point, e.g. a velocity, kept in the
  // same order so a query reads both contiguously) into cells of (at least) cell_size. If the box
  // is so large that it would need more than max(32768, 8 n) cells, the cells grow instead (still
  // exact, just slower).
  void build(std::span<const glm::vec3> points, float cell_size,
             std::span<const glm::vec3> payload = {});

  // Calls f(index, squared distance) for every point within radius of q (q itself included
  // when it is one of the points), in cell order.
  template <class F>
  void for_each_within(const glm::vec3& q, float radius, F&& f) const {
    visit(q, radius, [&](uint32_t k, float d2) { f(order_[k], d2); });
  }

  // The same with f(index, squared distance, point, payload) (build must have had a payload).
  template <class F>
  void for_each_within_payload(const glm::vec3& q, float radius, F&& f) const {
    visit(q, radius, [&](uint32_t k, float d2) { f(order_[k], d2, sorted_[k], payload_[k]); });
  }

  // Input indices in cell order: visiting points in this order keeps queries cache-friendly.
  std::span<const uint32_t> order() const { return order_; }

  // The indices of the points within radius of q, in cell order (out is cleared first).
  void query(const glm::vec3& q, float radius, std::vector<uint32_t>& out) const;

  // Mean over the points of how many points share their cell (their own included): a density
  // measure, sum n_c^2 / n.
  double mean_cell_occupancy() const { return occupancy_; }
  float cell_size() const { return cell_; }
  int cell_count() const { return dims_[0] * dims_[1] * dims_[2]; }
  size_t size() const { return sorted_.size(); }

 private:
  // f(sorted position k, squared distance) for every sorted point within radius of q.
  template <class F>
  void visit(const glm::vec3& q, float radius, F&& f) const {
    if (sorted_.empty()) return;
    const float r2 = radius * radius;
    const int x0 = coord(q.x - radius, 0), x1 = coord(q.x + radius, 0);
    const int y0 = coord(q.y - radius, 1), y1 = coord(q.y + radius, 1);
    const int z0 = coord(q.z - radius, 2), z1 = coord(q.z + radius, 2);
    for (int z = z0; z <= z1; ++z) {
      for (int y = y0; y <= y1; ++y) {
        const int row = (z * dims_[1] + y) * dims_[0];
        const uint32_t begin = start_[row + x0], end = start_[row + x1 + 1];
        for (uint32_t k = begin; k < end; ++k) {
          const glm::vec3 d = sorted_[k] - q;
          const float d2 = d.x * d.x + d.y * d.y + d.z * d.z;
          if (d2 <= r2) f(k, d2);
        }
      }
    }
  }

  int coord(float v, int axis) const {
    const float c = (v - origin_[axis]) * inv_cell_;
    if (!(c >= 0.0f)) return 0;  // also catches NaN
    const int hi = dims_[axis] - 1;
    return c >= static_cast<float>(hi) ? hi : static_cast<int>(c);
  }

  glm::vec3 origin_{0.0f};
  float cell_ = 1.0f, inv_cell_ = 1.0f;
  double occupancy_ = 0.0;
  int dims_[3] = {1, 1, 1};
  std::vector<uint32_t> start_;     // cell c holds sorted_[start_[c] .. start_[c + 1])
  std::vector<uint32_t> cell_of_;   // per input point
  std::vector<uint32_t> order_;     // input index of each sorted point
  std::vector<glm::vec3> sorted_;   // the points in cell order, for cache-friendly queries
  std::vector<glm::vec3> payload_;  // their payload, same order (empty without one)
};

// The reference the grid is tested against: every index within radius of q, in input order.
void brute_force_within(std::span<const glm::vec3> points, const glm::vec3& q, float radius,
                        std::vector<uint32_t>& out);

}  // namespace lahaut::anim
