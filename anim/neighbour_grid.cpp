#include "anim/neighbour_grid.hpp"

#include <cmath>
#include <glm/common.hpp>

namespace lahaut::anim {

void NeighbourGrid::build(std::span<const glm::vec3> points, float cell_size,
                          std::span<const glm::vec3> payload) {
  const size_t n = points.size();
  const bool with_payload = payload.size() == n && n > 0;
  payload_.resize(with_payload ? n : 0);
  sorted_.resize(n);
  order_.resize(n);
  cell_of_.resize(n);
  if (n == 0) {
    dims_[0] = dims_[1] = dims_[2] = 1;
    start_.assign(2, 0);
    occupancy_ = 0.0;
    return;
  }
  glm::vec3 lo = points[0], hi = points[0];
  for (const glm::vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 extent = hi - lo;
  cell_ = std::max(cell_size, 1e-4f);
  const double max_cells = std::max<double>(32768.0, 8.0 * static_cast<double>(n));
  for (int tries = 0; tries < 64; ++tries) {
    double d[3], total = 1.0;
    for (int a = 0; a < 3; ++a) {
      d[a] = static_cast<double>(extent[a]) / cell_;
      if (!(d[a] < 1e7)) d[a] = 1e7;  // huge or NaN extents: the cells grow below
      d[a] = std::floor(d[a]) + 1.0;
      total *= d[a];
    }
    if (total <= max_cells) {
      for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(d[a]);
      break;
    }
    if (tries == 63) {  // only non-finite points get here: one cell holds them all
      dims_[0] = dims_[1] = dims_[2] = 1;
      break;
    }
    cell_ *= static_cast<float>(std::max(1.01, std::cbrt(total / max_cells)));
  }
  origin_ = lo;
  inv_cell_ = 1.0f / cell_;

  const int cells = dims_[0] * dims_[1] * dims_[2];
  start_.assign(static_cast<size_t>(cells) + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3& p = points[i];
    const uint32_t c = static_cast<uint32_t>((coord(p.z, 2) * dims_[1] + coord(p.y, 1)) * dims_[0] +
                                             coord(p.x, 0));
    cell_of_[i] = c;
    ++start_[c + 1];
  }
  double squares = 0.0;
  for (int c = 0; c < cells; ++c) {
    squares += static_cast<double>(start_[c + 1]) * start_[c + 1];
    start_[c + 1] += start_[c];
  }
  occupancy_ = squares / static_cast<double>(n);
  // Scatter with a running cursor per cell; start_[c] is restored afterwards.
  for (size_t i = 0; i < n; ++i) {
    const uint32_t k = start_[cell_of_[i]]++;
    order_[k] = static_cast<uint32_t>(i);
    sorted_[k] = points[i];
    if (with_payload) payload_[k] = payload[i];
  }
  for (int c = cells; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

void NeighbourGrid::query(const glm::vec3& q, float radius, std::vector<uint32_t>& out) const {
  out.clear();
  for_each_within(q, radius, [&](uint32_t j, float) { out.push_back(j); });
}

void brute_force_within(std::span<const glm::vec3> points, const glm::vec3& q, float radius,
                        std::vector<uint32_t>& out) {
  out.clear();
  const float r2 = radius * radius;
  for (size_t i = 0; i < points.size(); ++i) {
    const glm::vec3 d = points[i] - q;
    if (d.x * d.x + d.y * d.y + d.z * d.z <= r2) out.push_back(static_cast<uint32_t>(i));
  }
}

}  // namespace lahaut::anim
