// Balloon-balloon contacts: the Verlet list of candidate sphere pairs and the Gauss-Seidel
// kernels that run over it. They work on the solver's slot arrays (see balloon_solver.hpp):
// balloon slots in spatial order, two spheres per slot (2s the big one, 2s + 1 the small one,
// centred at p[s] + loc[2s + k]).
//
// Broad phase: a Verlet list. SpatialHash finds every sphere pair closer than touching plus a
// skin; the list is kept across substeps and steps until some sphere has moved, relative to the
// house, far enough that a pair left out could touch (the canopy rides with the house, so a
// canopy at rest never rebuilds it). Pairs are kept sorted by their first slot, so that a sweep
// walks the slots in order.
//
// Narrow phase:
//  - velocities: an equal and opposite impulse per touching pair removes the approaching normal
//    velocity, with restitution (momentum kept, kinetic energy never increased), and Coulomb
//    friction takes away relative sliding up to kFriction times that impulse (latex grips);
//  - positions: each overlap split half and half. The projection also takes away the approach
//    that made the overlap, up to the pair's own approaching speed (an inelastic impulse, never
//    more, with its friction), so that a resting pile keeps velocities that match how it really
//    moves: without it a buoyant pile creeps into itself at terminal speed while projection
//    hides the overlap. Pairs that were not approaching get no velocity, so initial overlaps
//    never become energy.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "custom/spatial_hash.hpp"
#include "scene_spec.hpp"

namespace lahaut::custom {

struct ContactMeasure {
  double max_penetration = 0.0;
  double max_penetration_ratio = 0.0;  // depth / radius of the smaller sphere
  int contacts = 0;                    // sphere pairs touching or overlapping
};

class ContactList {
 public:
  struct Pair {
    int32_t a, b;  // spheres, a < b, of different slots
    double rr;     // sum of the radii
    double touch;  // closer than this counts as touching (rr plus kTouchTolerance of the smaller)
  };

  // Every pair of spheres of different slots closer than r_a + r_b + margin. centres and radii
  // are per sphere (2 per slot).
  void build(const std::vector<Vec3>& centres, const std::vector<double>& radii, double margin);
  void clear() { pairs_.clear(); }

  // One Gauss-Seidel sweep over touching pairs: removes the approaching normal velocity with
  // restitution e in [0, 1], and sliding up to the friction bound.
  void solve_velocities(Vec3* p, Vec3* v, const Vec3* loc, double restitution) const;
  // One Gauss-Seidel sweep of position projection (overlap split half and half), removing the
  // approach up to depth / h (see the header comment).
  void project_positions(Vec3* p, Vec3* v, const Vec3* loc, double h) const;
  // Overlaps at the given centres offsets.
  ContactMeasure measure(const Vec3* p, const Vec3* loc, const double* radii) const;

  const std::vector<Pair>& pairs() const { return pairs_; }
  int size() const { return static_cast<int>(pairs_.size()); }

  // Pairs closer than this fraction of the smaller radius count as touching.
  static constexpr double kTouchTolerance = 0.01;
  // Coulomb friction between balloons (latex on latex grips; it also stops the slow sliding of
  // balloons jammed in a pile, which would otherwise keep them from ever coming to rest).
  static inline double kFriction = getenv("FRIC") ? atof(getenv("FRIC")) : 0.5;

 private:
  SpatialHash grid_;
  std::vector<SpherePair> found_;
  std::vector<uint32_t> count_;
  std::vector<Pair> pairs_;
};

}  // namespace lahaut::custom
