// A user's house mesh in the physics (app/sim/house_mesh_fit): the collider's bounds are the
// fitted mesh's, the strings' anchor lies on the mesh's top surface (its chimney's top, or its
// highest point), windows hold the curtains, and on both backends the house lands on its own
// footprint and the balloons rest on its roof without sinking into it. Models nobody here made:
// Debian's assimp-testmodels (skipped without it, a failure under CI); ours:
// assets/meshes/house.obj.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/argv_runner.hpp"
#include "asset_io/asset_paths.hpp"
#include "asset_io/mesh_data.hpp"
#include "asset_io/mesh_fit.hpp"
#include "sim/house_mesh_fit.hpp"
#include "physics/backend.hpp"
#include "physics/scene_error.hpp"
#include "physics/scene_toml.hpp"
#include "sim/simulation.hpp"
#include "skip_or_fail.hpp"

namespace lahaut {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = "/usr/share/assimp/models";
// Closed objects of other projects (assimp's test models): a character, a duck, a box.
const std::vector<std::string> kTestModels = {"PLY/Wuson.ply", "Collada/duck.dae", "OBJ/box.obj"};

// The fitted mesh's vertices, by the renderer's formula written out again here.
std::vector<Vec3> fitted_vertices(const assets::MeshData& m, const Vec3& size) {
  const Vec3 lo(m.bounds_min), hi(m.bounds_max), ext = glm::max(hi - lo, Vec3(1e-6));
  const double k = std::min(size.x / ext.x, size.z / ext.z);
  const Vec3 shift{-(lo.x + hi.x) * 0.5, -lo.y, -(lo.z + hi.z) * 0.5};
  std::vector<Vec3> out;
  for (const assets::Vertex& v : m.vertices) out.push_back((Vec3(v.position) + shift) * k);
  return out;
}

// The highest point of the fitted triangles over (x, z); -inf where none covers it.
double top_over(const assets::MeshData& m, const std::vector<Vec3>& p, double x, double z) {
  double best = -INFINITY;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vec3 &a = p[m.indices[t]], &b = p[m.indices[t + 1]], &c = p[m.indices[t + 2]];
    const double d = (b.z - c.z) * (a.x - c.x) + (c.x - b.x) * (a.z - c.z);
    if (std::abs(d) < 1e-14) continue;
    const double u = ((b.z - c.z) * (x - c.x) + (c.x - b.x) * (z - c.z)) / d;
    const double v = ((c.z - a.z) * (x - c.x) + (a.x - c.x) * (z - c.z)) / d;
    if (u < -1e-6 || v < -1e-6 || 1 - u - v < -1e-6) continue;
    best = std::max(best, u * a.y + v * b.y + (1 - u - v) * c.y);
  }
  return best;
}

void bounds_of(const std::vector<Vec3>& p, Vec3& lo, Vec3& hi) {
  lo = hi = p.front();
  for (const Vec3& q : p) lo = glm::min(lo, q), hi = glm::max(hi, q);
}

struct Fitted {
  SceneSpec spec;
  assets::MeshData mesh;
  std::vector<Vec3> vertices;  // fitted, house frame
  std::vector<std::string> notices;
};

Fitted fit(const fs::path& file, SceneSpec spec = resolve_scene("seed")) {
  Fitted f;
  f.mesh = assets::load_mesh(file);
  f.vertices = fitted_vertices(f.mesh, spec.house.size);
  fit_house_mesh(spec, f.mesh, f.notices);
  f.spec = spec;
  return f;
}

bool have_models() { return fs::exists(kModels / kTestModels.front()); }

// The collider's bounds (the custom backend's box; Bullet's hull points) are the fitted mesh's,
// and the anchor is on the mesh's top surface.
void expect_shape_follows(const Fitted& f, const std::string& what) {
  Vec3 lo, hi, hlo, hhi;
  bounds_of(f.vertices, lo, hi);
  const double tol = 1e-6 * glm::length(hi - lo);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(f.spec.house.size[a], hi[a] - lo[a], tol) << what << " axis " << a;
    EXPECT_NEAR(lo[a], a == 1 ? 0.0 : -0.5 * f.spec.house.size[a], tol) << what << " axis " << a;
  }
  ASSERT_GE(f.spec.house.hull.size(), 4u) << what;
  EXPECT_LE(f.spec.house.hull.size(), kMaxHullPoints) << what;
  bounds_of(f.spec.house.hull, hlo, hhi);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(hlo[a], lo[a], tol) << what;
    EXPECT_NEAR(hhi[a], hi[a], tol) << what;
  }
  const Vec3 anchor = f.spec.house.chimney;
  const double top = top_over(f.mesh, f.vertices, anchor.x, anchor.z);
  EXPECT_NEAR(anchor.y, top, 1e-4 * f.spec.house.size.y)
      << what << ": the anchor is not on the top surface";
}

