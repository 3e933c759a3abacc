// String capsules against balloon spheres (strings.radius, strings.collide), shared by both
// backends so they measure and resolve the same thing: every segment between neighbouring string
// particles is a capsule of the string radius; the balloons' spheres are binned by centre into a
// dense uniform grid rebuilt from the current poses. A string never collides with its own
// balloon's spheres (it is tied to them: its knot sits on the small sphere).
//
// Two uses: the measure (deepest penetration, in string radii, for StepStats) and the push
// (position projection of the string particles out of the spheres, a few Gauss-Seidel sweeps,
// then the approach velocity relative to the sphere taken away; the momentum that takes, at the
// string's physical mass, is handed back to the balloon as the reaction).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/common.hpp>

#include "scene_spec.hpp"

namespace lahaut::string_capsules {

enum class Collide { kNone, kBalloons, kAll };
// strings.collide's value (validated: "none", "balloons", "all").
Collide collide_of(const StringSpec& spec);

// The measure over a run's steps. Under "none" nothing else needs the capsules, and on `film`
// (10,297 strings through a packed canopy) measuring them all costs about 15 times the step, so
// the measure rolls: every kEvery-th step indexes the spheres and measures the strings s with
// s % slots() equal to that step's slot, and the figure is the deepest of the last slots() such
// steps'. slots() is kWindow / kEvery (every string within kWindow steps, 2 s at 60 Hz) until a
// slot would hold more than kBudget strings; beyond, the window grows with the count so that a
// measuring step reads at most kBudget strings (`stress`'s 125,000 strings: every string
// within about 21 s, at what `film` pays). Indexing the spheres costs about what measuring a
// 120th of `film`'s strings does, so it is done a kEvery-th as often. That holds from the first
// step on: a run shorter than the window has measured that share of the strings. A scene of at
// most kWindow strings measures them all every step. Under "balloons" and "all" the push reads
// the same grid anyway: every string, every step.
class RollingMeasure {
 public:
  static constexpr int kWindow = 120;
  static constexpr int kEvery = 4;
  static constexpr int kBudget = 400;
  // Slots for a scene of `strings` strings (the window is slots * kEvery steps).
  static int slots_for(int strings) { return std::max(kWindow / kEvery, (strings + kBudget - 1) / kBudget); }
  void reset() { std::fill(slots_.begin(), slots_.end(), 0.0); }
  // Whether this step measures (then due() and add(), and end() in any case).
  bool begin(Collide mode, int64_t step, int strings) {
    const size_t want = static_cast<size_t>(slots_for(strings));
    if (slots_.size() != want) slots_.resize(want, 0.0);  // what was found stays till overwritten
    all_ = mode != Collide::kNone || strings <= kWindow;
    measuring_ = all_ || step % kEvery == 0;
    slot_ = static_cast<int>(step / kEvery % static_cast<int64_t>(want));
    deepest_ = 0.0;
    return measuring_;
  }
  int slots() const { return static_cast<int>(slots_.size()); }
  bool due(int s) const { return all_ || s % slots() == slot_; }
  void add(double depth) { deepest_ = std::max(deepest_, depth); }
  // The deepest over the window.
  double end() {
    if (all_) std::fill(slots_.begin(), slots_.end(), deepest_);
    else if (measuring_) slots_[slot_] = deepest_;
    return *std::max_element(slots_.begin(), slots_.end());
  }

 private:
  std::vector<double> slots_ = std::vector<double>(kWindow / kEvery, 0.0);
  double deepest_ = 0.0;
  int slot_ = 0;
  bool all_ = true, measuring_ = true;
};

struct Sphere {
  Vec3 c;
  double r;
  int32_t owner;  // the balloon (its string's index); the string of that index passes through it
  Vec3 v;         // the sphere's velocity: the push removes approach relative to it
};

class SphereIndex {
 public:
  // Bins the spheres (copied) for capsules of radius `string_radius`.
  void build(std::span<const Sphere> spheres, double string_radius);
  bool empty() const { return spheres_.empty(); }
  const std::vector<Sphere>& spheres() const { return spheres_; }
  // f(sphere index) for every sphere that may come within string_radius of segment [a, b]
  // (each at most once per call unless the segment is longer than a cell: then per piece).
  template <class F>
  void near_segment(const Vec3& a, const Vec3& b, F&& f) const;

