#include "sandbox/export_job.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "asset_io/asset_error.hpp"
#include "commands/pending_file.hpp"
#include "export/export_meshes.hpp"
#include "export/flight.hpp"
#include "export/gltf_flight.hpp"
#include "physics/scene_error.hpp"
#include "physics/state_io.hpp"
#include "sim/simulation.hpp"

namespace lahaut::sandbox {

namespace {

struct Cancelled {};

}  // namespace

std::string ExportJob::start(const SceneSpec& spec, const std::string& backend, const std::vector<uint8_t>& state,
                             const ExportSettings& s) {
  if (running_) return "an export is running already";
  const std::string ext = std::filesystem::path(s.path).extension().string();
  if (ext != ".glb" && ext != ".gltf") return s.path + ": expected a .glb or .gltf file";
  if (!(s.seconds > 0.0 && s.seconds <= 3600.0)) return "export length: expected 0 to 3600 s";
  if (!(s.fps >= 1.0 && s.fps <= 240.0)) return "export fps: expected 1 to 240";
  if (!(s.scale > 0.0 && std::isfinite(s.scale))) return "export scale: expected a positive number";
  if (thread_.joinable()) thread_.join();
  running_ = true;
  cancel_ = false;
  finished_ = false;
  progress_ = 0.0;
  thread_ = std::thread(&ExportJob::run, this, spec, backend, state, s);
  return "";
}

bool ExportJob::poll(std::string& message) {
  if (!finished_.exchange(false)) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  message = message_;
  return true;
}

void ExportJob::run(SceneSpec spec, std::string backend, std::vector<uint8_t> state, ExportSettings s) {
  std::string message;
  try {
    cli::PendingStream file(s.path);  // fails now on an unwritable path
    Simulation sim(spec, backend);
    if (!state.empty()) sim.restore_state(state);
    const exporter::ExportMeshes meshes = exporter::load_export_meshes(
        {sim.spec().meshes.house, sim.spec().meshes.balloon, sim.spec().meshes.bird_up, sim.spec().meshes.bird_down},
        glm::vec3(sim.spec().house.size));
    exporter::RecordOptions ro;
    ro.frames = std::lround(s.seconds * s.fps) + 1;
    ro.fps = s.fps;
    ro.strings = s.strings;
    ro.scripted = s.script;
    ro.progress = [this](long done, long total) {
      progress_ = static_cast<double>(done) / static_cast<double>(total);
      if (cancel_) throw Cancelled{};
    };
    const exporter::Flight flight = exporter::record_flight(sim, ro);
    if (flight.diverged) throw SceneError("the simulation diverged at t = " + std::to_string(flight.diverged_at) +
                                          " s: " + flight.divergence + "; no file written");
    exporter::WriteOptions wo;
    wo.scale = s.scale;
    wo.binary = std::filesystem::path(s.path).extension() == ".glb";
    wo.version = LAHAUT_VERSION;
    wo.fps = s.fps;
    exporter::GltfStats st;
    const std::vector<unsigned char> bytes = exporter::write_gltf(flight, meshes, wo, &st);
    file.out().write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    file.commit();
    char buf[160];
    std::snprintf(buf, sizeof buf, " (%d frames, %d balloons, %.1f MiB)", st.frames, st.balloons,
                  static_cast<double>(bytes.size()) / (1024.0 * 1024.0));
    message = "exported " + s.path + buf;
  } catch (const Cancelled&) {
    message = "export cancelled: no file written";
  } catch (const std::exception& e) {  // SceneError, AssetError, StateError: one line each
    message = std::string("export failed: ") + e.what();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    message_ = message;
  }
  running_ = false;
  finished_ = true;
}

}  // namespace lahaut::sandbox
