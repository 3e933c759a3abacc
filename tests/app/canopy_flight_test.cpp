// The art-directed canopy (canopy.shape, canopy.hold; docs/canopy.md) as a user gets it: the
// shipped test shapes (assets/meshes/canopy/: an ellipsoid, a box, a heart) loaded the way the
// commands load them (load_canopy_mesh), laid out and flown for 20 s. With the shaper on, at
// least 90% of the balloon centres stay inside the shape and its outline (the canopy's silhouettes
// from the front, the side and below, against the shape's) stays within 10% of the shape's width;
// the layout itself starts overlap-free with every string taut. With the shaper off (hold 0)
// nothing holds the balloons to the shape but their strings: the measured relaxation is
// docs/canopy.md's table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/canopy_mesh.hpp"
#include "physics/backend.hpp"
#include "physics/balloon_factory.hpp"
#include "physics/canopy_layout.hpp"
#include "physics/canopy_shape.hpp"
#include "physics/scenes/scenes.hpp"
#include "physics/snapshot.hpp"

namespace lahaut {
namespace {

// A fixed house (the shape is measured in its frame anyway) under a shape 8 across, centred 8
// above the chimney, with as many balloons as it holds (pack_canopy on the factory's draws).
SceneSpec shape_scene(const std::string& shape, double hold) {
  SceneSpec s = seed_scene();
  s.house.fixed = true;
  s.canopy.shape = shape;
  s.canopy.size = 8.0;
  s.canopy.offset = {0.0, 8.0, 0.0};
  s.canopy.hold = hold;
  s.balloons.count = 1;
  load_canopy_mesh(s);
  s.balloons.count = 2000;  // the draws the factory makes, to measure what the shape holds
  std::vector<BalloonInit> drawn = BalloonFactory(s).initial_draws();
  const int holds = static_cast<int>(pack_canopy(s, CanopyShape(s), drawn).spots.size());
  s.balloons.count = holds;
  return s;
}

// The outline is what a camera sees: the silhouettes from the front (x, y), the side (z, y) and
// below (x, z), each measured as the extent along 8 directions 45 degrees apart in its plane
// (18 directions in all, the axes shared). A silhouette is the farthest centre along each.
std::vector<Vec3> directions() {
  std::vector<Vec3> out;
  const int planes[3][2] = {{0, 1}, {2, 1}, {0, 2}};
  for (const auto& pl : planes)
    for (int k = 0; k < 8; ++k) {
      Vec3 u{0.0};
      u[pl[0]] = std::cos(k * 0.25 * 3.141592653589793);
      u[pl[1]] = std::sin(k * 0.25 * 3.141592653589793);
      for (int a = 0; a < 3; ++a) u[a] = std::abs(u[a]) < 1e-12 ? 0.0 : u[a];
      if (std::none_of(out.begin(), out.end(), [&](const Vec3& v) { return v == u; })) out.push_back(u);
    }
  return out;
}

struct ShapeFigures {
  double inside = 0.0;         // share of the centres inside the shape
  double outline_error = 0.0;  // worst |canopy extent - shape extent| along a direction, of the shape's width
  Vec3 worst{0.0};             // that direction
};

// The canopy's extent along u: the farthest centre (a stray balloon counts: it is outline).
double extent(const std::vector<Vec3>& points, const Vec3& u) {
  double m = -1e300;
  for (const Vec3& p : points) m = std::max(m, u.x * p.x + u.y * p.y + u.z * p.z);
  return m;
}

ShapeFigures measure(const CanopyShape& shape, const std::vector<Vec3>& centres) {
  ShapeFigures f;
  int in = 0;
  for (const Vec3& c : centres) in += shape.contains(c);
  f.inside = static_cast<double>(in) / centres.size();
  for (const Vec3& u : directions()) {
    auto support = [&](const Vec3& v) {
      double m = -1e300;
      for (const Vec3& c : shape.corners()) m = std::max(m, v.x * c.x + v.y * c.y + v.z * c.z);
      return m;
    };
    const double width = support(u) + support(-u);
    const double e = (extent(centres, u) - support(u)) / width;
    if (std::abs(e) > f.outline_error) f.outline_error = std::abs(e), f.worst = e * u;
  }
  return f;
}

// Centres in the house frame after `seconds` of flight, and the deepest overlap on the way (of a
// radius).
std::vector<Vec3> fly(const SceneSpec& s, const std::string& backend, double seconds, double& overlap) {
  auto b = make_backend(backend);
  b->build(s);
  const int steps = static_cast<int>(std::lround(seconds / s.dt));
  overlap = 0.0;
  for (int i = 0; i < steps; ++i) {
    b->step(s.dt, {});
    overlap = std::max(overlap, b->stats().max_penetration_ratio);
  }
  EXPECT_FALSE(b->stats().diverged) << b->stats().divergence;
  WorldSnapshot snap;
  b->snapshot(snap);
  std::vector<Vec3> out;
  for (const BalloonView& v : snap.balloons)
    if (v.attached) out.push_back(Vec3{v.position} - Vec3{snap.house_position});
  return out;
}

// The shaper's stiffness the shapes are flown with: a balloon pressed out by the canopy's
// buoyancy (some 5 per balloon, a few balloons deep) comes back from a few hundredths of the shape.
// Softer holds less: at 300 the ellipsoid's outline ended 11.5% off on custom (about what no
// shaper gave), measured with the shaper before its blend and damper and the 0.3 lattice.
constexpr double kHoldForTests = 1000.0;

const char* const kShapes[] = {"ellipsoid.obj", "box.obj", "heart.obj"};

TEST(CanopyShapes, TheLayoutFillsTheShapeOverlapFreeOnTautStrings) {
  for (const char* name : kShapes) {
    SCOPED_TRACE(name);
    const SceneSpec s = shape_scene(name, 0.0);
    const CanopyShape shape(s);
    BalloonFactory factory(s);
    const std::vector<BalloonInit> b = factory.initial();
    ASSERT_EQ(static_cast<int>(b.size()), s.balloons.count);
    std::vector<Vec3> centres;
    double worst_slack = 0.0, worst_overlap = 0.0;
    for (size_t i = 0; i < b.size(); ++i) {
      centres.push_back(b[i].position - s.house.position);
      const Vec3 d = b[i].position - (s.house.position + b[i].anchor);
      worst_slack = std::max(worst_slack, std::abs(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) - b[i].reach()));
      for (size_t j = 0; j < i; ++j) {
        const Vec3 e = b[i].position - b[j].position;
        worst_overlap = std::max(worst_overlap, b[i].radius + b[j].radius - std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z));
      }
    }
    const ShapeFigures f = measure(shape, centres);
    std::printf("%s: %d balloons laid out, %.1f%% inside, outline within %.1f%% (worst (%.2f %.2f %.2f))\n", name,
                s.balloons.count, 100.0 * f.inside, 100.0 * f.outline_error, f.worst.x, f.worst.y, f.worst.z);
    EXPECT_EQ(f.inside, 1.0) << "every spot is inside";
    EXPECT_LT(f.outline_error, 0.10);
    EXPECT_LT(worst_slack, 1e-9) << "every string taut at its balloon";
    EXPECT_LE(worst_overlap, 0.0) << "no two big spheres overlap";
  }
}

