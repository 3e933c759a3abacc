// String capsules against balloon spheres: the grid, the measure and the push.
#include "string_capsules.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace lahaut::string_capsules {
namespace {

// The point of segment [a, b] closest to c, as its parameter in [0, 1].
inline double closest_t(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 d = b - a;
  const double l2 = glm::dot(d, d);
  if (l2 <= 0.0) return 0.0;
  return std::clamp(glm::dot(c - a, d) / l2, 0.0, 1.0);
}

}  // namespace

Collide collide_of(const StringSpec& spec) {
  if (spec.collide == "balloons") return Collide::kBalloons;
  if (spec.collide == "all") return Collide::kAll;
  return Collide::kNone;
}

void SphereIndex::build(std::span<const Sphere> spheres, double string_radius) {
  spheres_.clear();
  start_.clear();
  if (spheres.empty()) return;
  Vec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
  double r_max = 0.0;
  for (const Sphere& s : spheres) {
    lo = glm::min(lo, s.c), hi = glm::max(hi, s.c);
    r_max = std::max(r_max, s.r);
  }
  // A world gone non-finite (diverging: the backends' watch says so) has nothing to index, and
  // its bounds would size the grid from a NaN.
  if (!std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z + r_max)) return;
  pad_ = r_max + string_radius;
  // Cells twice the reach wide and segments cut into pieces no longer: a piece's box grown by
  // the reach spans 2 to 3 cells an axis. (Cells as wide as the reach test fewer spheres but
  // visit 4 times the cells: on `film` that was 1.5 times slower.)
  cell_ = std::max(2.0 * pad_, 1e-6);
  inv_cell_ = 1.0 / cell_;
  lo_ = lo;
  // A stray sphere far from the rest would stretch the dense grid: cap each axis at 128 cells
  // (coarser cells, the same answers).
  for (int k = 0; k < 3; ++k) {
    const double cells = (hi[k] - lo[k]) * inv_cell_;
    if (cells > 127.0) cell_ = std::max(cell_, (hi[k] - lo[k]) / 127.0);
  }
  inv_cell_ = 1.0 / cell_;
  for (int k = 0; k < 3; ++k) dim_[k] = static_cast<int>((hi[k] - lo[k]) * inv_cell_) + 1;
  const size_t cells = static_cast<size_t>(dim_[0]) * dim_[1] * dim_[2];
  std::vector<uint32_t>& cell_of = cell_of_;  // scratch kept: a step allocates nothing
  cell_of.resize(spheres.size());
  start_.assign(cells + 1, 0);
  for (size_t i = 0; i < spheres.size(); ++i) {
    size_t c = 0;
    for (int k = 0; k < 3; ++k)
      c = c * dim_[k] + std::min(dim_[k] - 1, static_cast<int>((spheres[i].c[k] - lo_[k]) * inv_cell_));
    cell_of[i] = static_cast<uint32_t>(c);
    ++start_[c + 1];
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  spheres_.resize(spheres.size());
  std::vector<uint32_t>& fill = fill_;
  fill.assign(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < spheres.size(); ++i) spheres_[fill[cell_of[i]]++] = spheres[i];
}

double polyline_penetration(const SphereIndex& index, const Vec3* x, int n, int32_t owner, double r) {
  double deepest = 0.0;
  const std::vector<Sphere>& sp = index.spheres();
  for (int k = 0; k + 1 < n; ++k) {
    const Vec3 a = x[k], b = x[k + 1];
    index.near_segment(a, b, [&](int i) {
      const Sphere& s = sp[i];
      if (s.owner == owner) return;
      const Vec3 d = s.c - (a + closest_t(a, b, s.c) * (b - a));
      const double reach = s.r + r;
      const double d2 = glm::dot(d, d);
      if (d2 >= reach * reach) return;
      deepest = std::max(deepest, reach - std::sqrt(d2));
    });
  }
  return r > 0.0 ? deepest / r : 0.0;
}

PushResult push_polyline(const SphereIndex& index, Vec3* x, Vec3* v, const double* inv_mass, int n,
                         int32_t owner, double r, int sweeps, double particle_mass,
                         std::span<Vec3> reaction) {
  PushResult out;
  if (index.empty()) return out;
  const std::vector<Sphere>& sp = index.spheres();
  // The sphere each particle last leaned on (-1: none) and the normal it was pushed along, for
  // the velocity pass.
  constexpr int kMaxParticles = 256;
  int lean[kMaxParticles];
  Vec3 normal[kMaxParticles];
  const int m = std::min(n, kMaxParticles);
  for (int k = 0; k < m; ++k) lean[k] = -1;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    bool moved = false;
    for (int k = 0; k + 1 < m; ++k) {
      const double wa = inv_mass[k], wb = inv_mass[k + 1];
      if (wa <= 0.0 && wb <= 0.0) continue;
      index.near_segment(x[k], x[k + 1], [&](int i) {
        const Sphere& s = sp[i];
        if (s.owner == owner) return;
        const Vec3 a = x[k], b = x[k + 1];
        const double t = closest_t(a, b, s.c);
        const Vec3 d = (a + t * (b - a)) - s.c;
        const double reach = s.r + r;
        const double d2 = glm::dot(d, d);
        if (d2 >= reach * reach) return;
        const double dist = std::sqrt(d2);
        // Along the offset from the centre; a segment through the very centre goes up.
        const Vec3 nrm = dist > 1e-12 ? d / dist : Vec3{0.0, 1.0, 0.0};
        const double depth = reach - dist;
        // The closest point moves by depth: particle j by its barycentric share of it.
        const double ca = (1.0 - t) * wa, cb = t * wb;
        const double denom = (1.0 - t) * ca + t * cb;
        if (denom <= 0.0) return;
        // Near a pinned end the lever is long (the free particle moves depth / t): no particle
        // moves further than the depth itself in one go; the next sweeps and steps finish it.
        const double lambda = std::min(depth / denom, depth / std::max(ca, cb));
        x[k] += (lambda * ca) * nrm;
        x[k + 1] += (lambda * cb) * nrm;
        if (ca > 0.0) lean[k] = i, normal[k] = nrm;
        if (cb > 0.0) lean[k + 1] = i, normal[k + 1] = nrm;
        ++out.contacts;
        moved = true;
      });
    }
    if (!moved) break;
  }
  for (int k = 0; k < m; ++k) {
    if (lean[k] < 0) continue;
    const Sphere& s = sp[lean[k]];
    const double vn = glm::dot(v[k] - s.v, normal[k]);
    if (vn >= 0.0) continue;
    v[k] -= vn * normal[k];
    if (!reaction.empty() && s.owner >= 0 && static_cast<size_t>(s.owner) < reaction.size())
      reaction[s.owner] += (particle_mass * vn) * normal[k];
  }
  return out;
}