TEST(HouseMesh, OtherProjectsModelsGiveTheColliderAndAnchor) {
  if (!have_models())
    LAHAUT_SKIP_OR_FAIL_IN_CI("needs Debian's assimp-testmodels (" << kModels << ")");
  for (const std::string& m : kTestModels) {
    const Fitted f = fit(kModels / m);
    expect_shape_follows(f, m);
    // None names a chimney: the highest point, said so.
    Vec3 lo, hi;
    bounds_of(f.vertices, lo, hi);
    EXPECT_NEAR(f.spec.house.chimney.y, hi.y, 1e-9) << m;
    ASSERT_FALSE(f.notices.empty()) << m;
    EXPECT_NE(f.notices.front().find("highest point"), std::string::npos) << f.notices.front();
    EXPECT_EQ(f.spec.curtains.count, 0) << m << ": no windows, no curtains";
  }
}

TEST(HouseMesh, OurHousesChimneyHoldsTheStrings) {
  const Fitted f = fit(assets::asset_path("meshes/house.obj"));
  expect_shape_follows(f, "house.obj");
  // The top of the parts named chimney (chimney, chimney_cap), at their centre.
  Vec3 lo(INFINITY), hi(-INFINITY);
  const HouseFit k = house_fit(f.mesh, resolve_scene("seed").house.size);
  for (const assets::NamedPart& p : f.mesh.named)
    if (p.name.find("chimney") != std::string::npos)
      lo = glm::min(lo, k.apply(Vec3(p.bounds_min))),
      hi = glm::max(hi, k.apply(Vec3(p.bounds_max)));
  ASSERT_TRUE(std::isfinite(lo.x)) << "house.obj has parts named chimney";
  EXPECT_NEAR(f.spec.house.chimney.x, 0.5 * (lo.x + hi.x), 1e-9);
  EXPECT_NEAR(f.spec.house.chimney.z, 0.5 * (lo.z + hi.z), 1e-9);
  EXPECT_LE(f.spec.house.chimney.y, hi.y + 1e-9);
  EXPECT_GE(f.spec.house.chimney.y, lo.y - 1e-9);
}

struct Part {
  const char* name;
  Vec3 lo, hi;
};

// A small house written here: a box with a chimney block and two windows named window*.
const std::vector<Part> kNamedHouse = {{"walls", {-4, 0, -3}, {4, 4, 3}},
                                       {"Chimney", {1, 4, 0}, {2, 6, 1}},
                                       {"window_left", {-3, 1.5, 2.9}, {-1, 3, 3}},
                                       {"window_right", {1, 1.5, 2.9}, {3, 3.5, 3}}};
// The same with windows of different widths and heights: 1 x 1 and 3 x 2.4 (mesh units).
const std::vector<Part> kTwoWindowHouse = {{"walls", {-4, 0, -3}, {4, 4, 3}},
                                           {"Chimney", {1, 4, 0}, {2, 6, 1}},
                                           {"window_small", {-3.5, 2, 2.9}, {-2.5, 3, 3}},
                                           {"window_big", {0.5, 0.8, 2.9}, {3.5, 3.2, 3}}};

fs::path write_house(const fs::path& dir, const std::vector<Part>& parts,
                     const char* name = "named_house.obj") {
  const fs::path file = dir / name;
  std::ofstream o(file);
  const auto box = [&](const char* name, Vec3 a, Vec3 b, int& base) {
    o << "o " << name << "\n";
    for (int i = 0; i < 8; ++i)
      o << "v " << (i & 1 ? b.x : a.x) << " " << (i & 2 ? b.y : a.y) << " " << (i & 4 ? b.z : a.z)
        << "\n";
    const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& t : f)
      o << "f " << base + t[0] << " " << base + t[1] << " " << base + t[2] << "\n";
    base += 8;
  };
  int base = 1;
  for (const Part& p : parts) box(p.name, p.lo, p.hi, base);
  return file;
}

fs::path write_named_house(const fs::path& dir) { return write_house(dir, kNamedHouse); }

