// Simulation: one scene on one backend, stepped at the scene's fixed timestep. The step
// command, the renderer's offline loop and the sandbox all drive the world through it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "physics/backend.hpp"
#include "physics/scene_spec.hpp"
#include "physics/snapshot.hpp"

namespace lahaut {

class Simulation {
 public:
  Simulation(SceneSpec spec, const std::string& backend_name);

  // Controls: thrust is held until changed (capped by the scene's thrust.max); added and
  // released balloons are queued and act on the next step.
  void set_thrust(const Vec3& thrust);
  void add_balloons(int n) { pending_.add_balloons += n; }
  void release_balloons(int n) { pending_.release_balloons += n; }
  const Controls& controls() const { return pending_; }

  // One fixed step of spec().dt. Does nothing once the backend has diverged.
  void step();
  // Steps as many fixed steps as fit in wall_seconds * time_scale (plus what was left over
  // last time), at most max_steps: a slow frame cannot make the simulation spiral.
  int advance(double wall_seconds, double time_scale, int max_steps);

  void reset();                                   // rebuild the same scene on the same backend
  void set_backend(const std::string& name);      // rebuild the same scene on another backend
  void set_spec(SceneSpec spec);                  // rebuild with a new scene
  void apply_live_params(const SceneSpec& spec);  // sliders: no rebuild

  const SceneSpec& spec() const { return spec_; }
  const Backend& backend() const { return *backend_; }
  const std::string& backend_name() const { return backend_name_; }
  const WorldSnapshot& snapshot() const { return snapshot_; }  // refreshed after each step
  StepStats stats() const { return backend_->stats(); }
  bool diverged() const { return backend_->stats().diverged; }
  long steps() const { return steps_; }
  double time() const { return backend_->time(); }
  // Wall milliseconds of every step since the last rebuild.
  const std::vector<double>& step_ms() const { return step_ms_; }

 private:
  void rebuild();
  SceneSpec spec_;
  std::string backend_name_;
  std::unique_ptr<Backend> backend_;
  WorldSnapshot snapshot_;
  Controls pending_;
  double accumulator_ = 0.0;
  long steps_ = 0;
  std::vector<double> step_ms_;
};

double median(std::vector<double> values);
double percentile(std::vector<double> values, double p);  // p in [0, 1]

}  // namespace lahaut
