// ExportJob: the sandbox's Export section at work: `lahaut export`'s flight (app/export/) recorded
// on a thread of its own, from a Simulation of its own (the running scene from its start, or the
// checkpoint saved by hand), so the sandbox keeps running while it records; progress() feeds the
// panel's bar. The file goes through a PendingStream (commands/pending_file.hpp): written under a
// temporary name and renamed once complete, so a cancelled or failed export leaves no file.
// No GL, no ImGui: tests drive it directly.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "physics/scene_spec.hpp"

namespace lahaut::sandbox {

struct ExportSettings {
  std::string path = "lahaut_flight.glb";  // .glb or .gltf
  double seconds = 10.0;
  double fps = 30.0;
  double scale = 1.0;
  bool from_checkpoint = false;
  bool script = false;  // compare's scripted flight
  int strings = -1;     // -1 all, 0 none, N hero strings
};

class ExportJob {
 public:
  ExportJob() = default;
  // Cancels a running export and waits for its thread. Inline: whatever holds a SandboxState
  // (tests that compile a few sandbox sources) needs none of the exporter to destroy one.
  ~ExportJob() {
    cancel_ = true;
    if (thread_.joinable()) thread_.join();
  }
  ExportJob(const ExportJob&) = delete;
  ExportJob& operator=(const ExportJob&) = delete;

  // Starts an export of `spec` on `backend` from its start, or from `state` (Simulation::
  // save_state bytes) when not empty. Returns "" or why it cannot start (one already running,
  // a bad setting); the outcome comes from poll().
  std::string start(const SceneSpec& spec, const std::string& backend, const std::vector<uint8_t>& state,
                    const ExportSettings& settings);
  bool running() const { return running_; }
  double progress() const { return progress_; }  // 0 .. 1
  void cancel() { cancel_ = true; }
  // Once per finished export: true and its message ("exported FILE (...)" or what went wrong).
  bool poll(std::string& message);

 private:
  void run(SceneSpec spec, std::string backend, std::vector<uint8_t> state, ExportSettings settings);
  std::thread thread_;
  std::atomic<bool> running_{false}, cancel_{false}, finished_{false};
  std::atomic<double> progress_{0.0};
  std::mutex mutex_;
  std::string message_;
};

}  // namespace lahaut::sandbox
