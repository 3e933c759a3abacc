// The occlusion culler (render/occlusion_culler.hpp), on the CPU: spheres straight behind a
// bigger one are hidden, ones peeking past its silhouette or in front are not, ones outside the
// view are; and over a dense jittered block, seen in perspective and along parallel light, every
// sphere it hides is hidden for real: each ray to a point of its near side, brute-force traced,
// meets another sphere first. A segment behind a sphere is hidden, one reaching past it is not.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <random>

#include "render/occlusion_culler.hpp"

namespace lahaut::render {
namespace {

OcclusionView looking_down_minus_z(int w = 320, int h = 180) {
  return perspective_occlusion_view(glm::vec3(0.0f), {0, 0, -1}, {0, 1, 0}, 40.0f, 0.1f, w, h);
}

std::vector<uint8_t> cull(const OcclusionView& v, const std::vector<OcclusionSphere>& s, int* hidden = nullptr) {
  OcclusionCuller c;
  std::vector<uint8_t> visible;
  const int n = c.cull(v, s, s, visible);
  if (hidden != nullptr) *hidden = n;
  return visible;
}

TEST(OcclusionCuller, HidesWhatIsStraightBehindABiggerSphere) {
  const std::vector<OcclusionSphere> s{{{0, 0, -10}, 2.0f}, {{0, 0, -20}, 0.5f}, {{0.5f, 0.3f, -30}, 1.0f}};
  int hidden = 0;
  const auto v = cull(looking_down_minus_z(), s, &hidden);
  EXPECT_EQ(v, (std::vector<uint8_t>{1, 0, 0}));
  EXPECT_EQ(hidden, 2);
}

TEST(OcclusionCuller, KeepsWhatPeeksPastTheSilhouetteOrIsInFront) {
  // The big sphere subtends asin(2/10) = 11.5 degrees; a sphere at 14 degrees off the axis with
  // 1.4 degrees of its own shows; one in front of it shows whatever is behind.
  const std::vector<OcclusionSphere> s{{{0, 0, -10}, 2.0f}, {{5.0f, 0, -20}, 0.5f}, {{0, 0, -5}, 0.3f}};
  EXPECT_EQ(cull(looking_down_minus_z(), s), (std::vector<uint8_t>{1, 1, 1}));
}

TEST(OcclusionCuller, OutsideTheViewIsHiddenAcrossTheNearPlaneIsKept) {
  const std::vector<OcclusionSphere> s{{{100, 0, -10}, 1.0f}, {{0, 0, 0.5f}, 1.0f}, {{0, 0, 5}, 1.0f}};
  // Off to the side: culled. Around the eye or behind it: never culled (the GL clips those).
  EXPECT_EQ(cull(looking_down_minus_z(), s), (std::vector<uint8_t>{0, 1, 1}));
}

TEST(OcclusionCuller, AFlatDiscHidesOnlyWhatIsBehindItsPlane) {
  // Light along -y; a disc (a sun-facing sprite) at height 10 or a ball of the same radius there.
  // A small sphere reaching 0.2 below the disc's plane is hidden by either; one reaching above
  // the plane (but still below the ball's top) only by the ball.
  const OcclusionView sun = parallel_occlusion_view({0, 1, 0}, 256);
  const std::vector<OcclusionSphere> bound{{{0, 10, 0}, 2.0f}, {{0.3f, 9.5f, 0}, 0.3f}, {{-0.3f, 9.8f, 0.2f}, 0.5f}};
  for (bool flat : {true, false}) {
    std::vector<OcclusionSphere> inner = bound;
    inner[0].flat = flat;
    OcclusionCuller c;
    std::vector<uint8_t> visible;
    c.cull(sun, inner, bound, visible);
    EXPECT_EQ(visible[1], 0) << "flat " << flat;
    EXPECT_EQ(visible[2], flat ? 1 : 0) << "flat " << flat;
  }
}

TEST(OcclusionCuller, NothingToCull) {
  std::vector<uint8_t> visible{7};
  OcclusionCuller c;
  EXPECT_EQ(c.cull(looking_down_minus_z(), {}, {}, visible), 0);
  EXPECT_TRUE(visible.empty());
  EXPECT_FALSE(c.segment_hidden({0, 0, -5}, {0, 0, -6}));  // no buffer: nothing is hidden
}

// A canopy-like block: nx * ny * nz jittered spheres of radius r on a body-centred lattice
// (every other layer shifted half a cell, so no straight tunnel runs through), neighbours
// slightly pressed.
std::vector<OcclusionSphere> dense_block(int nx, int ny, int nz, float r, const glm::vec3& centre) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> jitter(-0.15f * r, 0.15f * r);
  std::vector<OcclusionSphere> out;
  const float step = 1.9f * r;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const float shift = 0.5f * static_cast<float>(k % 2);
        const glm::vec3 p = centre + step * glm::vec3(i - 0.5f * (nx - 1) + shift, j - 0.5f * (ny - 1) + shift,
                                                      0.71f * (k - 0.5f * (nz - 1)));
        out.push_back({p + glm::vec3(jitter(rng), jitter(rng), jitter(rng)), r});
      }
  return out;
}

