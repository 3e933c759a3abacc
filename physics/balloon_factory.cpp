#include "balloon_factory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <utility>

#include "canopy_layout.hpp"
#include "sphere_grid.hpp"

namespace lahaut {

using layout::box_gap;
using layout::dot;
using layout::SphereGrid;

BalloonFactory::BalloonFactory(const SceneSpec& spec)
    : spec_(spec),
      canopy_(spec.canopy.shape.empty() ? nullptr : std::make_shared<const CanopyShape>(spec)),
      rng_(spec.seed ^ 0xB411005ull) {}

// |p| - length for p uniform in the ball of diameter jitter centred length + jitter / 2 above
// the anchor, drawn by rejection from its cube (a fixed number of draws on average: 6 / pi).
double BalloonFactory::ball_length_offset(double jitter) {
  const double r = 0.5 * jitter, c = spec_.strings.length + r;
  for (;;) {
    const Vec3 q{rng_.uniform(-1.0, 1.0), rng_.uniform(-1.0, 1.0), rng_.uniform(-1.0, 1.0)};
    if (dot(q, q) > 1.0) continue;
    const Vec3 p{r * q.x, c + r * q.y, r * q.z};
    return std::sqrt(dot(p, p)) - spec_.strings.length;
  }
}

BalloonInit BalloonFactory::draw_balloon(double jitter) {
  const BalloonSpec& b = spec_.balloons;
  const StringSpec& st = spec_.strings;
  BalloonInit out{};
  const double s = rng_.uniform(b.scale_min, b.scale_max);
  out.radius = b.radius * s;
  out.small_radius = out.radius * b.small_ratio;
  out.offset = b.sphere_offset * s;
  out.string_length = st.length_profile == "ball" ? st.length + ball_length_offset(jitter)
                                                  : st.length + rng_.uniform(0.0, jitter);
  out.color = b.palette.empty() ? Vec3{1.0, 0.2, 0.2} : b.palette[rng_.below(static_cast<int>(b.palette.size()))];
  // Uniform in a disc of radius anchor_spread around the chimney, in the horizontal plane.
  const double rr = st.anchor_spread * std::sqrt(rng_.uniform());
  const double ra = rng_.uniform(0.0, 2.0 * std::numbers::pi);
  out.anchor = spec_.house.chimney + Vec3{rr * std::cos(ra), 0.0, rr * std::sin(ra)};
  return out;
}

double height_scale(const SceneSpec& spec, double t) {
  const double r = spec.canopy.size_by_height;
  if (!(r > 0.0)) return 1.0;
  return r + (1.0 - r) * std::clamp(t, 0.0, 1.0);
}

void scale_balloon(BalloonInit& b, double m) {
  b.radius *= m;
  b.small_radius *= m;
  b.offset *= m;
}

// The layout is where buoyant, tethered balloons come to rest: each as high as its string and
// the others let it be. Candidate spots on a fine lattice inside the reach of the longest string
// are visited from the highest down; each takes the balloon with the shortest string that
// still reaches it (so the long strings are kept for the spots only they reach), provided the
// balloon's two spheres, axis along its string, clear those placed already, the house and the
// ground. For a few balloons that is a bunch above the chimney; for thousands, a canopy whose
// shape is set by the spread of string lengths (equal strings give a dome with a flat bottom,
// like a buoyant liquid in an upturned bowl). Strings start taut or within a lattice step of it.
int BalloonFactory::lay_out(std::vector<BalloonInit>& out, std::vector<uint8_t>& placed, double scale_lo,
                            double scale_hi) const {
  const int n = static_cast<int>(out.size());
  placed.assign(n, 0);
  if (n == 0) return 0;

  const Vec3 house = spec_.house.position;
  const Vec3 chimney = house + spec_.house.chimney;
  // How far from the chimney a balloon's big sphere may go: its reach less its anchor's offset,
  // so that |p - anchor| <= reach wherever it is put on that sphere around the chimney.
  std::vector<double> eff(n);
  double r_big = 0.0, eff_max = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec3 off = out[i].anchor - spec_.house.chimney;
    eff[i] = out[i].reach() - std::sqrt(dot(off, off)) - 1e-9;
    r_big = std::max(r_big, out[i].radius);
    eff_max = std::max(eff_max, eff[i]);
  }
  // canopy.size_by_height: the spot's height sets the balloon's scale, up to height_scale_max.
  const bool by_height = scale_hi > scale_lo;
  if (by_height) r_big *= height_scale_max(spec_);
  // Balloons by usable reach (ties by index: deterministic); next_[k] skips those placed already.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return eff[a] < eff[b]; });
  std::vector<double> sorted_eff(n);
  for (int k = 0; k < n; ++k) sorted_eff[k] = eff[order[k]];
  std::vector<int> next(n + 1);
  std::iota(next.begin(), next.end(), 0);
  auto find = [&](int k) {
    int root = k;
    while (next[root] != root) root = next[root];
    while (next[k] != root) k = std::exchange(next[k], root);
    return root;
  };

