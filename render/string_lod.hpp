// String thinning by distance: the strings of far balloons (whose knot end is so far that a
// balloon there would be an impostor, render/balloon_lod.hpp) are drawn one in `keep_one_in`;
// near ones all. In the film canopy 10,000 strings converge on the chimney, and their long
// blended lines cost as much as the balloons themselves under software GL, for a sheet that
// looks the same with a quarter of them. Pure: no GL.
#pragma once

#include <glm/vec3.hpp>

#include "physics/snapshot.hpp"

namespace lahaut::render {

struct StringThinning {
  float impostor_pixels = 12.0f;  // as LodThresholds::impostor_pixels (0: no string is far)
  int keep_one_in = 4;            // 1: every string drawn
};

// Copies into out.string_points / string_offsets the strings of `in` that are drawn (the rest
// of out is left alone); returns how many strings were left out. The balloon size that decides
// "far" is the snapshot's mean radius.
int thin_far_strings(const WorldSnapshot& in, const glm::vec3& eye, float pixels_per_unit,
                     const StringThinning& thinning, WorldSnapshot& out);

}  // namespace lahaut::render
