// The renderer's CPU side, no GL: camera presets frame the house and the canopy wherever the
// house is, curtain normals come from the grid, non-finite balloons and strings are left out,
// the generated meshes load in the frames the renderer assumes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <limits>

#include "asset_io/asset_paths.hpp"
#include "render/balloon_batch.hpp"
#include "render/camera.hpp"
#include "render/curtain_mesh.hpp"
#include "asset_io/mesh_data.hpp"
#include "asset_io/procedural.hpp"
#include "asset_io/asset_error.hpp"
#include "render/string_batch.hpp"
#include "render_test_support.hpp"

namespace lahaut::render {
namespace {

using testing::balloon_grid;
using testing::hand_made_snapshot;
using testing::test_palette;

constexpr int kW = 1280, kH = 720;

bool inside(const std::optional<glm::vec3>& p) {
  return p && p->x >= 0 && p->x < kW && p->y >= 0 && p->y < kH && p->z > 0 && p->z < 1;
}

TEST(CameraPresets, EveryPresetFramesHouseAndCanopyOnTheGroundAndHighUp) {
  for (const float altitude : {0.0f, 9.0f, 60.0f}) {
    const glm::vec3 house{3.0f, altitude, -2.0f};
    const WorldSnapshot s = hand_made_snapshot(house, balloon_grid(house, 12, 6, 0.7f, 8.0f), test_palette());
    const Bounds canopy = canopy_bounds(s);
    for (const std::string& name : camera_preset_names()) {
      SCOPED_TRACE(name + " at altitude " + std::to_string(altitude));
      const auto cam = camera_preset(name, s, static_cast<float>(kW) / kH);
      ASSERT_TRUE(cam);
      EXPECT_TRUE(inside(project_to_pixel(*cam, kW, kH, house + glm::vec3(0, 1.2f, 0))));
      EXPECT_TRUE(inside(project_to_pixel(*cam, kW, kH, house + glm::vec3(2.2f, 0.0f, 1.5f))));
      if (name != "follow" && name != "back") {  // follow: the house and the lower canopy; back: the pipes
        EXPECT_TRUE(inside(project_to_pixel(*cam, kW, kH, canopy.centre())));
        EXPECT_TRUE(inside(project_to_pixel(*cam, kW, kH, canopy.max)));
        EXPECT_TRUE(inside(project_to_pixel(*cam, kW, kH, canopy.min)));
      }
    }
  }
  EXPECT_FALSE(camera_preset("nope", WorldSnapshot{}, 1.0f));
}

TEST(CameraPresets, DefaultPutsTheCanopyInTheTopHalfAndTheHouseBelowIt) {
  const glm::vec3 house{0.0f, 2.0f, 0.0f};
  const WorldSnapshot s = hand_made_snapshot(house, balloon_grid(house, 14, 6, 0.7f, 8.5f), test_palette());
  const Camera cam = *camera_preset("default", s, static_cast<float>(kW) / kH);
  const auto canopy = project_to_pixel(cam, kW, kH, canopy_bounds(s).centre());
  const auto base = project_to_pixel(cam, kW, kH, house);
  ASSERT_TRUE(canopy && base);
  EXPECT_LT(canopy->y, kH * 0.5f);
  EXPECT_GT(base->y, kH * 0.5f);
  // Three-quarter: seen from the front right, a little below the picture's middle.
  EXPECT_GT(cam.eye.x - cam.target.x, 0.0f);
  EXPECT_GT(cam.eye.z - cam.target.z, 0.0f);
  EXPECT_LE(cam.eye.y, cam.target.y);
}

TEST(CameraPresets, ProjectionMatchesTheCameraMatrices) {
  Camera c = orbit_camera({0, 0, 0}, 0.0f, 0.0f, 10.0f);
  const auto centre = project_to_pixel(c, kW, kH, {0, 0, 0});
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x, kW / 2.0f, 0.01f);
  EXPECT_NEAR(centre->y, kH / 2.0f, 0.01f);
  const auto above = project_to_pixel(c, kW, kH, {0, 1, 0});
  EXPECT_LT(above->y, kH / 2.0f);  // rows count from the top
  EXPECT_FALSE(project_to_pixel(c, kW, kH, {0, 0, 20}));  // behind the eye
}

TEST(CurtainMesh, NormalsComeFromTheGridAndBadPointsAreReplaced) {
  CurtainView c;
  c.rows = 4;
  c.cols = 5;
  for (int r = 0; r < c.rows; ++r)
    for (int k = 0; k < c.cols; ++k) c.points.push_back({0.2f * k, 2.0f - 0.3f * r, 1.4f});
  assets::MeshData flat = build_curtain_mesh({c});
  ASSERT_EQ(flat.vertices.size(), 20u);
  EXPECT_EQ(flat.indices.size(), 3u * 2 * 3 * 4);
  for (const assets::Vertex& v : flat.vertices) EXPECT_NEAR(std::abs(v.normal.z), 1.0f, 1e-5f);

  // Bend the grid round the y axis: normals follow the surface.
  for (int r = 0; r < c.rows; ++r)
    for (int k = 0; k < c.cols; ++k) {
      const float a = 0.4f * k;
      c.points[r * c.cols + k] = {std::sin(a), 2.0f - 0.3f * r, std::cos(a)};
    }
  c.points[7] = glm::vec3(std::numeric_limits<float>::quiet_NaN());
  const assets::MeshData bent = build_curtain_mesh({c, c});
  ASSERT_EQ(bent.vertices.size(), 40u);
  for (const assets::Vertex& v : bent.vertices) {
    EXPECT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.normal.x));
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
  }
  const assets::Vertex& mid = bent.vertices[2 * c.cols + 2];
  EXPECT_GT(std::abs(glm::dot(mid.normal, glm::normalize(glm::vec3(mid.position.x, 0, mid.position.z)))), 0.95f);
}

