// The sandbox's Export section at work (app/sandbox/export_job.hpp), without a window: an export
// of the running scene finishes on its own thread with the file in place and a status message;
// from a checkpoint it starts there; a cancelled one and a bad path leave no file.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "physics/scene_toml.hpp"
#include "sandbox/export_job.hpp"
#include "sim/simulation.hpp"

namespace lahaut::sandbox {
namespace {

namespace fs = std::filesystem;

std::string wait_for(ExportJob& job) {
  std::string message;
  for (int i = 0; i < 6000 && !job.poll(message); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return message;
}

class SandboxExport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lahaut_sandbox_export_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SandboxExport, AnExportFinishesWithTheFileInPlace) {
  const SceneSpec spec = resolve_scene("seed");
  ExportJob job;
  ExportSettings s;
  s.path = (dir_ / "run.glb").string();
  s.seconds = 1.0;
  ASSERT_EQ(job.start(spec, "custom", {}, s), "");
  const std::string message = wait_for(job);
  EXPECT_EQ(message.rfind("exported " + s.path, 0), 0u) << message;
  EXPECT_FALSE(job.running());
  ASSERT_TRUE(fs::exists(s.path));
  std::ifstream in(s.path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "glTF");
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().filename(), "run.glb");  // no temporary
}

TEST_F(SandboxExport, FromACheckpointTheFlightStartsThere) {
  Simulation sim(resolve_scene("seed"), "custom");
  for (int i = 0; i < 60; ++i) sim.step();
  ExportJob job;
  ExportSettings s;
  s.path = (dir_ / "later.gltf").string();
  s.seconds = 0.5;
  ASSERT_EQ(job.start(sim.spec(), "custom", sim.save_state(), s), "");
  EXPECT_EQ(wait_for(job).rfind("exported", 0), 0u);
  std::ifstream in(s.path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"start_time\""), std::string::npos);
  EXPECT_EQ(text.find("\"start_time\":0.0"), std::string::npos) << "the checkpoint's time, not the start";
}

TEST_F(SandboxExport, ACancelledOrRefusedExportLeavesNoFile) {
  ExportJob job;
  ExportSettings s;
  s.path = (dir_ / "long.glb").string();
  s.seconds = 600.0;
  ASSERT_EQ(job.start(resolve_scene("up"), "custom", {}, s), "");
  EXPECT_NE(job.start(resolve_scene("up"), "custom", {}, s), "");  // one at a time
  job.cancel();
  EXPECT_EQ(wait_for(job), "export cancelled: no file written");
  s.path = (dir_ / "x.obj").string();
  EXPECT_NE(job.start(resolve_scene("seed"), "custom", {}, s).find("expected a .glb or .gltf"), std::string::npos);
  s.path = (dir_ / "missing" / "x.glb").string();
  s.seconds = 0.5;
  ASSERT_EQ(job.start(resolve_scene("seed"), "custom", {}, s), "");
  EXPECT_NE(wait_for(job).find("cannot write"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace lahaut::sandbox
