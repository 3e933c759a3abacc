// A coarse, two-level sphere bound of the balloon canopy for the birds' look-ahead rays:
// balloons are binned into cells, each cell bounded by one sphere, cells grouped under coarser
// spheres, all under one root. A ray costs a handful of sphere tests however many balloons fly.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "anim/geometry.hpp"

namespace lahaut::anim {

class CanopyBound {
 public:
  // cell: side of a leaf cell; leaves are grouped by `group` x `group` x `group`.
  void build(std::span<const Sphere> balloons, float cell, int group = 4);

  // Nearest hit within t_max of origin + t dir (dir unit): its distance and the centre of the
  // leaf sphere it hit (to steer away from).
  bool ray(const glm::vec3& origin, const glm::vec3& dir, float t_max, float inflate, float& t_hit,
           glm::vec3& centre) const;

  bool empty() const { return leaves_.empty(); }
  std::span<const Sphere> leaves() const { return leaves_; }
  const Sphere& root() const { return root_; }

 private:
  struct Group {
    Sphere bound;
    uint32_t first, last;  // leaves_[first .. last)
  };
  static Sphere enclose(std::span<const Sphere> spheres);

  Sphere root_;
  std::vector<Group> groups_;
  std::vector<Sphere> leaves_;
  // scratch, kept between builds
  std::vector<uint64_t> keys_;  // (group key, leaf key, balloon index) packed for sorting
  std::vector<uint64_t> sorted_;  // the sort's other buffer
  std::vector<Sphere> members_;
};

}  // namespace lahaut::anim