TEST(Instances, NonFiniteBalloonsAndStringsAreLeftOut) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  WorldSnapshot s = hand_made_snapshot({0, 0, 0}, balloon_grid({0, 0, 0}, 5, 1, 1.0f, 6.0f), test_palette());
  s.balloons[1].position.x = nan;
  s.balloons[2].radius = inf;
  s.balloons[3].orientation = glm::quat(nan, 0, 0, 0);
  int skipped = 0;
  const auto inst = balloon_instances(s, &skipped);
  EXPECT_EQ(skipped, 3);
  ASSERT_EQ(inst.size(), 2u);
  // Model: translate(position) * rotate * scale(radius).
  const glm::vec4 top = inst[0].model * glm::vec4(0, 1, 0, 1);
  EXPECT_NEAR(top.y, s.balloons[0].position.y + s.balloons[0].radius, 1e-5f);

  s.string_points[3] = glm::vec3(inf);
  EXPECT_EQ(string_segments(s).size(), 2u * 4);
}

TEST(Meshes, GeneratedMeshesLoadInTheFramesTheRendererAssumes) {
  assets::set_warning_stream(nullptr);
  const auto balloon_file = assets::asset_path("meshes/balloon.obj");
  if (!std::filesystem::exists(balloon_file)) LAHAUT_SKIP_OR_FAIL_IN_CI("generated meshes not there yet");
  const assets::MeshData balloon = assets::load_mesh(balloon_file);
  EXPECT_NEAR(balloon.bounds_max.y, 1.0f, 0.05f);  // big sphere radius 1 at the origin
  EXPECT_NEAR(balloon.bounds_min.y, -1.75f, 0.1f);  // knot below
  const assets::MeshData house = assets::load_mesh(assets::asset_path("meshes/house.obj"));
  EXPECT_NEAR(house.bounds_min.x, -2.2f, 0.4f);
  EXPECT_NEAR(house.bounds_max.x, 2.2f, 0.4f);
  EXPECT_NEAR(house.bounds_max.y, 3.45f, 0.2f);  // chimney top 3.35, ridge 3.4
  bool glass = false;
  for (const assets::MeshPart& p : house.parts) glass = glass || p.material.glass;
  EXPECT_TRUE(glass);
  const assets::MeshData pipe = assets::load_mesh(assets::asset_path("meshes/pipe.obj"));
  EXPECT_NEAR(pipe.bounds_min.y, 0.0f, 1e-3f);
  EXPECT_NEAR(pipe.bounds_max.y, 1.0f, 1e-3f);
}

TEST(Meshes, AMissingOrBrokenFileIsAOneLineErrorNamingIt) {
  try {
    assets::load_mesh("/nonexistent/house.obj");
    FAIL() << "no error";
  } catch (const assets::AssetError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot load mesh /nonexistent/house.obj"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  const auto bad = std::filesystem::temp_directory_path() / ("lahaut_bad_" + std::to_string(::getpid()) + ".obj");
  {
    std::ofstream(bad) << "this is not a mesh\n\x01\x02\x03 v v v f 1 2\n";
  }
  try {
    assets::load_mesh(bad);
    FAIL() << "no error";
  } catch (const assets::AssetError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  std::filesystem::remove(bad);
}

TEST(Meshes, ProceduralFallbacksAreInTheSameFrames) {
  const assets::MeshData b = assets::make_balloon();
  EXPECT_NEAR(b.bounds_max.y, 1.0f, 1e-4f);
  EXPECT_NEAR(b.bounds_min.y, -1.75f, 1e-4f);
  const assets::MeshData h = assets::make_box_house();
  EXPECT_NEAR(h.bounds_min.x, -2.2f, 0.3f);  // walls at -2.2, eaves a little beyond
  EXPECT_NEAR(h.bounds_max.y, 3.4f, 1e-4f);
  const assets::MeshData p = assets::make_pipe(32);
  EXPECT_NEAR(p.bounds_max.y, 1.0f, 1e-6f);
  EXPECT_EQ(p.vertices.size() % 32, 0u);
}

}  // namespace
}  // namespace lahaut::render
