// ContactSolver: balloon-balloon contacts between the two spheres of every balloon and those of
// the others. The broad phase (SpatialHash) runs once per substep with a margin; the narrow phase
// then resolves velocities (an equal and opposite impulse per touching pair: momentum kept,
// kinetic energy never increased) and positions (overlap split half and half, Gauss-Seidel).
// Position corrections never feed back into velocities, so initial overlaps do not become energy.
#pragma once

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
  // Sphere centres at the balloons' current positions and axes, and the candidate pairs (spheres
  // of different balloons closer than `margin` beyond touching).
  void prepare(const BalloonSet& b, double margin);
  // One Gauss-Seidel sweep over touching pairs: removes the approaching normal velocity, with
  // restitution e in [0, 1] (equal masses: the impulse is split equally).
  void solve_velocities(BalloonSet& b, double restitution) const;
  // One Gauss-Seidel sweep of position projection: each overlap split half and half.
  void project_positions(BalloonSet& b) const;
  // Overlaps of the candidate pairs at the balloons' current positions and axes.
  ContactMeasure measure(const BalloonSet& b) const;
  int candidates() const { return static_cast<int>(pairs_.size()); }

  // Pairs closer than this fraction of the smaller radius count as touching.
  static constexpr double kTouchTolerance = 0.01;

 private:
  SpatialHash grid_;
  std::vector<Vec3> centre_;  // sphere 2i: big sphere of balloon i, 2i+1: its small sphere
  std::vector<Vec3> local_;   // sphere centre minus its balloon's p, fixed during a substep
  std::vector<double> radius_;
  std::vector<SpherePair> pairs_;
};

}  // namespace lahaut::custom