TEST(HouseMesh, NamedChimneyAndWindows) {
  const fs::path dir = test::fresh_dir("house_named");
  const Fitted f = fit(write_named_house(dir));
  expect_shape_follows(f, "named_house.obj");
  const Vec3 seed = resolve_scene("seed").house.size;
  const double k = std::min(seed.x / 8.0, seed.z / 6.0);  // 8 wide, 6 deep: the footprint fits
  EXPECT_NEAR(f.spec.house.size.x, 8.0 * k, 1e-9);
  EXPECT_NEAR(f.spec.house.chimney.x, 1.5 * k, 1e-9);
  EXPECT_NEAR(f.spec.house.chimney.y, 6.0 * k, 1e-9);
  EXPECT_NEAR(f.spec.house.chimney.z, 0.5 * k, 1e-9);
  ASSERT_EQ(f.spec.curtains.count, 2);
  ASSERT_EQ(f.spec.curtains.sizes.size(), 2u);  // each window's own
  EXPECT_NEAR(f.spec.curtains.sizes[0].x, 2.0 * k, 1e-9);
  EXPECT_NEAR(f.spec.curtains.sizes[0].y, 1.5 * k, 1e-9);
  EXPECT_NEAR(f.spec.curtains.sizes[1].x, 2.0 * k, 1e-9);
  EXPECT_NEAR(f.spec.curtains.sizes[1].y, 2.0 * k, 1e-9);
  EXPECT_NEAR(f.spec.curtains.rods[0].x, -2.0 * k, 1e-9);
  EXPECT_NEAR(f.spec.curtains.rods[0].y, 3.0 * k, 1e-9);
  EXPECT_NEAR(f.spec.curtains.rods[1].y, 3.5 * k, 1e-9);
  for (size_t i = 0; i < f.spec.curtains.rods.size(); ++i) {  // inside the walls
    const Vec3& r = f.spec.curtains.rods[i];
    EXPECT_LE(std::abs(r.x) + 0.5 * f.spec.curtains.sizes[i].x, 0.5 * f.spec.house.size.x + 1e-9);
    EXPECT_LE(std::abs(r.z), 0.5 * f.spec.house.size.z + 1e-9);
  }
  EXPECT_TRUE(f.notices.empty()) << f.notices.front();
  fs::remove_all(dir);
}

// The window parts of `parts`, fitted into the house frame as the fit does.
std::vector<std::pair<Vec3, Vec3>> fitted_windows(const std::vector<Part>& parts, const HouseFit& k) {
  std::vector<std::pair<Vec3, Vec3>> out;
  for (const Part& p : parts)
    if (std::string(p.name).rfind("window", 0) == 0) out.emplace_back(k.apply(p.lo), k.apply(p.hi));
  return out;
}