  // Hexagonal layers, stacked ABC, a fraction of a radius apart: fine enough that the packing is
  // set by the balloons' shapes, not by the lattice.
  const double a = kLatticeStep * r_big;
  const double dy = a * std::sqrt(2.0 / 3.0);
  const double row = a * std::sqrt(3.0) * 0.5;
  const double clearance = 0.02 * r_big;
  const Vec3 reach_box{eff_max + 2.0 * r_big};
  SphereGrid grid(chimney - reach_box, chimney + reach_box, 2.0 * r_big + clearance);
  int left = n;
  const double lowest = chimney.y + r_big;  // nothing below the chimney
  struct Spot {
    double x, z, d2;
  };
  std::vector<Spot> layer;
  int longest = n - 1;  // sorted position of the longest string not yet placed
  for (int k = 0; left > 0; ++k) {
    const double y = chimney.y + eff_max - k * dy;
    if (y < lowest) break;
    const double h = y - chimney.y;
    while (longest >= 0 && placed[order[longest]]) --longest;
    const double reach_left = sorted_eff[longest];
    const double disc2 = reach_left * reach_left - h * h;
    if (disc2 < 0.0) continue;
    const double disc = std::sqrt(disc2);
    const double sx = (k % 3) * a * 0.5, sz = (k % 3) * row / 1.5;
    layer.clear();
    const int rows = static_cast<int>(disc / row) + 1, cols = static_cast<int>(disc / a) + 1;
    for (int j = -rows; j <= rows; ++j)
      for (int i = -cols; i <= cols; ++i) {
        const double x = i * a + (j & 1) * 0.5 * a + sx, z = j * row + sz;
        const double d2 = x * x + z * z;
        if (d2 <= disc2) layer.push_back({x, z, d2});
      }
    // Within a layer the spots nearest the axis first, so that the canopy grows evenly.
    std::stable_sort(layer.begin(), layer.end(), [](const Spot& p, const Spot& q) { return p.d2 < q.d2; });
    for (const Spot& s : layer) {
      const double rho = std::sqrt(s.d2 + h * h);
      const int k0 = static_cast<int>(std::lower_bound(sorted_eff.begin(), sorted_eff.end(), rho) - sorted_eff.begin());
      const int slot = find(k0);
      if (slot >= n) continue;  // no string left that reaches this far
      const int i = order[slot];
      BalloonInit b = out[i];
      if (by_height) scale_balloon(b, height_scale(spec_, (chimney.y + h - scale_lo) / (scale_hi - scale_lo)));
      // Free: the balloon's two spheres, axis along its string, clear the others, the house and
      // the ground, and the string reaches.
      auto fits = [&](const Vec3& p, Vec3& q) {
        const Vec3 d = p - (house + b.anchor);
        const double l2 = dot(d, d);
        if (l2 > (b.reach() - 1e-9) * (b.reach() - 1e-9)) return false;
        q = p - d * (b.offset / std::sqrt(l2));
        return !grid.hits(p, b.radius, clearance) && !grid.hits(q, b.small_radius, clearance) &&
               box_gap(p, b.radius, house, spec_.house.size) >= clearance &&
               box_gap(q, b.small_radius, house, spec_.house.size) >= clearance &&
               q.y - b.small_radius >= spec_.ground.height + clearance;
      };
      Vec3 p = chimney + Vec3{s.x, h, s.z}, q;
      if (!fits(p, q)) continue;
      // Then it floats up as a buoyant balloon would, against those above and along its string
      // when taut, until it rests: straight up if it can, else slanting (toward the axis first),
      // in shrinking steps. The lattice's coarseness would otherwise leave gaps that the canopy
      // closes in its first seconds.
      const Vec3 a_world = house + b.anchor;
      Vec3 axis{-s.x, 0.0, -s.z};
      const double al = std::sqrt(dot(axis, axis));
      axis = al > 1e-12 ? axis / al : Vec3{1.0, 0.0, 0.0};
      const Vec3 side{-axis.z, 0.0, axis.x};
      const Vec3 dirs[5] = {{0.0, 1.0, 0.0}, (Vec3{0.0, 1.0, 0.0} + axis) * std::sqrt(0.5),
                            (Vec3{0.0, 1.0, 0.0} + side) * std::sqrt(0.5),
                            (Vec3{0.0, 1.0, 0.0} - side) * std::sqrt(0.5),
                            (Vec3{0.0, 1.0, 0.0} - axis) * std::sqrt(0.5)};
      int tries = 0;
      for (double step = a; step > 0.03 * a && tries < kSettleTries;) {
        bool moved = false;
        for (const Vec3& dir : dirs) {
          Vec3 t = p + step * dir;
          const Vec3 d = t - a_world;
          const double l = std::sqrt(dot(d, d)), reach = b.reach() - 1e-6;
          if (l > reach) t = a_world + d * (reach / l);
          ++tries;
          Vec3 q1;
          if (t.y > p.y + 1e-3 * step && fits(t, q1)) {
            p = t, q = q1, moved = true;
            break;
          }
        }
        if (!moved) step *= 0.5;
      }
      grid.add(p, b.radius);
      grid.add(q, b.small_radius);
      b.position = p;
      b.velocity = Vec3{0.0};
      out[i] = b;
      placed[i] = 1;
      next[slot] = slot + 1;
      --left;
    }
  }
  return n - left;
}

