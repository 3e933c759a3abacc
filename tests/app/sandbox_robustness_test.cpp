// Bad input in the sandbox, through its own logic (app/sandbox/actions.cpp and param_edit.cpp,
// compiled in) on the real simulation: a bad scene loaded, and a bad value typed into a slider
// (ImGui's ctrl+click takes any text). The error text must be what the GUI shows (load_error,
// param_error), and the running scene must go on stepping with finite values.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <thread>

#include "physics/divergence.hpp"
#include "physics/scene_keys.hpp"
#include "physics/scene_toml.hpp"
#include "sandbox/param_edit.hpp"
#include "sandbox/sandbox_state.hpp"
#include "sandbox/world_builder.hpp"

namespace {

using namespace lahaut;
using namespace lahaut::sandbox;

const ParamRow& row(std::string_view panel, std::string_view label) {
  for (const ParamRow& r : param_rows())
    if (r.panel == panel && r.label == label) return r;
  throw std::runtime_error("no row " + std::string(label));
}

class SandboxBadInput : public ::testing::Test {
 protected:
  void SetUp() override { init_state(s_, resolve_scene("seed"), "custom", "seed"); }

  // Steps the running scene and checks it went on: time advanced and the house is finite.
  void expect_still_stepping(int steps = 30) {
    const double t0 = s_.sim->time();
    for (int i = 0; i < steps; ++i) s_.sim->step();
    EXPECT_NEAR(s_.sim->time() - t0, steps * s_.sim->spec().dt, 1e-9);
    EXPECT_FALSE(s_.sim->diverged()) << s_.sim->stats().divergence;
    const Vec3 p = s_.sim->snapshot().house_position;
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  }

  SandboxState s_;
};

TEST_F(SandboxBadInput, ABadSceneFileShowsItsErrorAndKeepsTheRunningScene) {
  expect_still_stepping();
  const std::string bad = std::string(LAHAUT_TEST_DATA) + "/scenes/nan_value.toml";
  EXPECT_FALSE(load_scene_into(s_, bad));
  EXPECT_EQ(s_.load_error, bad + ":4: 'air.density' must be finite, got nan");
  EXPECT_NE(s_.status.find("kept seed"), std::string::npos) << s_.status;
  EXPECT_EQ(s_.sim->spec().name, "seed");
  EXPECT_EQ(s_.scene_source, "seed");
  expect_still_stepping();
  // A good scene afterwards loads and clears the error.
  EXPECT_TRUE(load_scene_into(s_, "balloon"));
  EXPECT_EQ(s_.load_error, "");
  EXPECT_EQ(s_.sim->spec().name, "balloon");
}

// A scene's house mesh shapes its physics in the sandbox as in the commands (read_scene_files):
// fitted into the house box, the strings tied to its highest point with a notice on the status
// line; one that is not there is refused with its error and the running scene kept.
TEST_F(SandboxBadInput, ASceneHouseMeshIsFittedOrItsErrorShown) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lahaut_sandbox_house_mesh";
  std::filesystem::create_directories(dir);
  {
    std::ofstream mesh(dir / "slab.obj");  // a closed 2 x 1 x 1.5 box: its top is at y = 1
    mesh << "v -1 0 -0.75\nv 1 0 -0.75\nv 1 0 0.75\nv -1 0 0.75\n"
            "v -1 1 -0.75\nv 1 1 -0.75\nv 1 1 0.75\nv -1 1 0.75\n"
            "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
            "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
    std::ofstream(dir / "slab.toml") << "extends = \"seed\"\n[meshes]\nhouse = \"slab.obj\"\n";
    std::ofstream(dir / "missing.toml") << "extends = \"seed\"\n[meshes]\nhouse = \"missing.obj\"\n";
  }
  ASSERT_TRUE(load_scene_into(s_, (dir / "slab.toml").string())) << s_.load_error;
  const SceneSpec& spec = s_.sim->spec();
  const Vec3 box = resolve_scene("seed").house.size;
  const double scale = std::min(box.x / 2.0, box.z / 1.5);  // its footprint fills the box
  EXPECT_NEAR(spec.house.size.y, scale, 1e-9);
  EXPECT_FALSE(spec.house.hull.empty());
  EXPECT_NEAR(spec.house.chimney.y, scale, 1e-9);  // its highest point
  EXPECT_NE(s_.status.find("notice: house mesh"), std::string::npos) << s_.status;
  expect_still_stepping();