// Two windows of different sizes: on every backend each curtain is built as wide and tall as its
// own window, with the scene's rows x cols, and hangs inside it (the top row on the window's top
// edge, the cloth within its sides); after hanging 3 s in still air it is still within its
// window's sides, its bottom no further below the window than its springs can stretch.
TEST(HouseMesh, EachCurtainTakesItsOwnWindowsSize) {
  const fs::path dir = test::fresh_dir("house_windows");
  SceneSpec seed = resolve_scene("seed");
  seed.balloons.count = 0;
  seed.house.fixed = true;
  seed.air.wind = Vec3(0.0);
  seed.air.gusts = 0.0;
  const Fitted f = fit(write_house(dir, kTwoWindowHouse, "two_windows.obj"), seed);
  const auto windows = fitted_windows(kTwoWindowHouse, house_fit(f.mesh, seed.house.size));
  const CurtainSpec& c = f.spec.curtains;
  ASSERT_EQ(c.count, 2);
  ASSERT_EQ(c.sizes.size(), 2u);
  ASSERT_GT(std::abs(c.sizes[0].x - c.sizes[1].x), 0.5) << "the windows differ in width";
  ASSERT_GT(std::abs(c.sizes[0].y - c.sizes[1].y), 0.5) << "and in height";
  // Stretch bound: each row's vertical spring alone holding all the rows below it.
  const double stretch = 0.5 * (c.rows - 1) * c.rows * c.particle_mass * c.gravity / c.stiffness;
  for (const std::string& backend : backend_names()) {
    SCOPED_TRACE(backend);
    Simulation sim(f.spec, backend);
    for (int phase = 0; phase < 2; ++phase) {
      const WorldSnapshot& snap = sim.snapshot();
      ASSERT_EQ(snap.curtains.size(), 2u);
      const Vec3 house(snap.house_position);
      for (size_t i = 0; i < 2; ++i) {
        SCOPED_TRACE("curtain " + std::to_string(i) + (phase ? ", hung 3 s" : ", as built"));
        const CurtainView& v = snap.curtains[i];
        ASSERT_EQ(v.rows, c.rows);
        ASSERT_EQ(v.cols, c.cols);
        const auto& [wlo, whi] = windows[i];
        const double dx = (whi.x - wlo.x) / (c.cols - 1), dy = (whi.y - wlo.y) / (c.rows - 1);
        Vec3 lo(INFINITY), hi(-INFINITY);
        for (const glm::vec3& p : v.points) lo = glm::min(lo, Vec3(p) - house), hi = glm::max(hi, Vec3(p) - house);
        const Vec3 top_left = Vec3(v.points.front()) - house, top_right = Vec3(v.points[c.cols - 1]) - house;
        // The rod: the window's top edge, its width.
        EXPECT_NEAR(top_left.x, wlo.x, 1e-4);
        EXPECT_NEAR(top_right.x, whi.x, 1e-4);
        EXPECT_NEAR(top_left.y, whi.y, 1e-4);
        // Within the window's sides (a particle spacing of sway).
        EXPECT_GE(lo.x, wlo.x - dx);
        EXPECT_LE(hi.x, whi.x + dx);
        EXPECT_NEAR(hi.y, whi.y, dy);
        if (phase == 0) {  // at rest: exactly the window's height
          EXPECT_NEAR(hi.x - lo.x, whi.x - wlo.x, dx);
          EXPECT_NEAR(hi.y - lo.y, whi.y - wlo.y, dy);
          EXPECT_NEAR(lo.y, wlo.y, dy);
        } else {  // hanging: down to the window's bottom, stretched at most by its weight
          EXPECT_LE(lo.y, wlo.y + dy);
          EXPECT_GE(lo.y, wlo.y - stretch - dy);
        }
      }
      for (int s = 0; phase == 0 && s < std::lround(3.0 / f.spec.dt); ++s) sim.step();
    }
  }
  // The sizes round-trip through the scene writer, and the flight with them.
  const std::string text = scene_to_toml(f.spec);
  EXPECT_NE(text.find("sizes = [["), std::string::npos);
  const SceneSpec back = load_scene_string(text, "written.toml", dir);
  std::string diff;
  EXPECT_TRUE(scene_equal(f.spec, back, &diff)) << diff;
  Simulation a(f.spec, "custom"), b(back, "custom");
  for (int s = 0; s < 60; ++s) a.step(), b.step();
  EXPECT_EQ(a.state_hash(), b.state_hash());
  // A state saved with them restores into a simulation of the written scene.
  Simulation restored(back, "custom");
  restored.restore_state(a.save_state());
  for (int s = 0; s < 30; ++s) a.step(), restored.step();
  EXPECT_EQ(a.state_hash(), restored.state_hash());
  fs::remove_all(dir);
}

TEST(HouseMesh, ChimneyAndRodsInMeshCoordinates) {
  if (!have_models())
    LAHAUT_SKIP_OR_FAIL_IN_CI("needs Debian's assimp-testmodels (" << kModels << ")");
  SceneSpec spec = resolve_scene("seed");
  const assets::MeshData mesh = assets::load_mesh(kModels / "OBJ/box.obj");
  const HouseFit k = house_fit(mesh, spec.house.size);
  const Vec3 chimney{0.1, 0.5, 0.2}, rod{0.0, 0.3, 0.45};  // box.obj spans -0.5..0.5
  spec.house.chimney = chimney;
  spec.house.chimney_in_mesh = true;
  spec.curtains.count = 1;
  spec.curtains.width = 0.5;
  spec.curtains.rods = {rod};
  spec.curtains.rods_in_mesh = true;
  std::vector<std::string> notices;
  fit_house_mesh(spec, mesh, notices);
  EXPECT_TRUE(notices.empty());
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(spec.house.chimney[a], k.apply(chimney)[a], 1e-9);
    EXPECT_NEAR(spec.curtains.rods[0][a], k.apply(rod)[a], 1e-9);
  }
  EXPECT_FALSE(spec.house.chimney_in_mesh);  // the house frame from here on
}

