// The art-directed canopy's layout (canopy.shape): where the balloons start when a scene gives
// a shape. Buoyant balloons in a closed shape rest packed against its top, so the layout packs
// them top down: spots on a fine lattice inside the shape's core (CanopyShape), visited from the highest layer down
// (and, within a layer, from the shape's axis out), each taking the next balloon when its two
// spheres (axis toward its anchor) clear those placed, the house and the ground. Each string is
// cut to reach its balloon exactly, so the taut-string rest positions are the packing. Going on
// with the same balloons again and again until the spots run out counts what the shape holds at
// the balloons' packing density: a scene with more balloons than that is refused.
#pragma once

#include <vector>

#include "balloon_factory.hpp"
#include "canopy_shape.hpp"

namespace lahaut {

struct CanopyPacking {
  std::vector<Vec3> spots;  // big sphere centres, world: spot k holds balloons[k % n]
  std::vector<double> scales;  // ... scaled by this (canopy.size_by_height; else 1)
};

// Packs `balloons` (their sizes and anchors; cycled when the shape holds more) into the shape, top
// down, until the spots run out or `most` are placed (most < 0: no limit).
CanopyPacking pack_canopy(const SceneSpec& spec, const CanopyShape& shape, const std::vector<BalloonInit>& balloons,
                          int most = -1);

// Places `out` (drawn by the factory: sizes, anchors, colours) in the shape: position, zero
// velocity, string length (taut). Throws SceneError "canopy.shape FILE holds about N balloons, the
// scene has M" when the shape holds fewer than out.size().
void lay_out_in_shape(const SceneSpec& spec, const CanopyShape& shape, std::vector<BalloonInit>& out);

}  // namespace lahaut
