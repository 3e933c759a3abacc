// Dynamic resolution: while the View panel's "auto" is on, the sandbox moves its render scale
// (SandboxState::render_scale, render/scaled_view.hpp) by eighths, every half second, towards
// frames of about kTargetFrameMs: down when the last half second's frames took over 15% longer,
// up when they took under 60% of it (a step up costs about 30% more pixels, so the rate cannot
// swing back). Between kMinAutoScale and 1. On a GPU the frames are short and the scale stays at
// 1; under a software renderer it is what keeps `up` near 15 fps. GL-free.
#pragma once

#include <algorithm>

namespace lahaut::sandbox {

inline constexpr double kTargetFrameMs = 1000.0 / 15.0;
inline constexpr float kMinAutoScale = 0.5f, kAutoScaleStep = 0.125f;

// mean_frame_ms: wall ms per frame over the last half second.
inline float next_render_scale(float scale, double mean_frame_ms) {
  if (mean_frame_ms > 1.15 * kTargetFrameMs) scale -= kAutoScaleStep;
  else if (mean_frame_ms < 0.6 * kTargetFrameMs) scale += kAutoScaleStep;
  return std::clamp(scale, kMinAutoScale, 1.0f);
}

}  // namespace lahaut::sandbox