std::vector<BalloonInit> BalloonFactory::initial_draws() {
  const uint64_t start = rng_.state();
  std::vector<BalloonInit> out;
  for (int i = 0; i < spec_.balloons.count; ++i) out.push_back(draw_balloon(spec_.strings.length_jitter));
  rng_.set_state(start);
  return out;
}

// The scene's canopy is sized for its own count (the ball's diameter, the uniform lengths'
// range). A count it cannot hold grows it: the layout is tried again from the same draws with
// the canopy's outer size (the ball's diameter plus a balloon; for uniform lengths the longest
// reach) times f, f aimed at the count from how many fitted (volume ~ f^3), until all fit. At
// the scene's own count the first layout places every balloon and nothing changes.
std::vector<BalloonInit> BalloonFactory::initial() {
  const int n = spec_.balloons.count;
  const StringSpec& st = spec_.strings;
  if (canopy_) {  // the shape, not the strings' profile, sets where the balloons go
    std::vector<BalloonInit> out;
    for (int i = 0; i < n; ++i) out.push_back(draw_balloon(st.length_jitter));
    lay_out_in_shape(spec_, *canopy_, out);
    growth_ = 1.0, above_ = 0;
    return out;
  }
  const double c = 2.0 * spec_.balloons.radius * std::max(spec_.balloons.scale_max, 1e-9);
  const double size = st.length_profile == "ball" ? st.length_jitter + 2.0 * c
                                                  : st.length + st.length_jitter + c;
  const uint64_t start = rng_.state();
  std::vector<BalloonInit> out;
  std::vector<uint8_t> placed;
  double f = 1.0;
  for (int attempt = 0;; ++attempt) {
    rng_.set_state(start);
    const double jitter = st.length_jitter + (f - 1.0) * size;  // exactly the scene's at f = 1
    out.clear();
    out.reserve(n);
    for (int i = 0; i < n; ++i) out.push_back(draw_balloon(jitter));
    const int got = lay_out(out, placed);
    if (got == n || attempt == kMaxGrowths) break;
    f *= got > 0 ? 1.05 * std::cbrt(static_cast<double>(n) / got) : 2.0;
  }
  growth_ = f;
  if (spec_.canopy.size_by_height > 0.0) {
    // Smaller (or larger) balloons by height: the canopy's extent is the one laid out at equal
    // sizes, and the same draws are laid out again, each balloon scaled by its spot's height in it.
    double lo = 0.0, hi = 0.0;
    bool any = false;
    for (int i = 0; i < n; ++i) {
      if (!placed[i]) continue;
      const double y = out[i].position.y;
      lo = any ? std::min(lo, y) : y, hi = any ? std::max(hi, y) : y, any = true;
    }
    if (any && hi > lo) {
      rng_.set_state(start);
      const double jitter = st.length_jitter + (f - 1.0) * size;
      out.clear();
      for (int i = 0; i < n; ++i) out.push_back(draw_balloon(jitter));
      lay_out(out, placed, lo, hi);
    }
  }
  place_above(out, placed);
  return out;
}

