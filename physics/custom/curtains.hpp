// CurtainSet: the cloths hanging in the house's windows, the original's mass-spring model.
// Each is a rows x cols particle grid of its own width and height (CurtainSpec::size_of) hung
// from a rod (along x, in the house frame) in the x-y plane, its top row pinned to the rod;
// structural, shear (diagonal) and bending (two apart) springs keep their initial lengths.
// Gravity of their own, drag -mu v, and the wind pressure S (w . n) n with w = air wind - house
// velocity. Semi-implicit Euler, substeps <= max_substep.
#pragma once

#include <cstdint>
#include <vector>

#include "scene_spec.hpp"

namespace lahaut::custom {

class CurtainSet {
 public:
  // Grids of at least 2 x 2; curtain i hangs from rods[i] (cycling when there are fewer rods).
  void build(const CurtainSpec& spec, const Vec3& house_p);
  // Stiffnesses, damping, wind scale and gravity.
  void set_params(const CurtainSpec& spec);
  // Advances by dt while the house goes from p0 to p1 (straight, at constant speed).
  void step(double dt, const Vec3& house_p0, const Vec3& house_p1, const Vec3& wind);

  int count() const { return count_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int per_curtain() const { return rows_ * cols_; }
  double particle_mass() const { return params_.particle_mass; }
  // Where particle (0, col) of curtain c is pinned, for a house at house_p.
  Vec3 pin(int c, int col, const Vec3& house_p) const;
  const Vec3* points(int c) const { return x.data() + static_cast<size_t>(c) * per_curtain(); }
  // Curtain c's [width, height] at rest.
  Vec2 size(int c) const { return size_[c]; }

  // Curtain c's particle (r, k) is [c * rows * cols + r * cols + k].
  std::vector<Vec3> x, v;

  struct Spring {
    int32_t i, j;  // within one curtain
    double rest;
    uint8_t kind;  // 0 structural, 1 shear, 2 bending
  };
  // Curtain c's springs: one topology for all, rest lengths of its own size.
  const std::vector<Spring>& springs(int c) const { return springs_[c]; }

 private:
  void substep(double h, const Vec3& house_p, const Vec3& house_v, const Vec3& wind);

  CurtainSpec params_;
  int count_ = 0, rows_ = 0, cols_ = 0;
  std::vector<Vec3> rod_;
  std::vector<Vec2> size_;  // [width, height] per curtain
  std::vector<std::vector<Spring>> springs_;  // per curtain
  std::vector<Vec3> f_;
};

}  // namespace lahaut::custom
