// How the sandbox draws a scene when the command line does not say: a crowd of over 2,000
// balloons (film, liftoff) gets no MSAA, half the viewport's pixels (render/scaled_view.hpp) and
// a 1024-texel shadow map, which under software GL (Mesa llvmpipe, 2 cores) take film from 5.2
// to 7.7 frames a second; smaller scenes 4x MSAA, full resolution, 2048 texels. GL-free.
#pragma once

#include <optional>

namespace lahaut::sandbox {

inline constexpr int kCrowdBalloons = 2000;

struct ViewDefaults {
  int samples = 4;             // MSAA of the window (and of the scaled view)
  double render_scale = 1.0;   // SandboxState::render_scale
  int shadow_map_size = 2048;  // RendererOptions::shadow_map_size
};

// samples, render_scale: what the command line asked, if it did.
inline ViewDefaults view_defaults(const std::optional<int>& samples, const std::optional<double>& render_scale,
                                  int balloons) {
  const bool crowd = balloons > kCrowdBalloons;
  return {samples.value_or(crowd ? 0 : 4), render_scale.value_or(crowd ? 0.5 : 1.0), crowd ? 1024 : 2048};
}

}  // namespace lahaut::sandbox