TEST(HouseMesh, AChimneyNodeNotInTheMeshIsRefused) {
  const fs::path dir = test::fresh_dir("house_node");
  SceneSpec spec = resolve_scene("seed");
  spec.house.chimney_node = "flue";
  std::vector<std::string> notices;
  try {
    fit_house_mesh(spec, assets::load_mesh(write_named_house(dir)), notices);
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("'flue' is not a part"), std::string::npos) << e.what();
  }
  spec.house.chimney_node = "CHIMNEY";  // any case
  EXPECT_NO_THROW(fit_house_mesh(spec, assets::load_mesh(write_named_house(dir)), notices));
  fs::remove_all(dir);
}

// The seed with a house mesh: the house dropped from 0.5 above the ground lands on its footprint;
// with heavy balloons tied to its chimney, they fall on its roof and stay on it.
class HouseMeshFlight : public ::testing::TestWithParam<std::string> {};

TEST_P(HouseMeshFlight, LandsOnItsFootprint) {
  if (!have_models())
    LAHAUT_SKIP_OR_FAIL_IN_CI("needs Debian's assimp-testmodels (" << kModels << ")");
  for (const std::string& m : {std::string("Collada/duck.dae"), std::string("PLY/Wuson.ply")}) {
    SceneSpec spec = fit(kModels / m).spec;
    spec.balloons.count = 0;
    spec.house.position.y = spec.ground.height + 0.5;
    Simulation sim(spec, GetParam());
    for (int i = 0; i < std::lround(3.0 / spec.dt); ++i) sim.step();
    EXPECT_NEAR(sim.snapshot().house_position.y, spec.ground.height, 0.01)
        << m << " on " << GetParam();
    EXPECT_NEAR(sim.snapshot().house_velocity.y, 0.0, 0.01) << m;
  }
}

TEST_P(HouseMeshFlight, BalloonsDoNotSinkIntoTheRoof) {
  if (!have_models())
    LAHAUT_SKIP_OR_FAIL_IN_CI("needs Debian's assimp-testmodels (" << kModels << ")");
  const Fitted f = fit(kModels / "Collada/duck.dae");
  SceneSpec spec = f.spec;
  spec.house.fixed = true;
  spec.balloons.count = 12;
  spec.balloons.buoyancy = -2.0;  // heavier than air: they fall on the roof
  spec.strings.length = 0.8;
  spec.strings.length_jitter = 0.2;
  spec.house.chimney.y += 1.5;  // tied above the duck's head, so they start above it
  Simulation sim(spec, GetParam());
  double worst = INFINITY;  // the lowest a balloon's bottom came below the roof under it
  int over_roof = 0;
  for (int i = 0; i < std::lround(4.0 / spec.dt); ++i) {
    sim.step();
    const Vec3 house(sim.snapshot().house_position);
    for (const BalloonView& b : sim.snapshot().balloons) {
      const Vec3 c = Vec3(b.position) - house;
      const double top = top_over(f.mesh, f.vertices, c.x, c.z);
      if (!std::isfinite(top) || c.y < top - spec.house.size.y * 0.5)
        continue;  // beside, or under a overhang
      ++over_roof;
      worst = std::min(worst, (c.y - b.radius) - top);
    }
  }
  EXPECT_GT(over_roof, 0) << "no balloon came over the roof";
  const double radius = spec.balloons.radius * spec.balloons.scale_min;
  // The accuracy bound on overlaps (5% of a radius): measured, none came below the roof at all.
  EXPECT_GT(worst, -0.05 * radius) << GetParam() << ": a balloon sank into the roof by " << -worst;
}

INSTANTIATE_TEST_SUITE_P(Backends, HouseMeshFlight, ::testing::ValuesIn(backend_names()));

// A user balloon, whatever its size, covers the two spheres as the generated one does: its bounds
// become balloon.obj's (the big sphere of radius 1 at the origin, the knot's tip below), and its
// normals stay unit length.
TEST(BalloonMesh, AnySizeIsFittedToTheTwoSpheres) {
  if (!have_models())
    LAHAUT_SKIP_OR_FAIL_IN_CI("needs Debian's assimp-testmodels (" << kModels << ")");
  const assets::MeshData ours = assets::load_mesh(assets::asset_path("meshes/balloon.obj"));
  for (const std::string& m : {std::string("PLY/Wuson.ply"), std::string("Collada/duck.dae")}) {
    assets::MeshData b = assets::load_mesh(kModels / m);
    assets::fit_balloon(b);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(b.bounds_min[a], ours.bounds_min[a], 1e-3) << m << " axis " << a;
      EXPECT_NEAR(b.bounds_max[a], ours.bounds_max[a], 1e-3) << m << " axis " << a;
    }
    for (const assets::Vertex& v : b.vertices) ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f) << m;
  }
}