int push_out_of_box(Vec3* x, Vec3* v, const double* inv_mass, int n, const Vec3& base, const Vec3& size,
                    const Vec3& house_v, double r) {
  const Vec3 lo{base.x - 0.5 * size.x - r, base.y - r, base.z - 0.5 * size.z - r};
  const Vec3 hi{base.x + 0.5 * size.x + r, base.y + size.y + r, base.z + 0.5 * size.z + r};
  int moved = 0;
  for (int k = 0; k < n; ++k) {
    if (inv_mass[k] <= 0.0) continue;
    Vec3& p = x[k];
    if (p.x <= lo.x || p.x >= hi.x || p.y <= lo.y || p.y >= hi.y || p.z <= lo.z || p.z >= hi.z) continue;
    // The nearest face.
    int axis = 0;
    double best = std::numeric_limits<double>::infinity(), to = 0.0, sign = 0.0;
    for (int a = 0; a < 3; ++a) {
      if (p[a] - lo[a] < best) best = p[a] - lo[a], axis = a, to = lo[a], sign = -1.0;
      if (hi[a] - p[a] < best) best = hi[a] - p[a], axis = a, to = hi[a], sign = 1.0;
    }
    p[axis] = to;
    const double vn = (v[k][axis] - house_v[axis]) * sign;
    if (vn < 0.0) v[k][axis] -= vn * sign;
    ++moved;
  }
  return moved;
}

int push_polylines_apart(Vec3* xa, const double* wa, int na, Vec3* xb, const double* wb, int nb,
                         double r) {
  int contacts = 0;
  const double reach = 2.0 * r;
  for (int i = 0; i + 1 < na; ++i)
    for (int j = 0; j + 1 < nb; ++j) {
      // Closest points of segments [p0, p1] and [q0, q1] (clamped, the usual two-step form).
      const Vec3 p0 = xa[i], p1 = xa[i + 1], q0 = xb[j], q1 = xb[j + 1];
      // Boxes first: most pairs of segments of two overlapping strings are far apart.
      const Vec3 pl = glm::min(p0, p1) - reach, ph = glm::max(p0, p1) + reach;
      const Vec3 ql = glm::min(q0, q1), qh = glm::max(q0, q1);
      if (ph.x < ql.x || qh.x < pl.x || ph.y < ql.y || qh.y < pl.y || ph.z < ql.z || qh.z < pl.z) continue;
      const Vec3 d1 = p1 - p0, d2 = q1 - q0, w = p0 - q0;
      const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, w);
      double s = 0.0, t = 0.0;
      if (a <= 1e-18 && e <= 1e-18) {
      } else if (a <= 1e-18) {
        t = std::clamp(f / e, 0.0, 1.0);
      } else {
        const double c = glm::dot(d1, w);
        if (e <= 1e-18) {
          s = std::clamp(-c / a, 0.0, 1.0);
        } else {
          const double b = glm::dot(d1, d2), den = a * e - b * b;
          s = den > 1e-18 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
          t = (b * s + f) / e;
          if (t < 0.0) t = 0.0, s = std::clamp(-c / a, 0.0, 1.0);
          else if (t > 1.0) t = 1.0, s = std::clamp((b - c) / a, 0.0, 1.0);
        }
      }
      const Vec3 cp = p0 + s * d1, cq = q0 + t * d2, d = cp - cq;
      const double dd = glm::dot(d, d);
      if (dd >= reach * reach || dd <= 1e-24) continue;  // exactly crossing: no direction to push
      const double dist = std::sqrt(dd);
      const Vec3 nrm = d / dist;
      const double c0 = (1.0 - s) * wa[i], c1 = s * wa[i + 1], c2 = (1.0 - t) * wb[j], c3 = t * wb[j + 1];
      const double denom = (1.0 - s) * c0 + s * c1 + (1.0 - t) * c2 + t * c3;
      if (denom <= 0.0) continue;
      const double lambda = std::min((reach - dist) / denom, (reach - dist) / std::max({c0, c1, c2, c3}));
      xa[i] += (lambda * c0) * nrm, xa[i + 1] += (lambda * c1) * nrm;
      xb[j] -= (lambda * c2) * nrm, xb[j + 1] -= (lambda * c3) * nrm;
      ++contacts;
    }
  return contacts;
}

}  // namespace lahaut::string_capsules
