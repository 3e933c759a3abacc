// CanopyShape: the art-directed canopy's closed mesh (CanopySpec: triangles the app loaded, or a
// built-in shape's, canopy_builtin_shapes.hpp; its size and offset above the strings' anchor) as a solid in the house frame. It answers two
// questions: is a point inside (the layout fills only inside spots; the tests count balloons in
// it), and where is the nearest point inside (the shaper force of canopy_shaper.hpp pulls toward
// it). Both are answered from grids built once here, so a step pays a lookup per balloon:
// - inside: rays along x through a grid of (y, z) columns, each column keeping the sorted x of
//   its crossings with the mesh; a point is inside when an odd number lie below its x (exact
//   along the column's line, so to within a column of the surface);
// - nearest inside: a voxel grid over the shape's bounds and a margin, every voxel outside the
//   shape's core (half a balloon's radius in from its surface) holding the nearest core voxel's
//   centre (propagated outward from the core).
// The mesh is checked first: closed (every edge in exactly two triangles, once each way round)
// and with volume; a mesh that is not throws SceneError naming canopy.shape.
#pragma once

#include <cstdint>
#include <vector>

#include "scene_spec.hpp"

namespace lahaut {

class CanopyShape {
 public:
  // Throws SceneError ("canopy.shape FILE: ...") for an open or non-manifold mesh, one with no
  // volume, or no mesh loaded at all.
  explicit CanopyShape(const SceneSpec& spec);

  // House frame (relative to house.position), as the anchors are.
  bool contains(const Vec3& p) const;
  // True when p's voxel is in the shape's core (inside, half the smallest balloon's radius or
  // more from the surface); then nearest_inside(p) is p.
  bool voxel_inside(const Vec3& p) const;
  // p when its voxel is in the core, else the centre of the nearest core voxel (p clamped to the
  // voxel grid first: far away, the nearest from the grid's edge).
  Vec3 nearest_inside(const Vec3& p) const;
  // The shaper's target: p in a core voxel; else nearest_inside's blended between the voxels
  // around p (trilinear over their centres' targets), so that it moves continuously with p.
  Vec3 pull_target(const Vec3& p) const;

  const Vec3& lo() const { return lo_; }  // bounds, house frame
  const Vec3& hi() const { return hi_; }
  double volume() const { return volume_; }  // of the placed shape
  // Mesh corners, house frame: the tests' outline is measured against them.
  const std::vector<Vec3>& corners() const { return corners_; }

  // Columns across the larger of the (y, z) extents, and voxels along the largest extent: fine
  // enough that a balloon of the film (a 50th of its canopy) sees the surface within a radius.
  static constexpr int kColumns = 160;
  static constexpr int kVoxels = 96;

 private:
  void build_columns(const std::vector<Vec3>& tri);
  void build_field(double margin);
  std::vector<double> propagate(const std::vector<uint8_t>& seed);
  Vec3 centre(int voxel) const;
  int voxel(const Vec3& p) const;

  Vec3 lo_{0.0}, hi_{0.0};
  double volume_ = 0.0;
  std::vector<Vec3> corners_;
  // Columns: (y, z) cells of column_step_, crossings of cell (j, k) in xs_[start_[j * nz_ + k] ..].
  double column_step_ = 1.0;
  int ny_ = 1, nz_ = 1;
  std::vector<int> start_;
  std::vector<double> xs_;
  // Nearest-inside field.
  Vec3 field_lo_{0.0};
  double voxel_ = 1.0;
  int dim_[3] = {1, 1, 1};
  std::vector<uint8_t> inside_;  // the core the shaper pulls toward
  bool any_inside_ = false;
  std::vector<Vec3> target_;
};

}  // namespace lahaut
