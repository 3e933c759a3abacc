// Balloon-balloon contacts: the candidate list of sphere pairs and the Gauss-Seidel kernels that
// run over it. They work on the solver's slot arrays (see balloon_solver.hpp): balloon slots in
// spatial order, each a big sphere centred at p[s] and a small one at p[s] + ls[s].
//
// The list is a Verlet list: BalloonSolver builds it with a skin and keeps it while no sphere
// has moved far enough for a pair left out to touch. It is split by which spheres meet (big-big,
// big-small, small-big, small-small) so that each kernel loads only the offsets it needs, and
// each part is sorted by its first slot: the sweep walks memory in order (slots are in spatial
// order, so the second slot is close by too). Interleaving far-apart stretches, so that
// consecutive pairs rarely share a balloon, measured slower: locality wins over latency here.
//
// Narrow phase:
//  - velocities: an equal and opposite impulse per touching pair removes the approaching normal
//    velocity, with restitution (momentum kept, kinetic energy never increased);
//  - positions: each overlap split half and half. The projection also takes away the approach
//    that made the overlap, up to the pair's own approaching speed (an inelastic impulse, never
//    more): pairs that were not approaching get no velocity, so initial overlaps never become
//    energy. Two free balloons are left to the velocity sweep, so that their collisions keep
//    their restitution and their momentum exactly.
#pragma once

#include <array>
#include <cstdint>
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
    int32_t a, b;  // slots, a < b
    double rr;     // sum of the two spheres' radii
    double touch;  // closer than this counts as touching: rr + kTouchTolerance * smaller radius
  };

  // Every pair of spheres of different slots closer than r_a + r_b + margin. Sphere 2s is slot
  // s's big sphere (centre p[s], radius big[s]), 2s + 1 its small one (p[s] + ls[s], small[s]).
  void build(int slots, const Vec3* p, const Vec3* ls, const double* big, const double* small,
             double margin);
  // The same from pairs found already (sphere indices as above, a < b).
  void assign(int slots, const std::vector<SpherePair>& found, const double* big, const double* small);
  void clear();

  // One Gauss-Seidel sweep over touching pairs: removes the approaching normal velocity with
  // restitution e in [0, 1]. Only the pairs measure() found touching, when the positions have not
  // changed since (it is called right before, in a step of one substep): the same pairs.
  void solve_velocities(Vec3* p, Vec3* v, const Vec3* ls, double restitution) const;
  // One Gauss-Seidel sweep of position projection (overlap split half and half), removing the
  // approach up to depth / h where one of the two is tethered (see the header comment).
  void project_positions(Vec3* p, Vec3* v, const Vec3* ls, const uint8_t* tethered, double h) const;
  // Overlaps at the current positions; remembers which pairs touch.
  ContactMeasure measure(const Vec3* p, const Vec3* ls, const double* big, const double* small) const;
  // The positions moved since measure(): forget which pairs touch.
  void positions_changed() const { touching_valid_ = false; }

  int size() const;
  // Part k: spheres (k >> 1) of a against (k & 1) of b, 0 big, 1 small.
  const std::vector<Pair>& part(int k) const { return parts_[k]; }

  // Pairs closer than this fraction of the smaller radius count as touching.
  static constexpr double kTouchTolerance = 0.01;

 private:
  SpatialHash grid_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
  std::vector<SpherePair> found_;
  std::vector<uint32_t> count_;  // counting sort
  std::array<std::vector<Pair>, 4> parts_;  // in sweep order
  std::vector<Pair> sorted_;
  // Pairs of each part that measure() found touching, while valid.
  mutable std::array<std::vector<uint32_t>, 4> touching_;
  mutable bool touching_valid_ = false;
};

}  // namespace lahaut::custom