  EXPECT_FALSE(load_scene_into(s_, (dir / "missing.toml").string()));
  EXPECT_NE(s_.load_error.find("missing.obj"), std::string::npos) << s_.load_error;
  EXPECT_EQ(s_.load_error.find('\n'), std::string::npos);
  EXPECT_NEAR(s_.sim->spec().house.size.y, scale, 1e-9);  // the slab house still runs
  std::filesystem::remove_all(dir);
}

TEST_F(SandboxBadInput, ASceneTooLargeForMemoryIsRefusedBeforeItIsBuilt) {
  const std::string bad = std::string(LAHAUT_TEST_DATA) + "/scenes/huge_count.toml";
  EXPECT_FALSE(load_scene_into(s_, bad));
  EXPECT_NE(s_.load_error.find(bad + ":4: balloons.count = 1000000000 needs about"), std::string::npos)
      << s_.load_error;
  EXPECT_EQ(s_.load_error.find('\n'), std::string::npos);
  expect_still_stepping();
}

TEST_F(SandboxBadInput, ATypedNanIsRefusedAndNeverReachesThePhysics) {
  const ParamRow& lift = row("Balloons", "lift");
  const double before = s_.sim->spec().balloons.lift;
  EXPECT_FALSE(set_param(s_, lift, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(s_.param_error, "Balloons > lift: nan refused (not a finite number); kept " +
                                scene_keys::format_double(before));
  EXPECT_EQ(s_.sim->spec().balloons.lift, before);
  EXPECT_EQ(s_.tunables.scene.balloons.lift, before);
  EXPECT_FALSE(set_param(s_, row("Air", "wind x"), std::numeric_limits<double>::infinity()));
  EXPECT_NE(s_.param_error.find("Air > wind x: inf refused"), std::string::npos) << s_.param_error;
  EXPECT_TRUE(std::isfinite(s_.sim->spec().air.wind.x));
  expect_still_stepping();
}

TEST_F(SandboxBadInput, ATypedAbsurdValueIsClampedToTheSlidersRange) {
  const ParamRow& lift = row("Balloons", "lift");
  EXPECT_TRUE(set_param(s_, lift, 1e308));
  const double hi = slider_high(lift, s_.defaults);
  EXPECT_EQ(s_.sim->spec().balloons.lift, hi);
  EXPECT_EQ(s_.param_error, "Balloons > lift: 1e+308 is outside [0.001, " + scene_keys::format_double(hi) +
                                "]; clamped to " + scene_keys::format_double(hi));
  EXPECT_TRUE(set_param(s_, row("Balloons", "restitution"), -5.0));
  EXPECT_EQ(s_.sim->spec().balloons.restitution, 0.0);
  // A value in range clears the message.
  EXPECT_TRUE(set_param(s_, lift, 1.0));
  EXPECT_EQ(s_.param_error, "");
  EXPECT_EQ(s_.sim->spec().balloons.lift, 1.0);
  expect_still_stepping();
}

TEST_F(SandboxBadInput, TypedAnimationValuesAreCheckedToo) {
  const ParamRow& cohesion = row("Flock", "cohesion");
  const float before = s_.sim->anim_spec().flock.cohesion;
  EXPECT_FALSE(set_param(s_, cohesion, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_NE(s_.param_error.find("Flock > cohesion: nan refused"), std::string::npos) << s_.param_error;
  EXPECT_EQ(s_.sim->anim_spec().flock.cohesion, before);
  EXPECT_TRUE(set_param(s_, cohesion, 1e30));
  EXPECT_EQ(s_.sim->anim_spec().flock.cohesion, 2.0f);  // the row's top
  EXPECT_NE(s_.param_error.find("clamped to 2"), std::string::npos) << s_.param_error;
  EXPECT_TRUE(set_param(s_, row("Flock", "birds"), 1000000));
  EXPECT_EQ(s_.sim->anim_spec().flock.count, 2000);
  EXPECT_EQ(s_.sim->anim().flock_figures().birds, 2000);  // re-spawned
  EXPECT_NE(s_.param_error.find("Flock > birds: 1000000 is outside [0, 2000]"), std::string::npos)
      << s_.param_error;
  // Steer-to-avoid is a checkbox of the same table: off, then the running flock has it off.
  EXPECT_TRUE(set_param(s_, row("Flock", "steer to avoid"), 0.0));
  EXPECT_FALSE(s_.sim->anim_spec().flock.steer_to_avoid);
  EXPECT_FALSE(s_.sim->anim().flock().spec().steer_to_avoid);
  expect_still_stepping(10);
}

// Shift+A a hundred times on up (ten balloons a press, a few steps between presses): every added
// balloon finds room and the flight is sound or reported, never garbage. Past the scene's capacity (balloon, a fixed house: 65) the status bar says the canopy
// is full.
TEST(SandboxAddBalloons, AHundredPressesAreSoundOrSaidAndAFullCanopySaysSo) {
  SandboxState s;
  init_state(s, resolve_scene("up"), "custom", "up");
  const int before = static_cast<int>(s.sim->snapshot().balloons.size());
  double worst = 0.0;
  for (int press = 0; press < 100; ++press) {
    perform(s, Action::kAddTen);
    for (int k = 0; k < 5; ++k) {
      s.sim->step();
      worst = std::max(worst, s.sim->stats().max_penetration_ratio);
    }
  }
  if (s.sim->diverged()) {
    EXPECT_FALSE(s.sim->stats().divergence.empty());
  } else {
    EXPECT_EQ(static_cast<int>(s.sim->snapshot().balloons.size()), before + 1000);
    // Sound or said: within the overlap bound, or the run's maxima (what the stats panel and the
    // summary's within_bounds read) hold the worst it reached. (On the tethers, with the house
    // climbing slowly, one step at about 770 balloons reaches 18% as ten new ones crowd in, and
    // the next two steps take it back under 1%: noticed in docs/physics.md.)
    if (worst >= kAccuracyOverlap) {
      EXPECT_GE(s.sim->maxima().penetration_ratio, worst);
    }
    EXPECT_LT(worst, 0.5) << "far past the bound";
  }

  init_state(s, resolve_scene("balloon"), "custom", "balloon");
  const int capacity = s.sim->spec().balloon_capacity();
  for (int press = 0; press < capacity / 10 + 2; ++press) {
    perform(s, Action::kAddTen);
    s.sim->step();
    ASSERT_LE(static_cast<int>(s.sim->snapshot().balloons.size()), capacity);
  }
  EXPECT_EQ(static_cast<int>(s.sim->snapshot().balloons.size()), capacity);
  EXPECT_NE(s.status.find("the canopy is full: " + std::to_string(capacity)), std::string::npos) << s.status;
  EXPECT_FALSE(s.sim->diverged()) << s.sim->stats().divergence;
}

// The sandbox builds its world beside the window (sandbox_app.cpp draws the progress line while
// busy): the build runs on its own thread, the caller is free meanwhile, and what it built, or
// what the build threw, comes back through take().
TEST(WorldBuilder, BuildsBesideTheCallerAndHandsOverTheWorldOrItsError) {
  SceneSpec spec = resolve_scene("up");
  spec.balloons.count = 5000;
  spec.balloons.capacity = 0;
  WorldBuilder b;
  b.start(spec, "custom");
  EXPECT_TRUE(b.started());
  EXPECT_EQ(b.what(), "up: 5,000 balloons on custom");
  EXPECT_EQ(b.progress_line().rfind("building up: 5,000 balloons on custom, ", 0), 0u) << b.progress_line();
  int polls = 0;
  while (b.busy()) {
    ++polls;  // the window's frames go here
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GT(polls, 0) << "a 5,000-balloon world is not built in an instant";
  SandboxState s;
  init_state(s, b.take(), "up");
  EXPECT_EQ(static_cast<int>(s.sim->snapshot().balloons.size()), 5000);
  EXPECT_EQ(s.tunables.scene.balloons.count, 5000);
  s.sim->step();
  EXPECT_LT(s.sim->stats().max_penetration_ratio, kAccuracyOverlap);

  WorldBuilder bad;
  bad.start(resolve_scene("seed"), "no-such-backend");
  EXPECT_THROW(
      {
        try {
          bad.take();
        } catch (const std::exception& e) {
          EXPECT_NE(std::string(e.what()).find("no-such-backend"), std::string::npos) << e.what();
          throw;
        }
      },
      std::exception);
}

// A reset, a backend switch and a scene load of a large world are asked of the app, which builds
// them beside the window (sandbox_app.cpp: rebuild_beside); the running world stays until the new
// one is there. Below kBuildBesideFrom they happen at once, as before. The backend switch is a
// hot swap (Simulation::switch_backend) run on the running world: the flight goes on.
TEST(WorldBuilder, LargeRebuildsAreAskedForAndHandedOver) {
  SceneSpec spec = resolve_scene("up");
  spec.balloons.count = kBuildBesideFrom;
  spec.balloons.capacity = 0;
  SandboxState s;
  init_state(s, spec, "custom", "up");
  for (int i = 0; i < 10; ++i) s.sim->step();
  const Simulation* running = s.sim.get();

  perform(s, Action::kReset);
  ASSERT_TRUE(s.rebuild_request.has_value());
  EXPECT_EQ(s.sim.get(), running) << "the running world stays while the new one is built";
  EXPECT_EQ(s.sim->steps(), 10);
  const RebuildRequest reset = *s.rebuild_request;
  s.rebuild_request.reset();
  EXPECT_EQ(reset.backend, "custom");
  EXPECT_EQ(reset.spec.balloons.count, kBuildBesideFrom);
  WorldBuilder b;
  b.start(reset.spec, reset.backend);
  finish_rebuild(s, b.take(), reset);
  EXPECT_EQ(s.sim->steps(), 0);
  EXPECT_EQ(static_cast<int>(s.sim->snapshot().balloons.size()), kBuildBesideFrom);
  EXPECT_EQ(s.status, "reset up on custom");

  for (int i = 0; i < 5; ++i) s.sim->step();
  const Simulation* flying = s.sim.get();
  switch_backend(s, "bullet");
  ASSERT_TRUE(s.rebuild_request.has_value());
  EXPECT_EQ(s.sim->backend_name(), "custom");
  const RebuildRequest sw = *s.rebuild_request;
  s.rebuild_request.reset();
  EXPECT_TRUE(sw.swap);
  EXPECT_EQ(sw.backend, "bullet");
  WorldBuilder swapper;
  swapper.start_swap(*s.sim, sw.backend);
  swapper.take_swap();
  finish_swap(s, sw);
  EXPECT_EQ(s.sim.get(), flying) << "a hot swap keeps the Simulation";
  EXPECT_EQ(s.sim->backend_name(), "bullet");
  EXPECT_EQ(s.sim->steps(), 5);
  EXPECT_EQ(static_cast<int>(s.sim->snapshot().balloons.size()), kBuildBesideFrom);
  EXPECT_NE(s.status.find("switched to bullet"), std::string::npos) << s.status;
  // A build that fails keeps the running world and says why.
  perform(s, Action::kReset);
  ASSERT_TRUE(s.rebuild_request.has_value());
  const RebuildRequest again = *s.rebuild_request;
  s.rebuild_request.reset();
  fail_rebuild(s, again, "out of memory");
  EXPECT_EQ(s.sim->backend_name(), "bullet");
  EXPECT_EQ(s.sim->steps(), 5);
  EXPECT_NE(s.status.find("out of memory"), std::string::npos) << s.status;

  // A small world is rebuilt at once.
  SandboxState small;
  init_state(small, resolve_scene("seed"), "custom", "seed");
  small.sim->step();
  perform(small, Action::kReset);
  EXPECT_FALSE(small.rebuild_request.has_value());
  EXPECT_EQ(small.sim->steps(), 0);
}

}  // namespace