// The shaper holds the shape through 20 s of flight. On custom it presses the canopy no further
// than the accuracy bound lets contacts go (5% of a radius); Bullet's softer contacts let the
// pressed canopy overlap by about a third of a radius at this hold (docs/canopy.md), which is
// measured and printed, not asserted.
void expect_holds(const std::string& backend, double hold) {
  for (const char* name : kShapes) {
    SCOPED_TRACE(name);
    const SceneSpec s = shape_scene(name, hold);
    double overlap = 0.0;
    const ShapeFigures f = measure(CanopyShape(s), fly(s, backend, 20.0, overlap));
    std::printf("%s on %s, hold %g, after 20 s: %.1f%% inside, outline within %.2f%% (worst (%.2f %.2f %.2f)), "
                "overlaps up to %.3f of a radius\n",
                name, backend.c_str(), hold, 100.0 * f.inside, 100.0 * f.outline_error, f.worst.x, f.worst.y,
                f.worst.z, overlap);
    EXPECT_GE(f.inside, 0.90);
    EXPECT_LT(f.outline_error, 0.10);
    if (backend == "custom") {
      EXPECT_LT(overlap, 0.05);
    }
  }
}

TEST(CanopyShapes, TheShaperHoldsEachShapeForTwentySecondsOnCustom) { expect_holds("custom", kHoldForTests); }

// Bullet: the same shapes, the same shaper (canopy_shaper.hpp, applied in its tick callback).
// A minute in a release build; under the sanitizers (ten times slower) left to the release suite.
TEST(CanopyShapes, TheShaperHoldsEachShapeForTwentySecondsOnBullet) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "20 s of Bullet on three shapes: the release suite's";
#endif
  expect_holds("bullet", kHoldForTests);
}

// Without the shaper only the strings hold the balloons: each rests on the sphere of its string's
// reach around its anchor, so the shape relaxes toward the caps of those spheres (a box's bottom
// corners drain up and in, its top rounds). docs/canopy.md's table is these figures; what must
// hold is that the strings do (stretched under 2%) and that the relaxation stays a relaxation,
// not a collapse: the canopy keeps most of its balloons in the shape.
TEST(CanopyShapes, WithoutTheShaperTheShapeRelaxesOnlyAsTheStringsAllow) {
  for (const char* name : kShapes) {
    SCOPED_TRACE(name);
    const SceneSpec s = shape_scene(name, 0.0);
    auto b = make_backend("custom");
    b->build(s);
    double stretch = 0.0;
    for (int i = 0; i < static_cast<int>(std::lround(20.0 / s.dt)); ++i) {
      b->step(s.dt, {});
      stretch = std::max(stretch, b->stats().max_string_stretch);
    }
    WorldSnapshot snap;
    b->snapshot(snap);
    std::vector<Vec3> centres;
    for (const BalloonView& v : snap.balloons) centres.push_back(Vec3{v.position} - Vec3{snap.house_position});
    const ShapeFigures f = measure(CanopyShape(s), centres);
    std::printf("%s on custom, hold 0, after 20 s: %.1f%% inside, outline within %.1f%% (worst (%.2f %.2f %.2f)), "
                "strings stretched %.2f%% at most\n",
                name, 100.0 * f.inside, 100.0 * f.outline_error, f.worst.x, f.worst.y, f.worst.z, 100.0 * stretch);
    EXPECT_LT(stretch, 0.02);
    EXPECT_GT(f.inside, 0.5);
  }
}

}  // namespace
}  // namespace lahaut
