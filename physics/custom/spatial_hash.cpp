// Broad phase: dense clamped grid, counting sort, half-shell neighbour walk (see the header).
#include "custom/spatial_hash.hpp"

#include "custom/worker.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace lahaut::custom {
namespace {

// Cells along an axis, at most: far more than any canopy needs, few enough to keep the grid small.
constexpr int kMaxDim = 1024;

}  // namespace

void SpatialHash::find_pairs(std::span<const Vec3> centres, std::span<const double> radii,
                             double margin, std::vector<SpherePair>& out, Worker* worker) {
  out.clear();
  const size_t n = centres.size();
  if (n < 2) return;
  double r_max = 0.0;
  for (double r : radii) r_max = std::max(r_max, r);
  // Any pair closer than r_i + r_j + margin lies in the same or an adjacent cell.
  double cell = std::max(2.0 * r_max + margin, 1e-9);

  // Where the grid goes: mean +- 4 standard deviations, within the bounding box; non-finite
  // coordinates (a diverging state) are left out of it and clamped like any stray.
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    double s = 0.0, s2 = 0.0, mn = 1e300, mx = -1e300;
    size_t k = 0;
    for (const Vec3& c : centres)
      if (std::isfinite(c[a])) s += c[a], s2 += c[a] * c[a], mn = std::min(mn, c[a]), mx = std::max(mx, c[a]), ++k;
    if (k == 0) {
      lo[a] = hi[a] = 0.0;
      continue;
    }
    const double mean = s / k, sd = std::sqrt(std::max(0.0, s2 / k - mean * mean));
    lo[a] = std::max(mn, mean - 4.0 * sd);
    hi[a] = std::min(mx, mean + 4.0 * sd);
  }
  // At most a few cells per sphere: a wide grid gets coarser cells (still correct, more checks).
  const double max_cells = 4.0 * static_cast<double>(n) + 4096.0;
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) cells *= std::floor((hi[a] - lo[a]) / cell) + 1.0;
    if (cells <= max_cells && (hi[0] - lo[0]) / cell < kMaxDim && (hi[1] - lo[1]) / cell < kMaxDim &&
        (hi[2] - lo[2]) / cell < kMaxDim)
      break;
    cell *= 1.25;
  }
  const double inv = 1.0 / cell;
  for (int a = 0; a < 3; ++a) dim_[a] = static_cast<int>((hi[a] - lo[a]) * inv) + 1;
  const uint32_t ny = dim_[1], nz = dim_[2];
  const uint32_t n_cells = static_cast<uint32_t>(dim_[0]) * ny * nz;
  auto coord = [&](double v, int a) {
    const double c = std::floor((v - lo[a]) * inv);
    if (!(c > 0.0)) return 0;  // below, or NaN
    return c < dim_[a] - 1 ? static_cast<int>(c) : dim_[a] - 1;
  };

  cell_.resize(n);
  if (start_.capacity() < n_cells + 1) start_.reserve(n_cells + 1 + n_cells / 4);  // headroom
  start_.assign(n_cells + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const Vec3& c = centres[i];
    cell_[i] = (static_cast<uint32_t>(coord(c.x, 0)) * ny + coord(c.y, 1)) * nz + coord(c.z, 2);
    ++start_[cell_[i] + 1];
  }
  for (uint32_t b = 0; b < n_cells; ++b) start_[b + 1] += start_[b];
  // Counting sort, filling in increasing sphere order: stable, hence deterministic. start_[b]
  // serves as the write cursor of cell b and is shifted back to the cell starts afterwards.
  sorted_.resize(n);
  for (size_t i = 0; i < n; ++i) sorted_[start_[cell_[i]]++] = static_cast<uint32_t>(i);
  for (uint32_t b = n_cells; b > 0; --b) start_[b] = start_[b - 1];
  start_[0] = 0;

  s_centre_.resize(n);
  s_radius_.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const uint32_t i = sorted_[k];
    s_centre_[k] = centres[i];
    s_radius_[k] = radii[i] + margin;  // the margin is added once per pair, on the first sphere
  }

  // Cells are numbered z fastest, so the three cells z-1, z, z+1 of a row are one range in cell
  // order: the half shell is five ranges, (x, y, z+1) and the rest of the own cell first.
  const uint32_t nx = dim_[0];
  auto first = [&](uint32_t x, uint32_t y, uint32_t z) { return start_[(x * ny + y) * nz + z]; };
  // The pairs of the cells in slabs [x_lo, x_hi) into `pairs` (they read slab x_hi too).
  auto walk = [&](uint32_t x_lo, uint32_t x_hi, std::vector<SpherePair>& pairs) {
    auto emit = [&](uint32_t k, uint32_t m) {
      const uint32_t ik = sorted_[k], im = sorted_[m];
      pairs.push_back(ik < im ? SpherePair{static_cast<int32_t>(ik), static_cast<int32_t>(im)}
                              : SpherePair{static_cast<int32_t>(im), static_cast<int32_t>(ik)});
    };
    for (uint32_t x = x_lo; x < x_hi; ++x)
      for (uint32_t y = 0; y < ny; ++y)
        for (uint32_t z = 0; z < nz; ++z) {
          const uint32_t c = (x * ny + y) * nz + z;
          const uint32_t b0 = start_[c], b1 = start_[c + 1];
          if (b0 == b1) continue;
          const uint32_t z0 = z > 0 ? z - 1 : 0, z2 = std::min(z + 2, nz);  // [z0, z2): z-1 .. z+1
          std::array<uint32_t, 5> lo_k{}, hi_k{};
          int nb = 0;
          auto row = [&](uint32_t xx, uint32_t yy) {
            const uint32_t l = first(xx, yy, z0), h = z2 < nz ? first(xx, yy, z2) : start_[(xx * ny + yy) * nz + nz];
            if (l < h) lo_k[nb] = l, hi_k[nb] = h, ++nb;
          };
          if (y + 1 < ny) row(x, y + 1);
          if (x + 1 < nx)
            for (uint32_t yy = y > 0 ? y - 1 : 0; yy <= y + 1 && yy < ny; ++yy) row(x + 1, yy);
          const uint32_t own_end = z + 2 <= nz ? start_[c + 2 <= n_cells ? c + 2 : n_cells] : b1;
          // (x, y, z+1) follows the own cell in cell order, unless z is the row's last cell.
          const uint32_t tail = z + 1 < nz ? own_end : b1;
          for (uint32_t k = b0; k < b1; ++k) {
            const Vec3 pk = s_centre_[k];
            const double rk = s_radius_[k] - margin;
            // The own cell after this sphere (each pair once), then the next cell of the row.
            for (uint32_t m = k + 1; m < tail; ++m) {
              const Vec3 d = s_centre_[m] - pk;
              const double reach = rk + s_radius_[m];
              if (d.x * d.x + d.y * d.y + d.z * d.z < reach * reach) emit(k, m);
            }
            for (int j = 0; j < nb; ++j)
              for (uint32_t m = lo_k[j]; m < hi_k[j]; ++m) {
                const Vec3 d = s_centre_[m] - pk;
                const double reach = rk + s_radius_[m];
                if (d.x * d.x + d.y * d.y + d.z * d.z < reach * reach) emit(k, m);
              }
          }
        }
  };
  if (!worker || worker->threads() < 2 || nx < 2) {
    walk(0, nx, out);
    return;
  }
  // Two slabs of about as many spheres each.
  uint32_t split = 1;
  while (split + 1 < nx && first(split, 0, 0) < n / 2) ++split;
  second_.clear();
  worker->both([&] { walk(0, split, out); }, [&] { walk(split, nx, second_); });
  out.insert(out.end(), second_.begin(), second_.end());
}

}  // namespace lahaut::custom
