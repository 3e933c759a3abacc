// Broad phase: hashed uniform grid, counting sort, half-shell neighbour walk (see the header).
#include "custom/spatial_hash.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace lahaut::custom {
namespace {

// The 13 neighbour offsets that are lexicographically after (0,0,0), plus (0,0,0) itself: visiting
// only these from each cell sees every pair of adjacent cells exactly once.
constexpr std::array<std::array<int, 3>, 14> kHalfShell = {{{0, 0, 0},
                                                            {1, -1, -1},
                                                            {1, -1, 0},
                                                            {1, -1, 1},
                                                            {1, 0, -1},
                                                            {1, 0, 0},
                                                            {1, 0, 1},
                                                            {1, 1, -1},
                                                            {1, 1, 0},
                                                            {1, 1, 1},
                                                            {0, 1, -1},
                                                            {0, 1, 0},
                                                            {0, 1, 1},
                                                            {0, 0, 1}}};

// Cell coordinates are kept within +-2^20 cells so three of them pack into one 64-bit key; far
// or non-finite coordinates (a diverging state) land in the outermost cells instead of overflowing.
constexpr int32_t kCellLimit = (1 << 20) - 2;

inline int32_t cell_coord(double v, double inv) {
  const double c = std::floor(v * inv);
  if (!(c > -kCellLimit)) return c != c ? 0 : -kCellLimit;
  if (!(c < kCellLimit)) return kCellLimit;
  return static_cast<int32_t>(c);
}

inline uint64_t pack(int32_t x, int32_t y, int32_t z) {
  constexpr int32_t bias = 1 << 20;
  return (static_cast<uint64_t>(x + bias) << 42) | (static_cast<uint64_t>(y + bias) << 21) |
         static_cast<uint64_t>(z + bias);
}

inline uint32_t hash_key(uint64_t k, uint32_t mask) {
  k *= 0x9E3779B97F4A7C15ull;
  return static_cast<uint32_t>(k >> 32) & mask;
}

// Offsets of the half shell in packed-key space (adding them never carries: coordinates stay
// inside the bias range).
constexpr std::array<int64_t, 14> shell_deltas() {
  std::array<int64_t, 14> d{};
  for (size_t i = 0; i < kHalfShell.size(); ++i)
    d[i] = (static_cast<int64_t>(kHalfShell[i][0]) << 42) +
           (static_cast<int64_t>(kHalfShell[i][1]) << 21) + kHalfShell[i][2];
  return d;
}
constexpr std::array<int64_t, 14> kShellDelta = shell_deltas();

}  // namespace

void SpatialHash::find_pairs(std::span<const Vec3> centres, std::span<const double> radii,
                             double margin, std::vector<SpherePair>& out) {
  out.clear();
  const size_t n = centres.size();
  if (n < 2) return;
  double r_max = 0.0;
  for (double r : radii) r_max = std::max(r_max, r);
  // Any pair closer than r_i + r_j + margin lies in the same or an adjacent cell.
  const double cell = std::max(2.0 * r_max + margin, 1e-9);
  const double inv = 1.0 / cell;

  uint32_t table = 16;
  while (table < 2 * n) table <<= 1;
  const uint32_t mask = table - 1;

  key_.resize(n);
  bucket_.resize(n);
  sorted_.resize(n);
  start_.assign(table + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    key_[i] = pack(cell_coord(centres[i].x, inv), cell_coord(centres[i].y, inv),
                   cell_coord(centres[i].z, inv));
    bucket_[i] = hash_key(key_[i], mask);
    ++start_[bucket_[i] + 1];
  }
  for (uint32_t b = 0; b < table; ++b) start_[b + 1] += start_[b];
  // Counting sort, filling in increasing sphere order: stable, hence deterministic. start_[b]
  // serves as the write cursor of bucket b and is shifted back to the bucket starts afterwards.
  for (size_t i = 0; i < n; ++i) sorted_[start_[bucket_[i]]++] = static_cast<uint32_t>(i);
  for (uint32_t b = table; b > 0; --b) start_[b] = start_[b - 1];
  start_[0] = 0;

  s_key_.resize(n);
  s_centre_.resize(n);
  s_radius_.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const uint32_t i = sorted_[k];
    s_key_[k] = key_[i];
    s_centre_[k] = centres[i];
    s_radius_[k] = radii[i] + margin;  // the margin is added once per pair, on the first sphere
  }

  // Buckets of the neighbour cells, looked up once per run of spheres in the same cell.
  std::array<uint32_t, 14> lo{}, hi{};
  uint64_t current = ~0ull;
  for (size_t k = 0; k < n; ++k) {
    const uint64_t key = s_key_[k];
    if (key != current) {
      current = key;
      for (size_t o = 0; o < kShellDelta.size(); ++o) {
        const uint32_t b = hash_key(key + kShellDelta[o], mask);
        lo[o] = start_[b];
        hi[o] = start_[b + 1];
      }
    }
    const Vec3 pk = s_centre_[k];
    const double rk = s_radius_[k];
    const uint32_t ik = sorted_[k];
    for (size_t o = 0; o < kShellDelta.size(); ++o) {
      const uint64_t want = key + kShellDelta[o];
      // Same cell: only the spheres after this one, so each pair is seen once.
      for (uint32_t m = o == 0 ? static_cast<uint32_t>(k) + 1 : lo[o]; m < hi[o]; ++m) {
        if (s_key_[m] != want) continue;  // another cell sharing the bucket
        const Vec3 d = s_centre_[m] - pk;
        const double reach = rk + s_radius_[m] - margin;
        if (d.x * d.x + d.y * d.y + d.z * d.z < reach * reach) {
          const uint32_t im = sorted_[m];
          out.push_back(ik < im ? SpherePair{static_cast<int32_t>(ik), static_cast<int32_t>(im)}
                                : SpherePair{static_cast<int32_t>(im), static_cast<int32_t>(ik)});
        }
      }
    }
  }
}

}  // namespace lahaut::custom
