// The balloons' substeps over spatially sorted slots: forces, contacts, tether, ground, house box.
#include "custom/balloon_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>

#include "canopy_shaper.hpp"
#include "forces.hpp"

namespace lahaut::custom {
namespace {

constexpr double kTouch = 0.01;        // of a radius: closer than this counts as touching
constexpr double kTetherTouch = 1e-4;  // of the reach: taut within this
// A released balloon turns upright gradually (buoyancy acts on the big sphere, weight lower
// down: a restoring torque): its axis closes this fraction of the way per second. Snapping it
// upright in one substep would swing the small sphere through its neighbours.
constexpr double kUprightRate = 3.0;

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The house box, and a bound around it beyond which no sphere can touch it.
struct Box {
  Vec3 lo, hi, far_lo, far_hi;
  Box(const HouseFrame& h, double reach) {
    lo = {h.position.x - 0.5 * h.size.x, h.position.y, h.position.z - 0.5 * h.size.z};
    hi = {h.position.x + 0.5 * h.size.x, h.position.y + h.size.y, h.position.z + 0.5 * h.size.z};
    far_lo = lo - Vec3{reach};
    far_hi = hi + Vec3{reach};
  }
  // Above the roof first: where a canopy's balloons are.
  bool far(const Vec3& c) const {
    return c.y > far_hi.y || c.x < far_lo.x || c.x > far_hi.x || c.z < far_lo.z || c.z > far_hi.z ||
           c.y < far_lo.y;
  }
};

// Signed distance from the surface of sphere (c, r) to the house box, and the outward normal.
double box_gap(const Vec3& c, double r, const Box& b, double ground, Vec3& n) {
  const Vec3 q = glm::clamp(c, b.lo, b.hi);
  const Vec3 d = c - q;
  const double d2 = dot(d, d);
  if (d2 > 0.0) {
    const double dist = std::sqrt(d2);
    n = d / dist;
    return dist - r;
  }
  // Centre inside: leave through the nearest face, but not through the floor of a house that
  // stands on the ground (the ground would only push it back in).
  const double f[6] = {c.x - b.lo.x, b.hi.x - c.x, c.y - b.lo.y, b.hi.y - c.y, c.z - b.lo.z, b.hi.z - c.z};
  const Vec3 fn[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  const bool grounded = b.lo.y <= ground + r;
  int k = 0;
  for (int i = 1; i < 6; ++i)
    if (f[i] < f[k] && !(i == 2 && grounded)) k = i;
  n = fn[k];
  return -f[k] - r;
}

template <class T>
void permute(std::vector<T>& a, const std::vector<int32_t>& order, std::vector<T>& tmp) {
  tmp.resize(a.size());
  for (size_t k = 0; k < order.size(); ++k) tmp[k] = a[order[k]];
  a.swap(tmp);
}

}  // namespace

void BalloonSolver::gather_layout(const BalloonSet& b) {
  n_ = b.size();
  const size_t n = n_;
  p_.resize(n), p0_.resize(n), v_.resize(n), u_.resize(n), anchor_.resize(n);
  reach_.resize(n), offset_.resize(n), length_.resize(n), knot_.resize(n);
  attached_.resize(n), balloon_.resize(n);
  ls_.resize(n), big_.resize(n), small_.resize(n);
  r_max_ = offset_max_ = 0.0;
  for (int s = 0; s < n_; ++s) {
    balloon_[s] = s;
    anchor_[s] = b.anchor[s];
    reach_[s] = b.reach[s];
    offset_[s] = b.offset[s];
    length_[s] = b.length[s];
    knot_[s] = b.offset[s] + b.small_radius[s];
    big_[s] = b.radius[s];
    small_[s] = b.small_radius[s];
    r_max_ = std::max(r_max_, b.radius[s]);
    offset_max_ = std::max(offset_max_, b.offset[s]);
  }
  layout_valid_ = true;
  list_valid_ = false;
}

void BalloonSolver::begin_step(const BalloonSet& b) {
  if (!layout_valid_ || b.size() != n_) gather_layout(b);
  Vec3 sum{0.0}, vsum{0.0};
  bool same = true;  // as the solver left them (else someone moved a balloon between steps)
  for (int s = 0; s < n_; ++s) {
    const int i = balloon_[s];
    same = same && p_[s] == b.p[i] && u_[s] == b.u[i];
    p_[s] = b.p[i];
    v_[s] = b.v[i];
    u_[s] = b.u[i];
    attached_[s] = b.attached[i];
    sum += p_[s];
    vsum += v_[s];
  }
  if (!same) contacts_.positions_changed();
  centroid_ = n_ > 0 ? sum / static_cast<double>(n_) : Vec3{0.0};
  mean_v_ = n_ > 0 ? vsum / static_cast<double>(n_) : Vec3{0.0};
  // (Sums in one pass here, by halves in the substeps: either way the same with one thread or
  // two.)
}

void BalloonSolver::end_step(BalloonSet& b) const {
  for (int s = 0; s < n_; ++s) {
    const int i = balloon_[s];
    b.p[i] = p_[s];
    b.v[i] = v_[s];
    b.u[i] = u_[s];
  }
}

void BalloonSolver::rebuild(double margin) {
  // Pairs first, in the old slot order; then the slots are renumbered in the grid's cell order
  // (neighbours in space become neighbours in memory) and the pairs with them.
  const size_t ns = 2 * static_cast<size_t>(n_);
  centres_.resize(ns);
  radii_.resize(ns);
  for (int s = 0; s < n_; ++s) {
    centres_[2 * s] = p_[s];
    centres_[2 * s + 1] = p_[s] + ls_[s];
    radii_[2 * s] = big_[s];
    radii_[2 * s + 1] = small_[s];
  }
  grid_.find_pairs(centres_, radii_, margin, found_, worker_);
  order_.clear();
  for (uint32_t k : grid_.cell_order())
    if (!(k & 1)) order_.push_back(static_cast<int32_t>(k >> 1));
  renumber_.resize(n_);
  for (int k = 0; k < n_; ++k) renumber_[order_[k]] = k;
  permute(p_, order_, tmp3_), permute(v_, order_, tmp3_), permute(u_, order_, tmp3_);
  permute(ls_, order_, tmp3_), permute(anchor_, order_, tmp3_);
  permute(reach_, order_, tmp1_), permute(offset_, order_, tmp1_), permute(length_, order_, tmp1_);
  permute(knot_, order_, tmp1_), permute(big_, order_, tmp1_), permute(small_, order_, tmp1_);
  permute(attached_, order_, tmp8_), permute(balloon_, order_, tmpi_);
  for (SpherePair& q : found_) {
    int32_t a = 2 * renumber_[q.a >> 1] + (q.a & 1), b = 2 * renumber_[q.b >> 1] + (q.b & 1);
    if (a > b) std::swap(a, b);
    q = {a, b};
  }
  contacts_.assign(n_, n_ / 2, found_, big_.data(), small_.data());

  built_.resize(ns);
  for (int s = 0; s < n_; ++s) {
    built_[2 * s] = p_[s] - centroid_;
    built_[2 * s + 1] = p_[s] + ls_[s] - centroid_;
  }
  list_valid_ = true;
  ++rebuilds_;
}

template <class F>
void BalloonSolver::halves(F&& f) {
  // Two halves of the slots, [0, mid) and [mid, n): the split of the contact groups, so that a
  // slot pass can follow a group sweep on the same thread.
  const int mid = n_ / 2;
  if (worker_)
    worker_->both([&] { f(0, 0, mid); }, [&] { f(1, mid, n_); });
  else
    f(0, 0, mid), f(1, mid, n_);
}

template <class F>
void BalloonSolver::sweep(F&& group) {
  if (worker_)
    worker_->both([&] { group(0); }, [&] { group(1); });
  else
    group(0), group(1);
  group(2);
}

void BalloonSolver::solve_velocities(const SceneSpec& spec, const HouseFrame& house, double h) {
  // Forces, the small spheres' offsets from the axes, and how far the spheres have come since
  // the contact list was built, relative to the balloons' centroid: only relative motion can
  // bring a pair into contact, and a canopy carried along as a whole changes nothing.
  const double m = spec.balloons.mass;
  const double c = spec.balloons.drag;
  const Vec3 weight_wind = forces::weight(spec, m) + c * spec.air.wind;
  // Under the tethers model a tied balloon also carries its string's weight and drag.
  const bool strings_pull = forces::lift_by_tethers(spec) && (spec.strings.mass > 0.0 || spec.strings.drag > 0.0);
  mass_ = m;
  house_dv_[0] = house_dv_[1] = Vec3{0.0};
  // Drag, k = h c / m: explicit where it is stable and accurate (k <= kExplicitDrag), v' = v (1 -
  // k) + h (f + c w) / m, so that a balloon held still (by its tether, its neighbours) feels its
  // whole buoyancy and the wind's whole push, and passes them on to the house; implicit beyond
  // (v' = (v + h (f + c w) / m) / (1 + k): stable at any drag, but a held balloon would pass on
  // only 1 / (1 + k) of its lift). The terminal velocity f - c (v - w) = 0 is the same either way.
  const double k = h * c / m;
  const bool explicit_drag = k <= kExplicitDrag;
  const double keep = explicit_drag ? 1.0 - k : 1.0 / (1.0 + k);
  const double hm = explicit_drag ? h / m : h / m / (1.0 + k);
  const bool check = list_valid_;
  // The shaper (canopy.hold) pushes on the balloons from the shape, and the shape is the house's:
  // under the tethers model the house takes the opposite of its sum (hold_reaction_, into
  // house_impulse), so the shaper is internal to the flying house and canopy and what its
  // tethers pass on of it is given back (otherwise it would fly the house; docs/canopy.md).
  // Summed in slot order: the same with one thread or two.
  const bool shaping = house.canopy && spec.canopy.hold > 0.0;
  hold_reaction_ = Vec3{0.0};
  if (shaping) {
    hold_.assign(n_, forces::CanopyPull{});
    halves([&](int, int lo, int hi) {
      for (int s = lo; s < hi; ++s)
        if (attached_[s])
          hold_[s] = forces::canopy_pull(house.canopy, spec.canopy.hold, m, house.position, p_[s]);
    });
  }
  double v_max2_half[2] = {0.0, 0.0}, worst_half[2] = {0.0, 0.0};
  halves([&](int half, int lo, int hi) {
    double v_max2 = 0.0, worst = 0.0;
    for (int s = lo; s < hi; ++s) {
      Vec3 f = forces::balloon_buoyancy(spec, p_[s].y, big_[s]) + weight_wind;
      if (strings_pull && attached_[s]) f += forces::string_pull(spec, v_[s]);
      if (gusts_) f += c * gusts_->at(p_[s], gust_t_);  // drag toward the gusts too: c (w + g - v)
      Vec3 v;
      if (shaping && hold_[s].damping > 0.0) {
        // The shaper's damper relative to the house, implicit (stable however stiff the hold):
        // v' = keep v + hm (f + spring - d (v' - v_house)).
        const forces::CanopyPull& pull = hold_[s];
        v = (keep * v_[s] + hm * (f + pull.spring + pull.damping * house.velocity)) / (1.0 + hm * pull.damping);
      } else {
        v = keep * v_[s] + hm * f;
      }
      v_[s] = v;
      const Vec3 ls = -u_[s] * offset_[s];
      ls_[s] = ls;
      // Relative to a common velocity: only relative motion closes a gap (any common velocity
      // bounds it; the mean of the last substep is a good one).
      const Vec3 vr = v - mean_v_;
      const double v2 = dot(vr, vr);
      v_max2 = std::max(v_max2, v2);
      if (check) {
        const Vec3 rel = p_[s] - centroid_;
        const Vec3 d0 = rel - built_[2 * s];
        const Vec3 d1 = rel + ls - built_[2 * s + 1];
        const double moved = std::sqrt(std::max(dot(d0, d0), dot(d1, d1))) + h * std::sqrt(v2);
        if (!(moved <= worst)) worst = moved;  // so that a NaN makes the list stale
      }
    }
    v_max2_half[half] = v_max2;
    worst_half[half] = worst;
  });
  // What the shaper gave each balloon, spring and damper at the new velocity: the house takes its
  // opposite (summed in slot order: the same with one thread or two).
  if (shaping && forces::lift_by_tethers(spec))
    for (int s = 0; s < n_; ++s)
      if (hold_[s].damping > 0.0) hold_reaction_ -= h * (hold_[s].spring - hold_[s].damping * (v_[s] - house.velocity));
  const double v_max2 = std::max(v_max2_half[0], v_max2_half[1]);
  const double worst = std::isnan(worst_half[0]) ? worst_half[0] : std::max(worst_half[0], worst_half[1]);
  if (!check || !(worst <= allowed_)) {
    // The skin: wide enough for the fastest balloon (relative to the others) to go on as it goes
    // for about kRebuildSubsteps substeps, so that a canopy on the move rebuilds every few
    // substeps and one at rest almost never, with a short list; at least kSkin radii.
    const double tol = ContactList::kTouchTolerance * r_max_;
    double margin = std::max(kSkin * r_max_, 2.2 * kRebuildSubsteps * h * std::sqrt(v_max2)) + tol;
    margin = std::min(margin, 2.0 * r_max_);
    if (!std::isfinite(margin)) margin = 2.0 * r_max_;
    rebuild(margin);
    // A pair left out was margin beyond touching: its two spheres together must not close that
    // gap, with room to spare for what projection moves them.
    allowed_ = 0.45 * (margin - tol);
  }

  for (int it = 0; it < kVelocityIterations; ++it) {
    sweep([&](int g) {
      contacts_.solve_velocities(g, p_.data(), v_.data(), ls_.data(), spec.balloons.restitution);
    });
    const bool last = it + 1 == kVelocityIterations;
    halves([&](int half, int lo, int hi) { world_velocities(house, half, lo, hi, last ? h : 0.0); });
  }
}

void BalloonSolver::project_positions(const HouseFrame& house, double h) {
  for (int it = 0;; ++it) {
    bool deep[ContactList::kGroups] = {};  // per group: groups 0 and 1 may run on two threads
    sweep([&](int g) {
      deep[g] = contacts_.project_positions(g, p_.data(), v_.data(), ls_.data(), attached_.data(), h, it == 0);
    });
    // kPositionIterations sweeps, and more while one still meets a deep pair (a pile pressed by a
    // strong lift, a crowd of a hundred thousand), up to kMaxPositionIterations.
    const bool any_deep = deep[0] || deep[1] || deep[2];
    const bool last = it + 1 >= kMaxPositionIterations || (it + 1 >= kPositionIterations && !any_deep);
    Vec3 sum[2], vsum[2];
    halves([&](int half, int lo, int hi) {
      world_positions(house, h, last, half, lo, hi, sum[half], vsum[half]);
    });
    if (last) house_impulse_ = -mass_ * (house_dv_[0] + house_dv_[1]) + hold_reaction_;
    if (last && n_ > 0) {
      centroid_ = (sum[0] + sum[1]) / static_cast<double>(n_);
      mean_v_ = (vsum[0] + vsum[1]) / static_cast<double>(n_);
    }
    if (last) break;
  }
}

void BalloonSolver::world_velocities(const HouseFrame& house, int half, int lo, int hi, double move_h) {
  const Box box(house, r_max_ + 1.0);
  const Box around(house, r_max_ + 1.0 + offset_max_);  // for the balloon's centre p
  // What the house and the tethers take from the balloons' velocities (not the ground's share).
  Vec3 to_house{0.0};
  for (int s = lo; s < hi; ++s) {
    Vec3 v = v_[s];
    const Vec3 v0 = v;
    double ground_dvy = 0.0;
    const Vec3 p = p_[s];
    // Both spheres lie within offset + big radius of p: most balloons of a canopy are clear of
    // the ground and the house by more, and skip the sphere tests.
    const bool near = p.y - offset_[s] - big_[s] <= house.ground + kTouch * big_[s] || !around.far(p);
    for (int k = 0; k < 2 && near; ++k) {
      const Vec3 c = k == 0 ? p : p + ls_[s];
      const double r = k == 0 ? big_[s] : small_[s];
      if (c.y - r - house.ground <= kTouch * r && v.y < 0.0) {
        ground_dvy -= v.y;
        v.y = 0.0;
      }
      if (box.far(c)) continue;
      Vec3 nrm;
      if (box_gap(c, r, box, house.ground, nrm) <= kTouch * r) {
        const double vn = dot(v - house.velocity, nrm);
        if (vn < 0.0) v -= vn * nrm;
      }
    }
    if (attached_[s]) {
      const Vec3 d = p - (house.position + anchor_[s]);
      const double dist2 = dot(d, d);
      const double taut = reach_[s] * (1.0 - kTetherTouch);
      if (dist2 >= taut * taut && dist2 > 1e-24) {
        // Taut: no outward speed relative to the anchor (the house carries the balloon along).
        const Vec3 u = d / std::sqrt(dist2);
        const double vr = dot(v - house.velocity, u);
        if (vr > 0.0) v -= vr * u;
      }
    }
    to_house += v - v0;
    to_house.y -= ground_dvy;
    v_[s] = v;
    if (move_h > 0.0) {
      // The move, x += h v, from where the substep started.
      p0_[s] = p;
      p_[s] = p + move_h * v;
    }
  }
  house_dv_[half] += to_house;
}

void BalloonSolver::world_positions(const HouseFrame& house, double h, bool axes, int half, int lo,
                                    int hi, Vec3& sum, Vec3& vsum) {
  // Each correction also takes away the approach that caused it, up to the approach itself
  // (inelastic at most), as the contacts do: see contacts.hpp.
  const double inv_h = h > 0.0 ? 1.0 / h : 0.0;
  const Box box(house, r_max_ + 1.0);
  const Box around(house, r_max_ + 1.0 + offset_max_);  // for the balloon's centre p
  sum = vsum = Vec3{0.0};
  Vec3 to_house{0.0};  // as in world_velocities
  for (int s = lo; s < hi; ++s) {
    Vec3 p = p_[s], v = v_[s];
    const Vec3 v0 = v;
    double ground_dvy = 0.0;
    if (axes && !attached_[s]) {
      // A free balloon turns upright (kUprightRate) before the ground and the house push its
      // spheres out; an attached one leans along its string, known once the tether is done.
      const Vec3 w = u_[s] + std::min(1.0, kUprightRate * h) * (Vec3{0.0, 1.0, 0.0} - u_[s]);
      const double l = std::sqrt(dot(w, w));
      u_[s] = l > 1e-6 ? w / l : Vec3{0.0, 1.0, 0.0};
      ls_[s] = -u_[s] * offset_[s];
    }
    // As in world_velocities: most balloons are clear of the ground and the house.
    const bool near = p.y - offset_[s] - big_[s] <= house.ground || !around.far(p);
    for (int k = 0; k < 2 && near; ++k) {
      const double r = k == 0 ? big_[s] : small_[s];
      const double below = house.ground + r - (k == 0 ? p.y : p.y + ls_[s].y);
      if (below > 0.0) {
        p.y += below;
        if (v.y < 0.0) {
          const double dvy = std::min(below * inv_h, -v.y);
          v.y += dvy;
          ground_dvy += dvy;
        }
      }
    }
    for (int k = 0; k < 2 && near; ++k) {
      const Vec3 c = k == 0 ? p : p + ls_[s];
      if (box.far(c)) continue;
      Vec3 nrm;
      const double gap = box_gap(c, k == 0 ? big_[s] : small_[s], box, house.ground, nrm);
      if (gap < 0.0) {
        p -= gap * nrm;
        const double vn = dot(v - house.velocity, nrm);
        if (vn < 0.0) v += std::min(-gap * inv_h, -vn) * nrm;
      }
    }
    if (attached_[s]) {
      const Vec3 a = house.position + anchor_[s];
      const Vec3 d = p - a;
      const double dist2 = dot(d, d);
      const double reach = reach_[s];
      if (dist2 > reach * reach) {
        const double dist = std::sqrt(dist2);
        const Vec3 u = d / dist;
        p = a + u * reach;
        const double vr = dot(v - house.velocity, u);
        if (vr > 0.0) v -= std::min((dist - reach) * inv_h, vr) * u;
      }
    }
    if (axes && attached_[s] && inv_h > 0.0) {
      // A tethered balloon keeps no more speed than it really moved by (the velocity position-
      // based dynamics would give it), and no more than it had: what the sweeps left of a
      // pile's push into itself goes (to the strings that hold it), and overlaps that were
      // there before still cost no energy. Free balloons keep their impulses, whose momentum
      // balances exactly.
      const Vec3 w = (p - p0_[s]) * inv_h;
      if (dot(w, w) < dot(v, v)) v = w;
    }
    if (axes && attached_[s]) {
      // Attached balloons lean along their string (from the anchor to the centre).
      const Vec3 d = p - (house.position + anchor_[s]);
      const double l = std::sqrt(dot(d, d));
      const Vec3 u = l > 1e-12 ? d / l : Vec3{0.0, 1.0, 0.0};
      u_[s] = u;
      ls_[s] = -u * offset_[s];
    }
    to_house += v - v0;
    to_house.y -= ground_dvy;
    p_[s] = p;
    v_[s] = v;
    sum += p;
    vsum += v;
  }
  house_dv_[half] += to_house;
}

BalloonMeasure BalloonSolver::measure(const Vec3& house_p, double mass, double max_speed,
                                      double max_distance) const {
  struct Half {
    ContactMeasure contacts;
    double stretch = 0.0, v2_sum = 0.0, v2_max = 0.0, p2_sum = 0.0, p2_max = 0.0;
  } part[2];
  auto run = [&](int half, int lo, int hi) {
    Half& r = part[half];
    r.contacts = contacts_.measure(half, p_.data(), ls_.data(), big_.data(), small_.data());
    for (int s = lo; s < hi; ++s) {
      const double v2 = dot(v_[s], v_[s]), p2 = dot(p_[s], p_[s]);
      r.v2_sum += v2, r.p2_sum += p2;
      r.v2_max = std::max(r.v2_max, v2), r.p2_max = std::max(r.p2_max, p2);
      if (!attached_[s]) continue;
      const Vec3 d = p_[s] - u_[s] * knot_[s] - (house_p + anchor_[s]);
      r.stretch = std::max(r.stretch, std::sqrt(dot(d, d)) / length_[s] - 1.0);
    }
  };
  const int mid = n_ / 2;
  if (worker_)
    worker_->both([&] { run(0, 0, mid); }, [&] { run(1, mid, n_); });
  else
    run(0, 0, mid), run(1, mid, n_);
  const ContactMeasure across = contacts_.measure(2, p_.data(), ls_.data(), big_.data(), small_.data());

  BalloonMeasure m;
  for (const ContactMeasure* c : std::array<const ContactMeasure*, 3>{&part[0].contacts, &part[1].contacts, &across}) {
    m.contacts.contacts += c->contacts;
    m.contacts.max_penetration = std::max(m.contacts.max_penetration, c->max_penetration);
    m.contacts.max_penetration_ratio = std::max(m.contacts.max_penetration_ratio, c->max_penetration_ratio);
  }
  m.max_string_stretch = std::max(part[0].stretch, part[1].stretch);
  const double v2_sum = part[0].v2_sum + part[1].v2_sum, p2_sum = part[0].p2_sum + part[1].p2_sum;
  m.kinetic_energy = 0.5 * mass * v2_sum;
  // Sums carry a NaN along, where max() would drop it.
  m.sound = std::isfinite(v2_sum) && std::isfinite(p2_sum) &&
            std::max(part[0].v2_max, part[1].v2_max) <= max_speed * max_speed &&
            std::max(part[0].p2_max, part[1].p2_max) <= max_distance * max_distance;
  return m;
}

}  // namespace lahaut::custom
