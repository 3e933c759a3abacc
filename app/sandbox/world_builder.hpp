// Builds a Simulation on a worker thread, so that the sandbox's window keeps drawing (a progress
// line) and answering while a large world is laid out: up with 20,000 balloons takes seconds on
// custom and minutes on Bullet. GL-free: the window's side is in sandbox_app.cpp.
#pragma once

#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <string>
#include <thread>

#include "physics/scene_spec.hpp"
#include "sim/simulation.hpp"

namespace lahaut::sandbox {

// Worlds of this many balloons or more are built beside the window, at the start and on a reset,
// a backend switch or a scene load (below it a build takes well under a second on custom).
inline constexpr int kBuildBesideFrom = 2000;
inline bool builds_beside(const SceneSpec& spec) { return spec.balloons.count >= kBuildBesideFrom; }

class WorldBuilder {
 public:
  WorldBuilder() = default;
  WorldBuilder(const WorldBuilder&) = delete;
  WorldBuilder& operator=(const WorldBuilder&) = delete;
  ~WorldBuilder();  // waits for a build under way (a Simulation cannot be abandoned mid-build)

  // Starts building `spec` on `backend`; one build at a time.
  void start(SceneSpec spec, std::string backend);
  // Starts a hot swap of `sim` to `backend` (Simulation::switch_backend); `sim` must not be
  // stepped or read until take_swap() returns.
  void start_swap(Simulation& sim, std::string backend);
  // Once the swap is done (waits for it otherwise); rethrows what it threw (the world unchanged).
  void take_swap();
  bool busy() const { return thread_.joinable() && !done_.load(std::memory_order_acquire); }
  bool started() const { return thread_.joinable(); }
  double seconds() const;  // since start()
  // "up: 20,000 balloons on bullet"
  const std::string& what() const { return what_; }
  // The progress line the window shows while busy: "building up: 20,000 balloons on bullet, 3 s".
  std::string progress_line() const;
  // Once the build is done (waits for it otherwise): the Simulation, or what the build threw.
  std::unique_ptr<Simulation> take();

 private:
  std::thread thread_;
  std::atomic<bool> done_{false};
  std::unique_ptr<Simulation> built_;
  std::exception_ptr error_;
  std::string what_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace lahaut::sandbox