 private:
  template <class F>
  void near_piece(const Vec3& p, const Vec3& q, F&& f) const;
  std::vector<Sphere> spheres_;  // in cell order
  std::vector<uint32_t> start_;  // cell -> first sphere (counting sort), one past the last cell
  std::vector<uint32_t> cell_of_, fill_;  // build()'s scratch
  Vec3 lo_{0.0};
  double inv_cell_ = 1.0, cell_ = 1.0, pad_ = 0.0;
  int dim_[3] = {0, 0, 0};
};

// Deepest penetration of polyline x[0..n) (capsules of radius r) into a sphere not owned by
// `owner`, in units of r (0 when none touches).
double polyline_penetration(const SphereIndex& index, const Vec3* x, int n, int32_t owner, double r);

// What push_polyline did.
struct PushResult {
  int contacts = 0;       // capsule-sphere contacts resolved (over all sweeps)
};

// Pushes polyline x[0..n) (capsules of radius r) out of the spheres not owned by `owner`:
// `sweeps` Gauss-Seidel sweeps of position projection, the particles weighted by inv_mass[k]
// (0: pinned, never moved); then every particle in contact loses its velocity towards the
// sphere (relative to the sphere's). reaction[owner of the sphere] -= particle_mass * that
// change (the momentum the string took from the balloon) when reaction is not empty.
PushResult push_polyline(const SphereIndex& index, Vec3* x, Vec3* v, const double* inv_mass, int n,
                         int32_t owner, double r, int sweeps, double particle_mass,
                         std::span<Vec3> reaction);

// Pushes the particles of x[0..n) out of the house box (base centre, size) inflated by r, each
// to the nearest face, and takes away their velocity into it (relative to house_v). Pinned
// particles (inv_mass 0) stay. Returns how many it moved.
int push_out_of_box(Vec3* x, Vec3* v, const double* inv_mass, int n, const Vec3& base, const Vec3& size,
                    const Vec3& house_v, double r);

// Segment-segment: pushes polylines a and b (capsules of radius r) apart where they come closer
// than 2r, weighted by inverse masses (one sweep); returns the contacts resolved.
int push_polylines_apart(Vec3* xa, const double* wa, int na, Vec3* xb, const double* wb, int nb,
                         double r);

// ---- inline ----

template <class F>
void SphereIndex::near_piece(const Vec3& p, const Vec3& q, F&& f) const {
  // The cells of the piece's box grown by the reach, less those whose centre is farther from the
  // piece than the reach plus half a cell diagonal (no sphere centred in them can reach it).
  const Vec3 lo = glm::min(p, q), hi = glm::max(p, q);
  int a[3], b[3];
  for (int k = 0; k < 3; ++k) {
    const double l = (lo[k] - pad_ - lo_[k]) * inv_cell_, h = (hi[k] + pad_ - lo_[k]) * inv_cell_;
    if (h < 0.0 || l >= dim_[k]) return;
    a[k] = l < 0.0 ? 0 : static_cast<int>(l);
    b[k] = h >= dim_[k] ? dim_[k] - 1 : static_cast<int>(h);
  }
  const Vec3 d = q - p;
  const double l2 = d.x * d.x + d.y * d.y + d.z * d.z;
  const double keep = pad_ + 0.8660254037844386 * cell_;
  for (int x = a[0]; x <= b[0]; ++x)
    for (int y = a[1]; y <= b[1]; ++y) {
      const size_t row = (static_cast<size_t>(x) * dim_[1] + y) * dim_[2];
      for (int z = a[2]; z <= b[2]; ++z) {
        const uint32_t i0 = start_[row + z], e = start_[row + z + 1];
        if (i0 == e) continue;
        const Vec3 c = lo_ + Vec3{x + 0.5, y + 0.5, z + 0.5} * cell_;
        const double t = l2 > 0.0 ? std::clamp(((c.x - p.x) * d.x + (c.y - p.y) * d.y + (c.z - p.z) * d.z) / l2, 0.0, 1.0) : 0.0;
        const Vec3 o = p + t * d - c;
        if (o.x * o.x + o.y * o.y + o.z * o.z > keep * keep) continue;
        for (uint32_t i = i0; i < e; ++i) f(static_cast<int>(i));
      }
    }
}

template <class F>
void SphereIndex::near_segment(const Vec3& a, const Vec3& b, F&& f) const {
  if (spheres_.empty()) return;
  const Vec3 d = b - a;
  const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  const int pieces = len <= cell_ ? 1 : static_cast<int>(len / cell_) + 1;
  Vec3 p = a;
  for (int k = 1; k <= pieces; ++k) {
    const Vec3 q = k == pieces ? b : a + d * (static_cast<double>(k) / pieces);
    near_piece(p, q, f);
    p = q;
  }
}

}  // namespace lahaut::string_capsules