// The growth aims at the count from how many fitted, and each try fits a smaller share of what is
// left (the lattice's spots and the drawn lengths match less well as the canopy grows): at 100,000
// balloons on the uniform profile, kMaxGrowths tries leave 2 to 3% unplaced. Those go on a
// hexagonal lattice layer above the canopy, nearest the axis first, each spot a diameter and an
// offset (a small sphere leaning toward its anchor comes no closer than that) and a bit from the
// next, the layer's small spheres above the highest sphere, so that neither sphere of a balloon
// touches anything; their strings lengthen to reach (taut), as a grown canopy's
// do. Free by construction, in one pass.
void BalloonFactory::place_above(std::vector<BalloonInit>& out, const std::vector<uint8_t>& placed) {
  int left = 0;
  double top = spec_.house.position.y + spec_.house.size.y, r_max = 0.0, drop = 0.0, lean = 0.0;
  for (size_t i = 0; i < out.size(); ++i) {
    r_max = std::max(r_max, out[i].radius);
    drop = std::max(drop, out[i].offset + out[i].small_radius);
    lean = std::max(lean, out[i].offset);
    if (placed[i]) top = std::max(top, out[i].position.y + out[i].radius);
    else ++left;
  }
  above_ = left;
  if (left == 0) return;
  const double a = 2.0 * r_max + lean + 0.02 * r_max;
  const double y = top + drop + 0.02 * r_max;     // the small spheres clear the highest sphere
  const Vec3 house = spec_.house.position;
  struct Spot {
    double x, z, d2;
  };
  std::vector<Spot> spots;
  const int half = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(left)))) + 2;
  const double row = a * std::sqrt(3.0) * 0.5;
  for (int j = -half; j <= half; ++j)
    for (int i = -half; i <= half; ++i) {
      const double x = i * a + (j & 1) * 0.5 * a, z = j * row;
      spots.push_back({x, z, x * x + z * z});
    }
  std::stable_sort(spots.begin(), spots.end(), [](const Spot& p, const Spot& q) { return p.d2 < q.d2; });
  size_t next = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    if (placed[i]) continue;
    BalloonInit& b = out[i];
    const Spot& s = spots[next++];
    b.position = Vec3{house.x + s.x, y + r_max, house.z + s.z};
    b.velocity = Vec3{0.0};
    const Vec3 d = b.position - (house + b.anchor);
    b.string_length = std::max(b.string_length, std::sqrt(dot(d, d)) - b.offset - b.small_radius);
  }
}

