// Assets: a user's mesh that is missing or unreadable is a one-line error naming it; generated
// assets that are missing get a warning and a procedural stand-in, and the picture still shows
// balloons in their colours.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "asset_io/asset_paths.hpp"
#include "render/bird_batch.hpp"
#include "asset_io/asset_error.hpp"
#include "render/render_error.hpp"
#include "render_test_support.hpp"

namespace lahaut::render {
namespace {

namespace fs = std::filesystem;
using namespace testing;

class Assets : public ::testing::Test {
 protected:
  void SetUp() override {
    LAHAUT_REQUIRE_DISPLAY();
    context();
    dir_ = fs::temp_directory_path() / ("lahaut_assets_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
    unsetenv("LAHAUT_ASSETS");
    assets::set_warning_stream(&std::cerr);
  }
  fs::path dir_;
};

std::string error_of(const RendererOptions& o) {
  try {
    SceneRenderer r(o);
  } catch (const RenderError& e) {
    return e.what();
  } catch (const assets::AssetError& e) {  // the meshes and textures it names
    return e.what();
  }
  return "";
}

TEST_F(Assets, AMissingUserMeshIsAClearError) {
  RendererOptions o;
  o.house_mesh = "/nonexistent/my_house.obj";
  const std::string e = error_of(o);
  EXPECT_NE(e.find("cannot load mesh /nonexistent/my_house.obj"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST_F(Assets, AnUnreadableMeshIsAClearError) {
  const fs::path bad = dir_ / "broken.obj";
  std::ofstream(bad) << "garbage\nf 9 9 9\n";
  RendererOptions o;
  o.balloon_mesh = bad;
  const std::string e = error_of(o);
  EXPECT_NE(e.find(bad.string()), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST_F(Assets, AUserBirdPairIsScaledToTheGeneratedBirdsSpan) {
  // The generated pair, ten times bigger and off to the side: drawn the generated bird's size.
  const auto grow = [&](const char* name) {
    std::ifstream in(assets::asset_path(std::string("meshes/") + name));
    const fs::path out = dir_ / name;
    std::ofstream o(out);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("v ", 0) == 0) {
        float x, y, z;
        std::sscanf(line.c_str(), "v %f %f %f", &x, &y, &z);
        o << "v " << 10 * x + 5 << " " << 10 * y << " " << 10 * z << "\n";
      } else {
        o << line << "\n";
      }
    }
    return out;
  };
  const fs::path up = grow("bird_up.obj"), down = grow("bird_down.obj");
  const BirdMesh generated = load_bird_meshes();
  const BirdMesh user = load_bird_meshes(up, down);
  ASSERT_EQ(user.up.vertices.size(), generated.up.vertices.size());
  EXPECT_NEAR(user.down.bounds_max.x - user.down.bounds_min.x,
              generated.down.bounds_max.x - generated.down.bounds_min.x, 0.01);
  EXPECT_NEAR(user.down.bounds_max.x + user.down.bounds_min.x, 0.0, 1e-3);  // centred
  EXPECT_EQ(user.up.source, up.string());
}

TEST_F(Assets, AUserMeshIsScaledToTheHouseSize) {
  // A 1 x 1 x 1 cube from the procedural box house's parts is enough: any small OBJ.
  const fs::path cube = dir_ / "cube.obj";
  std::ofstream(cube) << "v -0.5 0 -0.5\nv 0.5 0 -0.5\nv 0.5 1 -0.5\nv -0.5 1 -0.5\n"
                         "v -0.5 0 0.5\nv 0.5 0 0.5\nv 0.5 1 0.5\nv -0.5 1 0.5\n"
                         "f 5 6 7 8\nf 2 1 4 3\nf 6 2 3 7\nf 1 5 8 4\nf 8 7 3 4\nf 1 2 6 5\n";
  RendererOptions o;
  o.house_mesh = cube;
  SceneRenderer r(o);
  EXPECT_EQ(r.house_source(), cube.string());
  WorldSnapshot s = hand_made_snapshot({0, 0, 0}, {}, test_palette());
  s.curtains.clear();
  Camera cam;
  cam.eye = {0.0f, 1.0f, 30.0f};
  cam.target = {0.0f, 1.0f, 0.0f};
  const Picture pic = draw(r, s, cam, 320, 180);
  // Scaled to the 4.4 x 3.0 footprint (uniformly: 3.0), the cube's front is 3 wide: a point
  // 1.2 off centre is on it, 2.5 off centre is not.
  const auto on = project_to_pixel(cam, 320, 180, {1.2f, 1.0f, 1.5f});
  const auto off = project_to_pixel(cam, 320, 180, {2.5f, 1.0f, 1.5f});
  const glm::vec3 c_on = pic.at(static_cast<int>(on->x), static_cast<int>(on->y));
  const glm::vec3 c_off = pic.at(static_cast<int>(off->x), static_cast<int>(off->y));
  EXPECT_GT(glm::length(c_on - c_off), 0.1f) << describe(c_on) << " vs " << describe(c_off);
}

TEST_F(Assets, MissingGeneratedAssetsFallBackWithAWarning) {
  // An asset folder with the shaders only.
  fs::create_directory_symlink(assets::asset_path("shaders"), dir_ / "shaders");
  setenv("LAHAUT_ASSETS", dir_.c_str(), 1);
  std::ostringstream warnings;
  assets::set_warning_stream(&warnings);
  SceneRenderer r;
  const std::string w = warnings.str();
  EXPECT_NE(w.find("house mesh " + (dir_ / "meshes/house.obj").string() + " not found"), std::string::npos) << w;
  EXPECT_NE(w.find("balloon mesh"), std::string::npos) << w;
  EXPECT_NE(w.find("sky cubemap"), std::string::npos) << w;
  EXPECT_NE(w.find("ground texture"), std::string::npos) << w;
  EXPECT_EQ(r.house_source(), "procedural box house");

  const glm::vec3 house{0.0f};
  const WorldSnapshot s = hand_made_snapshot(house, balloon_grid(house, 4, 2, 1.2f, 7.0f), test_palette(), 0.45f);
  const Camera cam = *camera_preset("default", s, 16.0f / 9.0f);
  const Picture pic = draw(r, s, cam, 640, 360);
  for (const BalloonView& b : s.balloons) {
    const auto p = project_to_pixel(cam, 640, 360, b.position);
    const glm::vec3 seen = linear(pic.mean(static_cast<int>(p->x), static_cast<int>(p->y), 1));
    EXPECT_LT(hue_distance(hue(seen), hue(b.color)), 20.0f) << describe(seen) << " for " << describe(b.color);
  }
  const glm::vec3 sky = pic.mean(8, 8, 3);
  EXPECT_GT(sky.b, sky.r);
}

TEST_F(Assets, AMissingShaderIsAClearError) {
  setenv("LAHAUT_ASSETS", dir_.c_str(), 1);
  const std::string e = error_of({});
  EXPECT_NE(e.find("cannot read shader " + (dir_ / "shaders").string()), std::string::npos) << e;
}

}  // namespace
}  // namespace lahaut::render
