// Shared by the renderer tests: one hidden GL context per process, an offscreen target, pixel
// reads, colour conversions (sRGB decode, hue) and hand-made snapshots.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <sstream>

#include "physics/snapshot.hpp"
#include "asset_io/asset_paths.hpp"
#include "skip_or_fail.hpp"
#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "asset_io/image.hpp"
#include "render/offscreen_target.hpp"
#include "render/scene_renderer.hpp"

namespace lahaut::render::testing {

inline bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d != nullptr && *d != '\0';
}

// Skips without a display, fails without one under CI (skip_or_fail.hpp).
#define LAHAUT_REQUIRE_DISPLAY()                                                           \
  do {                                                                                     \
    if (!::lahaut::render::testing::have_display())                                        \
      LAHAUT_SKIP_OR_FAIL_IN_CI("no DISPLAY (ctest runs this under xvfb-run -a)");         \
  } while (0)

// The process's one hidden context, made on first use.
inline GlContext& context() {
  static std::unique_ptr<GlContext> ctx = std::make_unique<GlContext>();
  return *ctx;
}

struct Picture {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  glm::vec3 at(int x, int y) const {  // sRGB-encoded, [0, 1]; y counts rows from the top
    x = std::clamp(x, 0, width - 1);
    y = std::clamp(y, 0, height - 1);
    const uint8_t* p = &rgb[(static_cast<size_t>(y) * width + x) * 3];
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
  }
  glm::vec3 mean(int cx, int cy, int half) const {
    glm::vec3 s(0.0f);
    int n = 0;
    for (int y = cy - half; y <= cy + half; ++y)
      for (int x = cx - half; x <= cx + half; ++x, ++n) s += at(x, y);
    return s / static_cast<float>(n);
  }
};

// Draws offscreen and reads back. With LAHAUT_TEST_PICTURES=DIR set, also saves each picture
// there (test_000.png, ...) to look at.
inline Picture draw(SceneRenderer& r, const WorldSnapshot& s, const Camera& cam, int w, int h) {
  OffscreenTarget target(w, h, 4);
  target.bind();
  r.draw(s, cam, {0, 0, w, h});
  Picture pic{w, h, target.read_rgb()};
  if (const char* dir = std::getenv("LAHAUT_TEST_PICTURES"); dir != nullptr && *dir != '\0') {
    static int n = 0;
    char name[32];
    std::snprintf(name, sizeof name, "/test_%03d.png", n++);
    assets::write_png(std::string(dir) + name, w, h, pic.rgb);
  }
  return pic;
}

inline float srgb_decode(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
inline glm::vec3 linear(const glm::vec3& srgb) {
  return {srgb_decode(srgb.r), srgb_decode(srgb.g), srgb_decode(srgb.b)};
}
inline float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// Hue in degrees [0, 360), and saturation (max - min) / max.
inline float hue(const glm::vec3& c) {
  const float mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b}), d = mx - mn;
  if (d <= 1e-6f) return 0.0f;
  float h;
  if (mx == c.r) h = 60.0f * std::fmod((c.g - c.b) / d, 6.0f);
  else if (mx == c.g) h = 60.0f * ((c.b - c.r) / d + 2.0f);
  else h = 60.0f * ((c.r - c.g) / d + 4.0f);
  return h < 0.0f ? h + 360.0f : h;
}
inline float saturation(const glm::vec3& c) {
  const float mx = std::max({c.r, c.g, c.b});
  return mx > 1e-6f ? (mx - std::min({c.r, c.g, c.b})) / mx : 0.0f;
}
inline float hue_distance(float a, float b) {
  const float d = std::fabs(a - b);
  return std::min(d, 360.0f - d);
}

inline std::string describe(const glm::vec3& c) {
  std::ostringstream o;
  o << "(" << c.r << ", " << c.g << ", " << c.b << ")";
  return o.str();
}

// A house of the default size at `house` with balloons at the given centres and colours, one
// straight string from the chimney to each knot, and one flat curtain in the left window.
inline WorldSnapshot hand_made_snapshot(const glm::vec3& house, const std::vector<glm::vec3>& centres,
                                        const std::vector<glm::vec3>& colours, float radius = 0.34f) {
  WorldSnapshot s;
  s.clear();
  s.house_position = house;
  s.house_size = {4.4f, 2.4f, 3.0f};
  const glm::vec3 chimney = house + glm::vec3(-0.4f, 3.35f, 0.8f);
  for (size_t i = 0; i < centres.size(); ++i) {
    BalloonView b;
    b.position = centres[i];
    b.orientation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    b.radius = radius;
    b.small_radius = radius / 1.2f;
    b.offset = radius * 0.79f;
    b.color = colours[i % colours.size()];
    b.attached = true;
    s.balloons.push_back(b);
    s.string_points.push_back(chimney);
    s.string_points.push_back(centres[i] - glm::vec3(0.0f, radius * 1.75f, 0.0f));
    s.string_offsets.push_back(static_cast<uint32_t>(s.string_points.size()));
  }
  CurtainView c;
  c.rows = c.cols = 6;
  for (int r = 0; r < c.rows; ++r)
    for (int k = 0; k < c.cols; ++k)
      c.points.push_back(house + glm::vec3(-1.5f + 0.8f * k / 5.0f, 1.95f - 1.0f * r / 5.0f, 1.42f));
  s.curtains.push_back(c);
  return s;
}

// Saturated colours, far apart in hue.
inline const std::vector<glm::vec3>& test_palette() {
  static const std::vector<glm::vec3> p{{0.86f, 0.08f, 0.10f}, {0.97f, 0.42f, 0.05f}, {0.95f, 0.85f, 0.05f},
                                        {0.10f, 0.70f, 0.15f}, {0.08f, 0.25f, 0.85f}, {0.50f, 0.12f, 0.75f}};
  return p;
}

// A loose grid of balloons over the house, none hiding another from the front.
inline std::vector<glm::vec3> balloon_grid(const glm::vec3& house, int nx, int ny, float spacing, float height) {
  std::vector<glm::vec3> out;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      out.push_back(house + glm::vec3((i - (nx - 1) * 0.5f) * spacing, height + j * spacing,
                                      0.3f * static_cast<float>((i + j) % 2)));
  return out;
}

}  // namespace lahaut::render::testing