// The first t > 0 where origin + t dir (dir unit) enters the sphere; infinity when it misses.
float ray_hit(const glm::vec3& origin, const glm::vec3& dir, const OcclusionSphere& s) {
  const glm::vec3 oc = origin - s.centre;
  const float b = glm::dot(oc, dir), c = glm::dot(oc, oc) - s.radius * s.radius;
  const float disc = b * b - c;
  if (disc < 0.0f) return std::numeric_limits<float>::infinity();
  const float t = -b - std::sqrt(disc);
  return t > 0.0f ? t : std::numeric_limits<float>::infinity();
}

// Every ray from `eye` (or along `parallel_dir` when set) to a point on the near half of each
// hidden sphere hits another sphere first. Returns the number of hidden spheres checked.
int check_hidden_for_real(const std::vector<OcclusionSphere>& s, const std::vector<uint8_t>& visible,
                          const glm::vec3& eye, const glm::vec3* parallel_dir) {
  int checked = 0;
  for (size_t b = 0; b < s.size(); ++b) {
    if (visible[b] != 0) continue;
    ++checked;
    const glm::vec3 towards_viewer =
        parallel_dir != nullptr ? -*parallel_dir : glm::normalize(eye - s[b].centre);
    const glm::vec3 u = glm::normalize(glm::cross(towards_viewer, std::abs(towards_viewer.y) < 0.9f
                                                                          ? glm::vec3(0, 1, 0)
                                                                          : glm::vec3(1, 0, 0)));
    const glm::vec3 w = glm::cross(towards_viewer, u);
    for (int a = 0; a < 12; ++a)
      for (float elevation : {0.05f, 0.5f, 1.0f}) {  // from the rim (almost) to the middle
        const float ang = 6.2831853f * a / 12.0f;
        const glm::vec3 n = glm::normalize(std::sqrt(1.0f - elevation * elevation) *
                                               (std::cos(ang) * u + std::sin(ang) * w) +
                                           elevation * towards_viewer);
        const glm::vec3 p = s[b].centre + s[b].radius * n;
        glm::vec3 origin = eye, dir;
        if (parallel_dir != nullptr) {
          dir = *parallel_dir;
          origin = p - 1000.0f * dir;
        } else {
          dir = glm::normalize(p - eye);
        }
        const float to_p = glm::length(p - origin);
        bool blocked = false;
        for (size_t o = 0; o < s.size() && !blocked; ++o)
          blocked = o != b && ray_hit(origin, dir, s[o]) < to_p - 1e-3f;
        EXPECT_TRUE(blocked) << "sphere " << b << " is culled but seen at " << p.x << "," << p.y << "," << p.z;
        if (!blocked) return checked;
      }
  }
  return checked;
}

TEST(OcclusionCuller, DenseBlockInPerspectiveHidesTheInsideAndOnlyWhatIsHidden) {
  const std::vector<OcclusionSphere> s = dense_block(12, 10, 8, 0.4f, {0, 0, -30});
  const OcclusionView view = looking_down_minus_z(640, 360);
  int hidden = 0;
  const std::vector<uint8_t> visible = cull(view, s, &hidden);
  // Eight layers deep, seen face on: the front layers show, much of the rest does not.
  EXPECT_GT(hidden, 0.4 * static_cast<double>(s.size()));  // 512 of 960 when written
  EXPECT_EQ(check_hidden_for_real(s, visible, glm::vec3(0.0f), nullptr), hidden);
}

TEST(OcclusionCuller, DenseBlockUnderParallelLightHidesOnlyWhatIsHidden) {
  const std::vector<OcclusionSphere> s = dense_block(10, 8, 8, 0.4f, {3, 20, -4});
  const glm::vec3 towards_sun = glm::normalize(glm::vec3(0.4f, 1.0f, 0.3f));
  int hidden = 0;
  OcclusionCuller c;
  std::vector<uint8_t> visible;
  hidden = c.cull(parallel_occlusion_view(towards_sun, 512), s, s, visible);
  EXPECT_GT(hidden, 0.45 * static_cast<double>(s.size()));  // 395 of 640 when written
  const glm::vec3 dir = -towards_sun;
  EXPECT_EQ(check_hidden_for_real(s, visible, glm::vec3(0.0f), &dir), hidden);
}

TEST(OcclusionCuller, SegmentsBehindASphereAreHiddenOthersAreNot) {
  OcclusionCuller c;
  std::vector<uint8_t> visible;
  c.cull(looking_down_minus_z(), {{{0, 0, -10}, 2.0f}}, {{{0, 0, -10}, 2.0f}}, visible);
  EXPECT_TRUE(c.segment_hidden({-0.5f, 0, -20}, {0.5f, 0.5f, -20}));   // behind, well inside
  EXPECT_FALSE(c.segment_hidden({0, 0, -20}, {8.0f, 0, -20}));          // reaches past the edge
  EXPECT_FALSE(c.segment_hidden({-0.2f, 0, -6}, {0.2f, 0, -6}));        // in front
  EXPECT_FALSE(c.segment_hidden({0, 0, -20}, {0, 0, -5}));              // comes out in front
  EXPECT_TRUE(c.segment_hidden({200, 0, -10}, {210, 0, -10}));          // outside the view
}

}  // namespace
}  // namespace lahaut::render
