// BalloonLod: which of the three balloon levels of detail a balloon gets, from how many pixels
// its radius covers on screen: the detailed mesh when big, the low mesh in between, an impostor
// (a camera-facing quad ray-cast as the balloon's egg in impostor.frag) when small. Pure: no GL.
#pragma once

#include <algorithm>
#include <cmath>

namespace lahaut::render {

enum class BalloonLevel { kMesh = 0, kLowMesh = 1, kImpostor = 2 };
inline constexpr int kBalloonLevels = 3;

struct LodThresholds {
  float mesh_pixels = 40.0f;      // projected radius above this: the detailed mesh
  float impostor_pixels = 12.0f;  // at or below this: an impostor (0: never)
};

// Vertical pixels a unit length covers at distance 1: viewport height / (2 tan(fov_y / 2)).
inline float pixels_per_unit(int viewport_height, float fov_y_deg) {
  return static_cast<float>(viewport_height) / (2.0f * std::tan(fov_y_deg * 0.00872664626f));
}

// The radius, in pixels, of a sphere of `radius` at `distance` from the eye.
inline float projected_pixels(float radius, float distance, float pixels_per_unit) {
  return radius * pixels_per_unit / std::max(distance, 1e-3f);
}

inline BalloonLevel balloon_level(float pixels, const LodThresholds& t) {
  if (pixels > t.mesh_pixels) return BalloonLevel::kMesh;
  if (pixels > t.impostor_pixels) return BalloonLevel::kLowMesh;
  return BalloonLevel::kImpostor;
}

}  // namespace lahaut::render
