// Mass-spring curtains pinned to their rods, blown by the relative wind.
#include "custom/curtains.hpp"

#include <algorithm>
#include <cmath>

#include "forces.hpp"

namespace lahaut::custom {
namespace {

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace

Vec3 CurtainSet::pin(int c, int col, const Vec3& house_p) const {
  const double t = static_cast<double>(col) / (cols_ - 1) - 0.5;
  return house_p + rod_[c] + Vec3{t * size_[c].x, 0.0, 0.0};
}

void CurtainSet::build(const CurtainSpec& spec, const Vec3& house_p) {
  params_ = spec;
  count_ = std::max(0, spec.count);
  rows_ = std::max(2, spec.rows);
  cols_ = std::max(2, spec.cols);
  rod_.clear();
  size_.clear();
  for (int c = 0; c < count_; ++c) {
    rod_.push_back(spec.rods.empty() ? Vec3{0.0, 2.0, 0.0} : spec.rods[c % spec.rods.size()]);
    size_.push_back(spec.size_of(c));
  }

  const int per = per_curtain();
  x.assign(static_cast<size_t>(count_) * per, Vec3{0.0});
  v.assign(x.size(), Vec3{0.0});
  f_.assign(per, Vec3{0.0});
  for (int c = 0; c < count_; ++c) {
    const double dy = size_[c].y / (rows_ - 1);
    for (int r = 0; r < rows_; ++r)
      for (int k = 0; k < cols_; ++k)
        x[static_cast<size_t>(c) * per + r * cols_ + k] =
            pin(c, k, house_p) - Vec3{0.0, r * dy, 0.0};
  }

  // Rest lengths from the first curtain of each size (curtains of one size share the layout up
  // to a shift, and so the very same rest lengths whichever rod they hang from).
  springs_.clear();
  for (int c = 0; c < count_; ++c) {
    int first = 0;
    while (size_[first] != size_[c]) ++first;
    if (first < c) {
      springs_.push_back(springs_[first]);
      continue;
    }
    std::vector<Spring> list;
    const Vec3* p = x.data() + static_cast<size_t>(c) * per;
    auto link = [&](int r0, int k0, int r1, int k1, uint8_t kind) {
      if (r1 < 0 || r1 >= rows_ || k1 < 0 || k1 >= cols_) return;
      const int i = r0 * cols_ + k0, j = r1 * cols_ + k1;
      const Vec3 d = p[j] - p[i];
      list.push_back({i, j, std::sqrt(dot(d, d)), kind});
    };
    for (int r = 0; r < rows_; ++r)
      for (int k = 0; k < cols_; ++k) {
        link(r, k, r, k + 1, 0);
        link(r, k, r + 1, k, 0);
        link(r, k, r + 1, k + 1, 1);
        link(r, k, r + 1, k - 1, 1);
        link(r, k, r, k + 2, 2);
        link(r, k, r + 2, k, 2);
      }
    springs_.push_back(std::move(list));
  }
}

void CurtainSet::set_params(const CurtainSpec& spec) {
  params_.stiffness = spec.stiffness;
  params_.shear_stiffness = spec.shear_stiffness;
  params_.bend_stiffness = spec.bend_stiffness;
  params_.damping = spec.damping;
  params_.wind_scale = spec.wind_scale;
  params_.gravity = spec.gravity;
  params_.max_substep = spec.max_substep;
}

void CurtainSet::step(double dt, const Vec3& house_p0, const Vec3& house_p1, const Vec3& wind) {
  if (count_ == 0 || dt <= 0.0) return;
  const double max_h = params_.max_substep > 0.0 ? params_.max_substep : dt;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / max_h - 1e-9)));
  const double h = dt / n;
  const Vec3 house_v = (house_p1 - house_p0) / dt;
  for (int s = 1; s <= n; ++s)
    substep(h, house_p0 + (house_p1 - house_p0) * (static_cast<double>(s) / n), house_v, wind);
}

void CurtainSet::substep(double h, const Vec3& house_p, const Vec3& house_v, const Vec3& wind) {
  const double m = params_.particle_mass;
  const double k_of[3] = {params_.stiffness, params_.shear_stiffness, params_.bend_stiffness};
  const Vec3 weight{0.0, -params_.gravity * m, 0.0};
  const Vec3 w = wind - house_v;
  const int per = per_curtain();

  for (int c = 0; c < count_; ++c) {
    const double area = (size_[c].x / (cols_ - 1)) * (size_[c].y / (rows_ - 1));
    Vec3* px = x.data() + static_cast<size_t>(c) * per;
    Vec3* pv = v.data() + static_cast<size_t>(c) * per;
    for (int r = 0; r < rows_; ++r)
      for (int k = 0; k < cols_; ++k) {
        const int i = r * cols_ + k;
        // The normal from the neighbours either side (one-sided at the borders); the wind
        // pressure S (w . n) n does not care which way it points.
        const Vec3 across =
            px[r * cols_ + std::min(k + 1, cols_ - 1)] - px[r * cols_ + std::max(k - 1, 0)];
        const Vec3 down =
            px[std::min(r + 1, rows_ - 1) * cols_ + k] - px[std::max(r - 1, 0) * cols_ + k];
        Vec3 nrm = cross(across, down);
        const double l = std::sqrt(dot(nrm, nrm));
        Vec3 f = weight - params_.damping * pv[i];
        if (l > 1e-12) f += params_.wind_scale * forces::cloth_wind(area, w, nrm / l);
        f_[i] = f;
      }
    for (const Spring& s : springs_[c]) {
      const Vec3 d = px[s.j] - px[s.i];
      const double l = std::sqrt(dot(d, d));
      if (l < 1e-12) continue;
      const Vec3 f = (k_of[s.kind] * (l - s.rest) / l) * d;
      f_[s.i] += f;
      f_[s.j] -= f;
    }
    const double hm = h / m;
    for (int i = cols_; i < per; ++i) {
      pv[i] += hm * f_[i];
      px[i] += h * pv[i];
    }
    // The top row rides the rod.
    for (int k = 0; k < cols_; ++k) {
      px[k] = pin(c, k, house_p);
      pv[k] = house_v;
    }
  }
}

}  // namespace lahaut::custom
