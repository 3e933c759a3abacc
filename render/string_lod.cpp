#include "render/string_lod.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "render/balloon_lod.hpp"

namespace lahaut::render {

int thin_far_strings(const WorldSnapshot& in, const glm::vec3& eye, float pixels_per_unit,
                     const StringThinning& thinning, WorldSnapshot& out) {
  out.string_points.clear();
  out.string_offsets.assign(1, 0);
  double radius_sum = 0.0;
  int radii = 0;
  for (const BalloonView& b : in.balloons)
    if (std::isfinite(b.radius) && b.radius > 0.0f) radius_sum += b.radius, ++radii;
  const float radius = radii > 0 ? static_cast<float>(radius_sum / radii) : 0.0f;
  const int keep = std::max(1, thinning.keep_one_in);
  const size_t n_points = in.string_points.size();
  int dropped = 0;
  for (size_t i = 0; i + 1 < in.string_offsets.size(); ++i) {
    const size_t begin = std::min<size_t>(in.string_offsets[i], n_points);
    const size_t end = std::min<size_t>(in.string_offsets[i + 1], n_points);
    if (end <= begin) continue;
    const float distance = glm::length(in.string_points[end - 1] - eye);  // the knot end
    // (A non-finite distance compares false: such a string stays, and StringBatch drops its
    // bad segments.)
    const bool far = radius > 0.0f && projected_pixels(radius, distance, pixels_per_unit) <= thinning.impostor_pixels;
    if (far && i % keep != 0) {
      ++dropped;
      continue;
    }
    out.string_points.insert(out.string_points.end(), in.string_points.begin() + begin, in.string_points.begin() + end);
    out.string_offsets.push_back(static_cast<uint32_t>(out.string_points.size()));
  }
  return dropped;
}

}  // namespace lahaut::render
