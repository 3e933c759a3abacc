// ContactSolver: balloon-balloon contacts between the two spheres of every balloon and those of
// the others.
//
// Broad phase: a Verlet list. SpatialHash finds every sphere pair closer than touching plus a
// skin; the list is kept across substeps until some sphere has moved, relative to the house,
// far enough that a pair left out could touch (the canopy rides with the house, so a flying
// canopy at rest never rebuilds it). Between rebuilds a substep costs O(pairs), not a hash.
//
// Narrow phase, Gauss-Seidel over the candidate pairs:
//  - velocities: an equal and opposite impulse per touching pair removes the approaching normal
//    velocity, with restitution (momentum kept, kinetic energy never increased);
//  - positions: each overlap split half and half. The projection also takes away the approach
//    that made the overlap, up to the pair's own approaching speed (an inelastic impulse, never
//    more), so that a resting pile keeps velocities that match how it really moves: without it
//    a buoyant pile creeps into itself at terminal speed while projection hides the overlap.
//    Pairs that were not approaching get no velocity, so initial overlaps never become energy.
#pragma once

#include <cstdint>
#include <vector>

#include "custom/balloon_set.hpp"
#include "custom/spatial_hash.hpp"

namespace lahaut::custom {

struct ContactMeasure {
  double max_penetration = 0.0;
  double max_penetration_ratio = 0.0;  // depth / radius of the smaller sphere
  int contacts = 0;                    // sphere pairs touching or overlapping
};

class ContactSolver {
 public:
  // Refreshes the spheres' offsets from the balloons' axes and makes sure the candidate list
  // holds every pair of spheres (of different balloons) that can touch during a substep of
  // length h: rebuilt when the balloons changed (invalidate) or moved too far since the last
  // build, relative to house_p.
  void prepare(const BalloonSet& b, const Vec3& house_p, double h);
  // The balloon set changed (added, released, removed, teleported by a tool): rebuild next time.
  void invalidate() { valid_ = false; }
  // One Gauss-Seidel sweep over touching pairs: removes the approaching normal velocity, with
  // restitution e in [0, 1] (equal masses: the impulse is split equally).
  void solve_velocities(BalloonSet& b, double restitution) const;
  // One Gauss-Seidel sweep of position projection: each overlap split half and half, and the
  // pair's approach removed up to overlap / h (see the header comment).
  void project_positions(BalloonSet& b, double h) const;
  // Overlaps of the candidate pairs at the balloons' current positions and axes.
  ContactMeasure measure(const BalloonSet& b) const;

  int candidates() const { return static_cast<int>(pairs_.size()); }
  int64_t rebuilds() const { return rebuilds_; }

  // Pairs closer than this fraction of the smaller radius count as touching.
  static constexpr double kTouchTolerance = 0.01;
  // The Verlet skin, in radii of the largest balloon: wider keeps the list longer but longer.
  static constexpr double kSkin = 0.3;

 private:
  struct Pair {
    int32_t a, b;  // spheres, a < b; sphere 2i is balloon i's big one, 2i + 1 its small one
    double rr;     // sum of the radii
  };
  void rebuild(const BalloonSet& b, const Vec3& house_p, double margin);

  SpatialHash grid_;
  std::vector<Vec3> centre_;  // sphere centres, for the broad phase
  std::vector<Vec3> local_;   // sphere centre minus its balloon's p, fixed during a substep
  std::vector<double> radius_;
  std::vector<SpherePair> found_;
  std::vector<Pair> pairs_;
  std::vector<Vec3> built_;  // sphere centres relative to the house when the list was built
  double allowed_ = 0.0;     // how far a sphere may move from built_ before the list is stale
  bool valid_ = false;
  int64_t rebuilds_ = 0;
};

}  // namespace lahaut::custom
