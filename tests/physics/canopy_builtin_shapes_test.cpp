// The built-in canopy shapes (physics/canopy_builtin_shapes.hpp) against their definitions: each
// is a closed solid (CanopyShape accepts it) whose volume is its closed form's within the
// icosphere's error, the cloud is wider than it is tall, flatter underneath and not an ellipsoid
// (its lumps), a scene names one without a file (the physics-only build needs no asset library),
// and the TOML writer writes the name back.
#include <gtest/gtest.h>

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "canopy_builtin_shapes.hpp"
#include "canopy_shape.hpp"
#include "scene_test_support.hpp"
#include "scene_toml.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

using test::one_line_with;
using test::scene_error_of;

SceneSpec shape_scene(const std::string& name) {
  SceneSpec s = seed_scene();
  s.canopy.shape = name;  // no triangles: the physics builds them
  s.canopy.size = 8.0;
  s.canopy.offset = {0.0, 8.0, 0.0};
  return s;
}

// Unscaled volume: the shape's largest extent is placed at canopy.size.
double mesh_volume(const std::string& name) {
  const SceneSpec s = shape_scene(name);
  const CanopyShape shape(s);
  Vec3 lo{1e9}, hi{-1e9};
  for (const Vec3& v : canopy_shapes::mesh(name).vertices) lo = glm::min(lo, v), hi = glm::max(hi, v);
  const Vec3 e = hi - lo;
  const double k = s.canopy.size / std::max({e.x, e.y, e.z});  // placed / mesh
  return shape.volume() / (k * k * k);
}

TEST(CanopyBuiltinShapes, EachIsAClosedSolidOfItsClosedFormsVolume) {
  constexpr double kPi = 3.14159265358979323846;
  // An icosphere of 5,120 triangles inscribed in the surface holds about 0.1% less.
  EXPECT_NEAR(mesh_volume("ellipsoid"), 4.0 / 3.0 * kPi * 1.3 * 0.8 * 1.0, 0.003 * 4.36);
  EXPECT_NEAR(mesh_volume("box"), 1.4 * 0.9 * 1.0, 1e-12);
  // The heart surface's volume is not a simple closed form; it is a solid of some size.
  EXPECT_GT(mesh_volume("heart"), 1.0);
  EXPECT_GT(mesh_volume("cloud"), 4.0 / 3.0 * kPi * 1.0 * 0.62 * 0.8 * 0.9);
}

TEST(CanopyBuiltinShapes, TheCloudIsWiderThanTallFlatterUnderneathAndLumpy) {
  const canopy_shapes::ShapeMesh m = canopy_shapes::mesh("cloud");
  ASSERT_EQ(m.vertices.size(), 2562u);
  ASSERT_EQ(m.faces.size(), 5120u);
  Vec3 lo{1e9}, hi{-1e9};
  double top = 0.0, bottom = 0.0, worst_off_ellipsoid = 0.0;
  for (const Vec3& v : m.vertices) {
    lo = glm::min(lo, v), hi = glm::max(hi, v);
    top = std::max(top, v.y), bottom = std::min(bottom, v.y);
    const double r = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    const Vec3 d = v / r;
    const double base = 1.0 / std::sqrt(d.x * d.x + d.y * d.y / (0.62 * 0.62) + d.z * d.z / (0.8 * 0.8));
    if (d.y >= 0.0) worst_off_ellipsoid = std::max(worst_off_ellipsoid, r / base - 1.0);
  }
  const Vec3 ext = hi - lo;
  EXPECT_GT(ext.x, 1.5 * ext.y) << "wider than it is tall";
  EXPECT_GT(ext.z, ext.y);
  EXPECT_LT(-bottom, 0.9 * top) << "flatter underneath than on top (about its centre)";
  EXPECT_GT(worst_off_ellipsoid, 0.08) << "its lumps: not a smooth ellipsoid, slightly irregular";
  EXPECT_LT(worst_off_ellipsoid, 0.35) << "only slightly";
}

TEST(CanopyBuiltinShapes, TheSameTrianglesEveryTimeAndAsTheFacesSay) {
  const std::vector<Vec3> a = canopy_shapes::triangles("heart"), b = canopy_shapes::triangles("heart");
  ASSERT_EQ(a.size(), 3u * 5120u);
  EXPECT_TRUE(a == b);
  const canopy_shapes::ShapeMesh m = canopy_shapes::mesh("heart");
  EXPECT_EQ(a[3 * 17 + 2], m.vertices[m.faces[17][2]]);
}

TEST(CanopyBuiltinShapes, ANameThatIsNotBuiltInIsAOneLineError) {
  EXPECT_FALSE(canopy_shapes::is_builtin("cloud.obj"));
  EXPECT_FALSE(canopy_shapes::is_builtin(""));
  EXPECT_TRUE(one_line_with(scene_error_of([] { canopy_shapes::mesh("blob"); }),
                            {"canopy.shape blob", "not a built-in shape (box, cloud, ellipsoid, heart)"}));
  // A scene naming it without a loaded mesh: the solid says no mesh was loaded.
  EXPECT_TRUE(one_line_with(scene_error_of([] { CanopyShape{shape_scene("blob")}; }),
                            {"canopy.shape blob", "no mesh was loaded"}));
}

TEST(CanopyBuiltinShapes, TheSceneFileNamesTheShapeAndLoadsBackToIt) {
  const SceneSpec s = shape_scene("cloud");
  const std::string toml = scene_to_toml(s);
  EXPECT_NE(toml.find("shape = \"cloud\""), std::string::npos) << toml;
  const SceneSpec back = load_scene_string(toml, "written", "");
  EXPECT_EQ(back.canopy.shape, "cloud");
  EXPECT_TRUE(back.canopy.triangles.empty());
  const CanopyShape a(s), b(back);
  EXPECT_EQ(a.volume(), b.volume());
}

}  // namespace
}  // namespace lahaut
