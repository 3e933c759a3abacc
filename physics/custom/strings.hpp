// StringSet: one string per balloon, N particles joined by zero-rest-length springs, the first
// at the anchor, the last at the balloon's knot. Integrated with backward Euler: zero-rest-length
// springs are linear, so each axis is one constant tridiagonal system, factored once; the step is
// unconditionally stable at any stiffness and step (the original's explicit strings diverged).
// A string at rest collapses to its two ends (sleeps) and re-expands when disturbed. A released
// string hangs from its balloon's knot as an inextensible chain of its own length.
#pragma once

#include <cstdint>
#include <vector>

#include "custom/balloon_set.hpp"
#include "custom/house.hpp"
#include "custom/tridiagonal.hpp"
#include "custom/worker.hpp"
#include "scene_spec.hpp"

namespace lahaut::custom {

class StringSet {
 public:
  // Empties the set; strings of spec.particles particles (at least 2), room for `capacity`.
  void reset(const StringSpec& spec, int capacity);
  // Stiffness, damping, mass and sleep thresholds; refactors at the next step.
  void set_params(const StringSpec& spec);
  // A new awake string, straight from the anchor to the knot, velocities interpolated.
  void add(const Vec3& anchor, const Vec3& knot, const Vec3& anchor_v, const Vec3& knot_v);
  // The balloon was released: the first particle is no longer pinned (wakes it first), and the
  // string hangs from the knot as an inextensible chain (step_hanging).
  void release(int s, const Vec3& anchor, const Vec3& anchor_v, const Vec3& knot,
               const Vec3& knot_v);
  void compact(const std::vector<uint8_t>& keep);
  // A sleeping string re-expanded straight between its ends (string collisions wake one whose
  // chord a balloon entered); its interior rides with the anchor.
  void wake(int s, const Vec3& anchor_v, const Vec3& knot_v);
  // Something outside the step moved particles (the string collisions): figures() recomputes.
  void moved() { figures_fresh_ = false; }
  const StringSpec& params() const { return params_; }

  // One backward-Euler step of length h, after the house and the balloons made theirs:
  // string s belongs to balloon s.
  void step(double h, const Vec3& gravity, const HouseState& house, const BalloonSet& balloons);

  // The second thread to share the awake strings with (nullptr: none). Not owned.
  void set_worker(Worker* worker) { worker_ = worker; }

  // What a step leaves: sums and maxima over the particles that are current (all of an awake
  // string, the two ends of a sleeping one), for the kinetic energy and the divergence check.
  struct Figures {
    double awake_v2 = 0.0;  // sum of |v|^2 over the awake strings' particles
    double v2_sum = 0.0, v2_max = 0.0, x2_sum = 0.0, x2_max = 0.0;  // every current particle
    int asleep = 0;
    void add(const Vec3& x, const Vec3& v) {
      const double v2 = v.x * v.x + v.y * v.y + v.z * v.z, x2 = x.x * x.x + x.y * x.y + x.z * x.z;
      v2_sum += v2, x2_sum += x2;
      v2_max = v2 > v2_max ? v2 : v2_max, x2_max = x2 > x2_max ? x2 : x2_max;
    }
    void merge(const Figures& o) {
      awake_v2 += o.awake_v2, v2_sum += o.v2_sum, x2_sum += o.x2_sum, asleep += o.asleep;
      v2_max = o.v2_max > v2_max ? o.v2_max : v2_max, x2_max = o.x2_max > x2_max ? o.x2_max : x2_max;
    }
  };
  // The last step's figures, measured while it stepped (no second pass over the particles);
  // computed now if nothing has stepped since the strings changed.
  Figures figures() const;

  int size() const { return static_cast<int>(awake.size()); }
  int particles() const { return n_; }
  int awake_count() const;
  Vec3* points(int s) { return x.data() + static_cast<size_t>(s) * n_; }
  const Vec3* points(int s) const { return x.data() + static_cast<size_t>(s) * n_; }
  const Vec3* velocities(int s) const { return v.data() + static_cast<size_t>(s) * n_; }

  // Wake thresholds: the ends moved this fraction of the string length apart from where they
  // were when it fell asleep, the anchor accelerates faster than this fraction of |g|, or the
  // knot moves faster than kWakeSpeed times the sleep speed. The gap between falling asleep and
  // waking (hysteresis) keeps a balloon that jiggles by a hair in a packed bunch from waking its
  // string every other second; anything that really moves it crosses the shift first.
  static constexpr double kWakeShift = 0.01;
  static constexpr double kWakeAccel = 0.025;
  static constexpr double kWakeSpeed = 10.0;
  // Awake strings solved together (their tridiagonal recurrences interleaved).
  static constexpr int kBatch = 4;

  // Particle k of string s is [s * particles() + k]. A sleeping string keeps only its ends current.
  std::vector<Vec3> x, v;
  std::vector<uint8_t> awake, free_end;  // free_end: first particle free (balloon released)
  std::vector<double> awake_time;        // seconds since it was created or last woke
  std::vector<Vec3> sleep_rel;           // knot - anchor when it fell asleep

 private:
  void refactor(double h);
  void step_pinned(const int* ids, int count, double h, const Vec3& gravity, const HouseState& house,
                   const BalloonSet& balloons, Vec3* rhs, Figures& fig);
  void step_hanging(int s, double h, const Vec3& gravity, const BalloonSet& balloons, Figures& fig);
  void expand(int s, const Vec3& anchor, const Vec3& anchor_v, const Vec3& knot,
              const Vec3& knot_v);

  int n_ = 2;
  int capacity_ = 0;
  StringSpec params_;
  double factored_h_ = -1.0;
  TridiagonalFactor pinned_;   // both ends known (Dirichlet): unknowns 1 .. N-2
  std::vector<Vec3> rhs_, rhs2_;  // scratch of the two threads
  Worker* worker_ = nullptr;
  std::vector<int> batch_;  // awake pinned strings of this step
  std::vector<double> arc_;  // release()'s scratch
  std::vector<Vec3> resample_x_, resample_v_;
  Figures figures_;
  bool figures_fresh_ = false;
};

}  // namespace lahaut::custom