// The command line: --house-mesh and a scene's [meshes] house give the same flight; step --json
// says where the anchor and the collider are; bad meshes are one line and exit 2.
TEST(HouseMeshCli, OptionAndSceneTableFlyTheSame) {
  const fs::path dir = test::fresh_dir("house_cli");
  const fs::path mesh = write_named_house(dir);
  {
    std::ofstream s(dir / "with_mesh.toml");
    s << "extends = \"seed\"\n[meshes]\nhouse = \"named_house.obj\"\n";
  }
  for (const std::string& backend : backend_names()) {
    const auto a = test::run_lahaut_argv({"step", "--scene", "seed", "--house-mesh", mesh.string(),
                                          "--backend", backend, "--seconds", "1", "--json"},
                                         dir);
    const auto b = test::run_lahaut_argv({"step", "--scene", (dir / "with_mesh.toml").string(),
                                          "--backend", backend, "--seconds", "1", "--json"},
                                         dir);
    const auto plain = test::run_lahaut_argv(
        {"step", "--scene", "seed", "--backend", backend, "--seconds", "1", "--json"}, dir);
    ASSERT_EQ(a.exit_code, 0) << a.err;
    ASSERT_EQ(b.exit_code, 0) << b.err;
    const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out),
               jp = nlohmann::json::parse(plain.out);
    EXPECT_EQ(ja["state_hash"], jb["state_hash"]) << backend;
    EXPECT_NE(ja["state_hash"], jp["state_hash"]) << backend << ": the mesh changes the physics";
    // The anchor and bounds, world: the house's position plus the fitted chimney and box.
    const SceneSpec fitted = fit(mesh).spec;
    const auto pos = ja["house_position"];
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(ja["house_anchor"][i].get<double>(),
                  pos[i].get<double>() + fitted.house.chimney[i], 1e-6);
    EXPECT_NEAR(ja["house_bounds"][1][1].get<double>() - ja["house_bounds"][0][1].get<double>(),
                fitted.house.size.y, 1e-9);
    EXPECT_NEAR(ja["house_bounds"][0][1].get<double>(), pos[1].get<double>(), 1e-9);
  }
  for (const char* command :
       {"bench", "compare", "export"}) {  // every scene-running command has them
    const auto help = test::run_lahaut_argv({command, "--help"}, dir);
    EXPECT_NE(help.out.find("--house-mesh"), std::string::npos) << command;
    EXPECT_NE(help.out.find("--balloon-mesh"), std::string::npos) << command;
  }
  fs::remove_all(dir);
}

// Bad house meshes, and bad curtains.sizes, as a user meets them.
TEST(HouseMeshCli, BadHouseMeshesAreOneLineAndExitTwo) {
  const fs::path dir = test::fresh_dir("house_bad");
  const fs::path mesh = write_named_house(dir);
  {
    std::ofstream s(dir / "bad_node.toml");
    s << "extends = \"seed\"\n[house]\nchimney_node = \"flue\"\n[meshes]\nhouse = "
         "\"named_house.obj\"\n";
  }
  {
    std::ofstream s(dir / "bad_sizes.toml");  // the seed has two rods: one size is one too few
    s << "extends = \"seed\"\n[curtains]\nsizes = [[1.0, 1.0]]\n";
  }
  const std::string no_triangles = std::string(LAHAUT_TEST_DATA) + "/bad/no_triangles.obj";
  const std::vector<std::vector<std::string>> runs = {
      {"step", "--scene", (dir / "bad_node.toml").string()},
      {"step", "--scene", (dir / "bad_sizes.toml").string()},
      {"export", "--scene", (dir / "bad_sizes.toml").string(), "--out", (dir / "out.glb").string()},
      {"step", "--house-mesh", no_triangles},
      {"export", "--house-mesh", no_triangles, "--out", (dir / "out.glb").string()},
  };
  for (const auto& args : runs) {
    const auto r = test::run_lahaut_argv(args, dir);
    EXPECT_EQ(r.exit_code, 2) << args[1] << " " << args[2] << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "out.glb"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lahaut
