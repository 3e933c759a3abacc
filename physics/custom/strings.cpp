// Backward-Euler strings with a pre-factored tridiagonal solve, sleeping and waking.
#include "custom/strings.hpp"

#include <algorithm>
#include <cmath>

namespace lahaut::custom {
namespace {

inline double norm2(const Vec3& a) { return a.x * a.x + a.y * a.y + a.z * a.z; }

}  // namespace

void StringSet::reset(const StringSpec& spec, int capacity) {
  figures_fresh_ = false;
  n_ = std::max(2, spec.particles);
  capacity_ = capacity;
  params_ = spec;
  factored_h_ = -1.0;
  const size_t np = static_cast<size_t>(capacity) * n_;
  x.clear(), x.reserve(np);
  v.clear(), v.reserve(np);
  for (auto* a : {&awake, &free_end}) a->clear(), a->reserve(capacity);
  awake_time.clear(), awake_time.reserve(capacity);
  sleep_rel.clear(), sleep_rel.reserve(capacity);
  rhs_.assign(static_cast<size_t>(n_) * kBatch, Vec3{0.0});
  rhs2_.assign(static_cast<size_t>(n_) * kBatch, Vec3{0.0});
  batch_.clear(), batch_.reserve(capacity);
}

void StringSet::set_params(const StringSpec& spec) {
  params_.stiffness = spec.stiffness;
  params_.damping = spec.damping;
  params_.particle_mass = spec.particle_mass;
  params_.sleep_speed = spec.sleep_speed;
  params_.sleep_age = spec.sleep_age;
  factored_h_ = -1.0;
}

void StringSet::add(const Vec3& anchor, const Vec3& knot, const Vec3& anchor_v,
                    const Vec3& knot_v) {
  figures_fresh_ = false;
  x.resize(x.size() + n_);
  v.resize(v.size() + n_);
  awake.push_back(1);
  free_end.push_back(0);
  awake_time.push_back(0.0);
  sleep_rel.push_back(Vec3{0.0});
  expand(size() - 1, anchor, anchor_v, knot, knot_v);
}

void StringSet::expand(int s, const Vec3& anchor, const Vec3& anchor_v, const Vec3& knot,
                       const Vec3& knot_v) {
  Vec3* px = points(s);
  Vec3* pv = v.data() + static_cast<size_t>(s) * n_;
  for (int k = 0; k < n_; ++k) {
    const double t = static_cast<double>(k) / (n_ - 1);
    px[k] = anchor + t * (knot - anchor);
    pv[k] = anchor_v;  // the interior moved with the anchor while asleep
  }
  pv[n_ - 1] = knot_v;
  awake[s] = 1;
  awake_time[s] = 0.0;
}

void StringSet::release(int s, const Vec3& anchor, const Vec3& anchor_v, const Vec3& knot,
                        const Vec3& knot_v) {
  figures_fresh_ = false;
  if (!awake[s]) expand(s, anchor, anchor_v, knot, knot_v);
  free_end[s] = 1;
  // A held string is stretched most near the knot (it carries the string below): spaced evenly
  // along the same curve, with their speeds, its particles give the hanging chain segments no
  // longer than its own (step_hanging), and cutting it moves nothing at once.
  Vec3* px = points(s);
  Vec3* pv = v.data() + static_cast<size_t>(s) * n_;
  std::vector<double>& arc = arc_;
  arc.assign(n_, 0.0);
  for (int i = 1; i < n_; ++i) arc[i] = arc[i - 1] + std::sqrt(norm2(px[i] - px[i - 1]));
  if (arc[n_ - 1] <= 0.0) return;
  std::vector<Vec3>& x = resample_x_;
  std::vector<Vec3>& u = resample_v_;
  x.assign(px, px + n_);
  u.assign(pv, pv + n_);
  for (int i = 1, j = 0; i + 1 < n_; ++i) {
    const double want = arc[n_ - 1] * i / (n_ - 1);
    while (j + 2 < n_ && arc[j + 1] < want) ++j;
    const double span = arc[j + 1] - arc[j];
    const double t = span > 0.0 ? (want - arc[j]) / span : 0.0;
    px[i] = x[j] + t * (x[j + 1] - x[j]);
    pv[i] = u[j] + t * (u[j + 1] - u[j]);
  }
}

void StringSet::compact(const std::vector<uint8_t>& keep) {
  figures_fresh_ = false;
  size_t w = 0;
  for (size_t r = 0; r < keep.size(); ++r) {
    if (!keep[r]) continue;
    if (w != r) {
      std::copy_n(x.begin() + r * n_, n_, x.begin() + w * n_);
      std::copy_n(v.begin() + r * n_, n_, v.begin() + w * n_);
      awake[w] = awake[r];
      free_end[w] = free_end[r];
      awake_time[w] = awake_time[r];
      sleep_rel[w] = sleep_rel[r];
    }
    ++w;
  }
  x.resize(w * n_), v.resize(w * n_);
  awake.resize(w), free_end.resize(w), awake_time.resize(w), sleep_rel.resize(w);
}

void StringSet::wake(int s, const Vec3& anchor_v, const Vec3& knot_v) {
  figures_fresh_ = false;
  const Vec3* px = points(s);
  expand(s, px[0], anchor_v, px[n_ - 1], knot_v);
}

int StringSet::awake_count() const {
  int n = 0;
  for (uint8_t a : awake) n += a;
  return n;
}

void StringSet::refactor(double h) {
  // Row i of backward Euler with zero-rest-length springs and damping -c m v:
  //   (m/h^2 + m c/h + 2K) x'_i - K x'_{i-1} - K x'_{i+1} = m (x_i + h v_i)/h^2 + m c x_i/h + m g
  const double m = params_.particle_mass, c = params_.damping, k = params_.stiffness;
  const double base = m / (h * h) + m * c / h;
  pinned_.factor(n_ - 2, base + 2.0 * k, base + 2.0 * k, -k);
  factored_h_ = h;
}

void StringSet::step(double h, const Vec3& gravity, const HouseState& house,
                     const BalloonSet& balloons) {
  if (h != factored_h_) refactor(h);
  const double g = std::sqrt(norm2(gravity));
  const double wake_accel = kWakeAccel * (g > 0.0 ? g : 0.4);
  const bool anchor_jerks = norm2(house.accel) > wake_accel * wake_accel;
  const double wake_v = kWakeSpeed * params_.sleep_speed;
  const double wake_v2 = wake_v * wake_v;
  const int ns = size();
  const int n = n_;

  // Sleeping strings first (ends only, or wake), released ones on their own; the awake pinned
  // strings are gathered and solved kBatch at a time.
  batch_.clear();
  Figures fig[3];  // the sleeping and released strings, and the two halves of the batches
  for (int s = 0; s < ns; ++s) {
    if (!awake[s]) {
      Vec3* px = points(s);
      Vec3* pv = v.data() + static_cast<size_t>(s) * n;
      const Vec3 anchor = balloons.anchor_world(s, house.p);
      const Vec3 knot = balloons.knot(s);
      const Vec3 knot_v = balloons.v[s];
      const Vec3 rel = knot - anchor;
      const double shift = kWakeShift * balloons.length[s];
      const bool wake = anchor_jerks || norm2(rel - sleep_rel[s]) > shift * shift ||
                        norm2(knot_v - house.v) > wake_v2;
      if (!wake) {
        // Collapsed: only the two ends, which follow their owners.
        px[0] = anchor, pv[0] = house.v;
        px[n - 1] = knot, pv[n - 1] = knot_v;
        fig[0].add(px[0], pv[0]), fig[0].add(px[n - 1], pv[n - 1]);
        ++fig[0].asleep;
        continue;
      }
      // Re-expand between where the ends were, then step as usual.
      expand(s, px[0], house.v, px[n - 1], knot_v);
    }
    if (free_end[s])
      step_hanging(s, h, gravity, balloons, fig[0]);
    else
      batch_.push_back(s);
  }
  // The awake pinned strings, in batches; two threads take half of the batches each (strings
  // are independent: the same arithmetic either way).
  const size_t batches = (batch_.size() + kBatch - 1) / kBatch;
  auto run = [&](size_t first, size_t last, Vec3* scratch, Figures& f) {
    for (size_t k = first; k < last; ++k) {
      const size_t i = k * kBatch;
      step_pinned(batch_.data() + i, static_cast<int>(std::min<size_t>(kBatch, batch_.size() - i)),
                  h, gravity, house, balloons, scratch, f);
    }
  };
  // Two halves whether or not there is a second thread, so that the sums come out the same.
  if (worker_)
    worker_->both([&] { run(0, batches / 2, rhs_.data(), fig[1]); },
                  [&] { run(batches / 2, batches, rhs2_.data(), fig[2]); });
  else
    run(0, batches / 2, rhs_.data(), fig[1]), run(batches / 2, batches, rhs_.data(), fig[2]);
  figures_ = fig[0];
  figures_.merge(fig[1]);
  figures_.merge(fig[2]);
  figures_fresh_ = true;
}

StringSet::Figures StringSet::figures() const {
  if (figures_fresh_) return figures_;
  Figures f;
  for (int s = 0; s < size(); ++s) {
    const Vec3* px = points(s);
    const Vec3* pv = velocities(s);
    if (!awake[s]) {
      f.add(px[0], pv[0]), f.add(px[n_ - 1], pv[n_ - 1]);
      ++f.asleep;
      continue;
    }
    for (int k = 0; k < n_; ++k) {
      f.add(px[k], pv[k]);
      f.awake_v2 += norm2(pv[k]);
    }
  }
  return f;
}

void StringSet::step_pinned(const int* ids, int count, double h, const Vec3& gravity,
                            const HouseState& house, const BalloonSet& balloons, Vec3* rhs,
                            Figures& fig) {
  const double m = params_.particle_mass, c = params_.damping, k = params_.stiffness;
  const double cx = m / (h * h) + m * c / h, cv = m / h;
  const Vec3 mg = m * gravity;
  const double sleep_v2 = params_.sleep_speed * params_.sleep_speed;
  const int n = n_;
  const int cnt = n - 2;  // unknowns 1 .. n-2
  Vec3 anchor[kBatch], knot[kBatch];
  // Row i of backward Euler (see refactor): unknown i of string b at rhs[(i - 1) * count + b].
  for (int b = 0; b < count; ++b) {
    const int s = ids[b];
    const Vec3* px = points(s);
    const Vec3* pv = v.data() + static_cast<size_t>(s) * n;
    anchor[b] = balloons.anchor_world(s, house.p);
    knot[b] = balloons.knot(s);
    for (int i = 1; i < n - 1; ++i) rhs[(i - 1) * count + b] = cx * px[i] + cv * pv[i] + mg;
    if (cnt > 0) {
      rhs[b] += k * anchor[b];
      rhs[(cnt - 1) * count + b] += k * knot[b];
    }
  }
  pinned_.solve_batch(rhs, count);

  const double inv_h = 1.0 / h;
  for (int b = 0; b < count; ++b) {
    const int s = ids[b];
    Vec3* px = points(s);
    Vec3* pv = v.data() + static_cast<size_t>(s) * n;
    double max_rel2 = norm2(balloons.v[s] - house.v);
    for (int i = 1; i < n - 1; ++i) {
      const Vec3 xn = rhs[(i - 1) * count + b];
      pv[i] = (xn - px[i]) * inv_h;
      px[i] = xn;
      max_rel2 = std::max(max_rel2, norm2(pv[i] - house.v));
    }
    pv[0] = (anchor[b] - px[0]) * inv_h;
    px[0] = anchor[b];
    pv[n - 1] = (knot[b] - px[n - 1]) * inv_h;
    px[n - 1] = knot[b];
    for (int i = 0; i < n; ++i) {
      fig.add(px[i], pv[i]);
      fig.awake_v2 += norm2(pv[i]);
    }
    awake_time[s] += h;
    // At rest relative to the anchor for long enough: collapse to the two ends.
    if (awake_time[s] >= params_.sleep_age && max_rel2 < sleep_v2) {
      awake[s] = 0;
      sleep_rel[s] = knot[b] - anchor[b];
    }
  }
}

void StringSet::step_hanging(int s, double h, const Vec3& gravity, const BalloonSet& balloons,
                             Figures& fig) {
  // Released, a string is a free chain hanging from the knot, no longer a spring held at both
  // ends: a zero-rest-length chain cut loose would snap into the knot and turn its stretch
  // energy (K L^2 / 2(N-1), hundreds per string) into speed. Instead each particle falls
  // (gravity, damping: implicit, so any h is stable) and is then kept within one segment of the
  // particle above it, from the knot down (follow the leader): inextensible, free to go slack,
  // and its speed is what it moved by.
  const double decay = 1.0 / (1.0 + params_.damping * h);
  const int n = n_;
  Vec3* px = points(s);
  Vec3* pv = v.data() + static_cast<size_t>(s) * n;
  const double seg = balloons.length[s] / (n - 1);
  const Vec3 knot = balloons.knot(s);
  const double inv_h = 1.0 / h;
  const Vec3 old_knot = px[n - 1];
  px[n - 1] = knot;
  pv[n - 1] = (knot - old_knot) * inv_h;
  for (int i = n - 2; i >= 0; --i) {
    const Vec3 old = px[i];
    Vec3 x = old + h * (decay * (pv[i] + h * gravity));
    const Vec3 d = x - px[i + 1];
    const double l2 = norm2(d);
    if (l2 > seg * seg) x = px[i + 1] + d * (seg / std::sqrt(l2));
    pv[i] = (x - old) * inv_h;
    px[i] = x;
  }
  for (int i = 0; i < n; ++i) {
    fig.add(px[i], pv[i]);
    fig.awake_v2 += norm2(pv[i]);
  }
  awake_time[s] += h;
}

}  // namespace lahaut::custom
