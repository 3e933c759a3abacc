#include "canopy_layout.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "scene_error.hpp"
#include "sphere_grid.hpp"

namespace lahaut {

using layout::box_gap;
using layout::dot;

namespace {
// Spacing of the candidate spots, in radii of the largest balloon: finer than the factory's 0.6,
// so that the top-down packing is nearly as dense as the canopy presses itself in flight (with a
// coarser one the canopy settles upward and drains the shape's bottom). 0.2 rather than 0.3: the
// shaper no longer shakes the canopy (canopy_shaper.hpp), and a calm canopy laid out at 0.3 pressed
// itself denser and drained the tests' ellipsoid's lower flank (outline 11.4% off after 20 s at
// hold 1000, against 7.5% at 0.2; it holds 411 balloons instead of 392).
constexpr double kShapeLatticeStep = 0.2;
}  // namespace

CanopyPacking pack_canopy(const SceneSpec& spec, const CanopyShape& shape, const std::vector<BalloonInit>& balloons,
                          int most) {
  CanopyPacking out;
  if (balloons.empty()) return out;
  double r = 0.0, reach_below = 0.0;
  for (const BalloonInit& b : balloons)
    r = std::max(r, b.radius), reach_below = std::max(reach_below, b.offset + b.small_radius);
  // canopy.size_by_height: a balloon takes the scale of its spot's height in the shape's bounds.
  const bool by_height = spec.canopy.size_by_height > 0.0;
  const double grow = height_scale_max(spec);
  r *= grow, reach_below *= grow;
  const Vec3 house = spec.house.position;
  // The factory's kind of lattice (hexagonal layers stacked ABC) and its 2% clearance.
  const double a = kShapeLatticeStep * r;
  const double dy = a * std::sqrt(2.0 / 3.0), row = a * std::sqrt(3.0) * 0.5;
  const double clearance = 0.02 * r;
  const Vec3 lo = shape.lo(), hi = shape.hi();
  const Vec3 mid = 0.5 * (lo + hi);
  const Vec3 pad{2.0 * r + reach_below};
  layout::SphereGrid grid(house + lo - pad, house + hi + pad, 2.0 * r + clearance);
  struct Spot {
    double x, z, d2;
  };
  std::vector<Spot> layer;
  const int cols = static_cast<int>((hi.x - lo.x) / a) / 2 + 2, rows = static_cast<int>((hi.z - lo.z) / row) / 2 + 2;
  const size_t n = balloons.size();
  for (int k = 0; most < 0 || static_cast<int>(out.spots.size()) < most; ++k) {
    const double y = hi.y - k * dy;
    if (y < lo.y) break;
    const double sx = (k % 3) * a * 0.5, sz = (k % 3) * row / 1.5;
    layer.clear();
    for (int j = -rows; j <= rows; ++j)
      for (int i = -cols; i <= cols; ++i) {
        const double x = mid.x + i * a + (j & 1) * 0.5 * a + sx, z = mid.z + j * row + sz;
        // In the shape's core, where the shaper leaves a balloon alone: one laid out nearer the
        // surface would be pulled in at the first step and press on its neighbours (at the film's
        // scale and hold 1000, overlaps of 10% of a radius at once).
        const Vec3 p{x, y, z};
        if (!shape.contains(p) || !shape.voxel_inside(p)) continue;
        layer.push_back({x, z, (x - mid.x) * (x - mid.x) + (z - mid.z) * (z - mid.z)});
      }
    // Nearest the shape's axis first: each layer fills evenly, not from one side.
    std::stable_sort(layer.begin(), layer.end(), [](const Spot& p, const Spot& q) { return p.d2 < q.d2; });
    for (const Spot& s : layer) {
      if (most >= 0 && static_cast<int>(out.spots.size()) >= most) break;
      BalloonInit b = balloons[out.spots.size() % n];
      const double m = by_height ? height_scale(spec, (y - lo.y) / (hi.y - lo.y)) : 1.0;
      if (by_height) scale_balloon(b, m);
      const Vec3 p = house + Vec3{s.x, y, s.z};
      const Vec3 d = p - (house + b.anchor);
      const double l = std::sqrt(dot(d, d));
      if (l - b.offset - b.small_radius < b.radius) continue;  // too near the anchor for a string
      const Vec3 q = p - d * (b.offset / l);
      if (grid.hits(p, b.radius, clearance) || grid.hits(q, b.small_radius, clearance)) continue;
      if (box_gap(p, b.radius, house, spec.house.size) < clearance ||
          box_gap(q, b.small_radius, house, spec.house.size) < clearance)
        continue;
      if (q.y - b.small_radius < spec.ground.height + clearance) continue;
      grid.add(p, b.radius);
      grid.add(q, b.small_radius);
      out.spots.push_back(p);
      out.scales.push_back(m);
    }
  }
  return out;
}

void lay_out_in_shape(const SceneSpec& spec, const CanopyShape& shape, std::vector<BalloonInit>& out) {
  if (out.empty()) return;
  const CanopyPacking packing = pack_canopy(spec, shape, out);
  const size_t n = out.size(), m = packing.spots.size();
  if (m < n)
    throw SceneError("canopy.shape " + spec.canopy.shape + " holds about " + std::to_string(m) +
                     " balloons, the scene has " + std::to_string(n) + " (make canopy.size larger or " +
                     "balloons.count smaller)");
  for (size_t k = 0; k < n; ++k) {
    BalloonInit& b = out[k];
    if (spec.canopy.size_by_height > 0.0) scale_balloon(b, packing.scales[k]);
    b.position = packing.spots[k];
    b.velocity = Vec3{0.0};
    const Vec3 d = b.position - (spec.house.position + b.anchor);
    b.string_length = std::sqrt(dot(d, d)) - b.offset - b.small_radius;
  }
}

}  // namespace lahaut
