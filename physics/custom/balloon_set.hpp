// BalloonSet: the live balloons as parallel arrays (structure of arrays), kept in the order they
// were attached, so "release the most recent" is the last attached one and nothing depends on
// memory addresses. Each balloon is a big sphere (centre p) and a smaller one `offset` below it
// along the axis u (attached balloons lean along their string, free ones float upright); the
// string is tied at the knot, below the small sphere. BalloonSolver steps them.
#pragma once

#include <cstdint>
#include <vector>

#include "balloon_factory.hpp"
#include "scene_spec.hpp"

namespace lahaut::custom {

class BalloonSet {
 public:
  // Empties the set and reserves room for `capacity` balloons, so no step allocates.
  void reset(int capacity);
  // Appends an attached balloon, its axis pointing from the anchor; false when full.
  bool add(const BalloonInit& b, const Vec3& house_p);
  void release(int i);
  // Keeps balloon i where keep[i] != 0, preserving order.
  void compact(const std::vector<uint8_t>& keep);

  int size() const { return static_cast<int>(p.size()); }
  int capacity() const { return capacity_; }
  int attached_count() const;
  // The attached balloons' lift factors added up (forces::balloon_lift_factor; their count when
  // canopy.size_by_height is off).
  double attached_lift_units(const SceneSpec& spec) const;
  int last_attached() const;  // -1 when none is attached

  Vec3 anchor_world(int i, const Vec3& house_p) const { return house_p + anchor[i]; }
  Vec3 small_centre(int i) const { return p[i] - u[i] * offset[i]; }
  Vec3 knot(int i) const { return p[i] - u[i] * (offset[i] + small_radius[i]); }

  std::vector<Vec3> p, v, u;
  std::vector<Vec3> anchor;  // attachment point, house frame
  std::vector<Vec3> color;
  std::vector<double> radius, small_radius, offset, length, reach;
  std::vector<double> free_age;  // seconds since release
  std::vector<uint8_t> attached;

 private:
  int capacity_ = 0;
};

}  // namespace lahaut::custom
