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
  // Indices into a part, [0, count): the buffer only grows (no clearing on every sweep).
  struct Indices {
    std::vector<uint32_t> at;
    uint32_t count = 0;
    uint32_t* room(size_t n) {
      if (at.size() < n) at.resize(n);
      return at.data();
    }
    const uint32_t* begin() const { return at.data(); }
    const uint32_t* end() const { return at.data() + count; }
  };
  struct Pair {
    int32_t a, b;  // slots, a < b
    double rr;     // sum of the two spheres' radii
    double touch;  // closer than this counts as touching: rr + kTouchTolerance * smaller radius
  };

  // Pairs come in three groups: both slots below the split (0), both at or above it (1), and
  // across it (2). Groups 0 and 1 touch disjoint slots, so two threads may sweep them at once;
  // one thread sweeps 0, 1, 2 in turn, the same order.
  static constexpr int kGroups = 3;

  // Every pair of spheres of different slots closer than r_a + r_b + margin. Sphere 2s is slot
  // s's big sphere (centre p[s], radius big[s]), 2s + 1 its small one (p[s] + ls[s], small[s]).
  // Split at slots / 2.
  void build(int slots, const Vec3* p, const Vec3* ls, const double* big, const double* small,
             double margin);
  // The same from pairs found already (sphere indices as above, a < b).
  void assign(int slots, int split, const std::vector<SpherePair>& found, const double* big,
              const double* small);
  void clear();

  // One Gauss-Seidel sweep of a group over touching pairs: removes the approaching normal
  // velocity with restitution e in [0, 1]. Only the pairs measure() found touching, when the
  // positions have not changed since (it is called right before, in a step of one substep):
  // the same pairs.
  void solve_velocities(int group, Vec3* p, Vec3* v, const Vec3* ls, double restitution) const;
  // One Gauss-Seidel sweep of a group's position projection (overlap split half and half),
  // removing the approach up to depth / h where one of the two is tethered (see the header
  // comment). The first sweep of a substep visits every candidate and notes those within
  // kNearShell of touching; the others visit only those (a pair further apart would need its
  // balloons to move more in a sweep than overlaps ever are deep; the measure still looks at
  // all). Returns whether a pair it projected was deeper than kDeepShell (before its projection).
  bool project_positions(int group, Vec3* p, Vec3* v, const Vec3* ls, const uint8_t* tethered,
                         double h, bool first = true) const;
  // A group's overlaps at the current positions; remembers which pairs touch.
  ContactMeasure measure(int group, const Vec3* p, const Vec3* ls, const double* big,
                         const double* small) const;
  // The positions moved since measure(): forget which pairs touch.
  void positions_changed() const {
    for (auto& g : groups_) g.touching_valid = false;
  }

  int size() const;
  // Part k of group g: spheres (k >> 1) of a against (k & 1) of b, 0 big, 1 small.
  const std::vector<Pair>& part(int g, int k) const { return groups_[g].parts[k]; }

  // Pairs closer than this fraction of the smaller radius count as touching.
  static constexpr double kTouchTolerance = 0.01;
  // The later projection sweeps of a substep look at pairs within this fraction of their
  // touching distance (at the first sweep).
  static constexpr double kNearShell = 0.02;
  // A pair closer than this fraction of its contact distance, squared (0.98^2: an overlap of 2%
  // of the two radii, 4% of one of two equal balloons), is deep: the solver sweeps again.
  static constexpr double kDeepShell = 0.98 * 0.98;

 private:
  struct Group {
    std::array<std::vector<Pair>, 4> parts;  // sorted by first slot
    // Pairs of each part that measure() found touching, while valid; near touching at the
    // substep's first projection sweep.
    mutable std::array<Indices, 4> touching, near;
    mutable bool touching_valid = false;
  };
  SpatialHash grid_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
  std::vector<SpherePair> found_;
  std::vector<uint32_t> count_;  // counting sort
  std::vector<Pair> sorted_;
  std::array<Group, kGroups> groups_;
};

}  // namespace lahaut::custom