// The spot nearest the usual spawn point (on a lattice of a radius, in growing cubic
// shells, nearest first) where the balloon's two spheres, axis along its string, clear every
// placed sphere, the house and the ground. A full canopy leaves such a spot only beyond the
// string's reach; the string is then lengthened to reach it (taut), as the layout grows the
// canopy for more balloons than it holds. The throw's random draws are made either way, so the
// draws that follow do not depend on where a balloon went.
BalloonInit BalloonFactory::spawn(const Vec3& house_position,
                                  const std::vector<PlacedSphere>& occupied,
                                  const Vec3& house_velocity) {
  BalloonInit b = draw_balloon(spec_.strings.length_jitter);
  const double theta = rng_.uniform(0.0, 2.0 * std::numbers::pi);
  const double v = spec_.balloons.spawn_speed;
  const Vec3 anchor = house_position + b.anchor;
  b.position = anchor + Vec3{0.0, spec_.balloons.spawn_height, 0.0};
  b.velocity = Vec3{v * std::cos(theta), v, v * std::sin(theta)};
  if (spec_.canopy.size_by_height > 0.0) {  // sized before the room check: the room is for it
    double lo_y = INFINITY, hi_y = -INFINITY;
    if (canopy_) {
      lo_y = house_position.y + canopy_->lo().y, hi_y = house_position.y + canopy_->hi().y;
    } else {
      for (const PlacedSphere& o : occupied)
        if (o.canopy) lo_y = std::min(lo_y, o.centre.y), hi_y = std::max(hi_y, o.centre.y);
    }
    if (hi_y > lo_y) scale_balloon(b, height_scale(spec_, (b.position.y - lo_y) / (hi_y - lo_y)));
  }

  double r_max = b.radius;
  Vec3 lo = b.position, hi = b.position;
  for (const PlacedSphere& o : occupied) {
    r_max = std::max(r_max, o.radius);
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], o.centre[a]), hi[a] = std::max(hi[a], o.centre[a]);
  }
  const double clearance = 0.02 * b.radius;
  // Cells of a diameter and a bit hold every candidate for the 27-cell check; the grid spans the
  // balloons and a margin of two diameters, and the search goes a diameter past it (free there).
  const double cell = 2.0 * r_max + clearance;
  const Vec3 margin{2.0 * cell};
  SphereGrid grid(lo - margin, hi + margin, cell);
  for (const PlacedSphere& o : occupied) grid.add(o.centre, o.radius);
  const double ground = spec_.ground.height;
  // The small sphere hangs toward the anchor; a spot on the anchor itself hangs it straight down.
  auto small_of = [&](const Vec3& p) {
    const Vec3 d = p - anchor;
    const double l = std::sqrt(dot(d, d));
    return l > 1e-9 ? p - d * (b.offset / l) : p - Vec3{0.0, b.offset, 0.0};
  };
  auto fits = [&](const Vec3& p) {
    const Vec3 q = small_of(p);
    return !grid.hits(p, b.radius, clearance) && !grid.hits(q, b.small_radius, clearance) &&
           box_gap(p, b.radius, house_position, spec_.house.size) >= clearance &&
           box_gap(q, b.small_radius, house_position, spec_.house.size) >= clearance &&
           q.y - b.small_radius >= ground + clearance && p.y - b.radius >= ground + clearance;
  };
  if (fits(b.position)) return b;

  const double step = b.radius;
  Vec3 extent = hi - lo;
  const int max_shell =
      static_cast<int>(std::max({extent.x, extent.y, extent.z}) / step) + static_cast<int>(4.0 * cell / step) + 2;
  const Vec3 start = b.position;
  std::vector<std::pair<double, Vec3>> shell;
  for (int k = 1; k <= max_shell; ++k) {
    shell.clear();
    for (int i = -k; i <= k; ++i)
      for (int j = -k; j <= k; ++j)
        for (int l = -k; l <= k; ++l) {
          if (std::max({std::abs(i), std::abs(j), std::abs(l)}) != k) continue;
          const Vec3 d{i * step, j * step, l * step};
          shell.push_back({dot(d, d), start + d});
        }
    // Nearest first; ties by lattice order (deterministic).
    std::stable_sort(shell.begin(), shell.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [d2, p] : shell) {
      (void)d2;
      if (!fits(p)) continue;
      b.position = p;
      b.velocity = house_velocity;
      const Vec3 d = p - anchor;
      const double need = std::sqrt(dot(d, d)) - b.offset - b.small_radius;
      if (need > b.string_length) b.string_length = need;
      return b;
    }
  }
  // Unreachable: the last shells lie outside every placed sphere. Above everything, then.
  b.position = Vec3{start.x, hi.y + 2.0 * cell, start.z};
  b.velocity = house_velocity;
  const Vec3 d = b.position - anchor;
  b.string_length = std::max(b.string_length, std::sqrt(dot(d, d)) - b.offset - b.small_radius);
  return b;
}

}  // namespace lahaut
