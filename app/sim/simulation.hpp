// Simulation: one scene on one backend, stepped at the scene's fixed timestep. The step
// command, the renderer's offline loop and the sandbox all drive the world through it.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "anim/anim_snapshot.hpp"
#include "anim/anim_world.hpp"
#include "physics/backend.hpp"
#include "physics/scene_keys.hpp"
#include "physics/scene_spec.hpp"
#include "physics/snapshot.hpp"
#include "physics/world_state.hpp"
#include "sim/run_maxima.hpp"

namespace lahaut {

// The animation layer's parameters for a scene: its [flock] and [exhaust] (SceneSpec::flock,
// ::exhaust) with what the file does not give filled in: spec.birds.count birds, starting at
// flock.centre above the house's start, seeded from the scene's seed; the pipes of
// exhaust_pipes on the house's back wall (-size.z / 2), pointing back, puffs evenly phased.
// The step command, the renderer and the sandbox all take it from here: one scene, one flock.
anim::AnimSpec anim_spec_for_scene(const SceneSpec& spec);
// The keys of the animation layer ([birds], [flock], [exhaust]).
bool is_anim_key(const scene_keys::Key& key);

// Simulation::switch_backend refused (the world diverged): the message is one line, for a status
// bar or stderr.
struct SwapError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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
  // The hot swap (simulation_swap.cpp): the world goes on, from where it is, on another backend.
  // The house, balloons (attached or free), strings and curtains carry over (Backend::
  // export_state / build_from: positions move by float rounding, far below a balloon's radius),
  // and so do the time, the step count, the controls, the step records and maxima and the flock.
  // Throws std::invalid_argument for a name that is no backend, SwapError when the world
  // diverged (nothing changes: reset() or set_backend() start it again); the same name does
  // nothing.
  void switch_backend(const std::string& name);
  void set_spec(SceneSpec spec);                  // rebuild with a new scene
  // Sliders: the live keys of `spec` (scene_keys::copy_live) go to the backend and to the flock
  // and exhaust, without a rebuild; a new bird count re-spawns the flock. Other keys are ignored.
  void apply_live_params(const SceneSpec& spec);

  // The whole state: the scene with its live parameters, the backend and its state
  // (Backend::save_state), the steps, the queued controls, the run's maxima. Restoring continues
  // exactly where it was saved, bit for bit, on the backend it was saved on (switching to it).
  // The animation layer's parameters are in it (they are the scene's [flock] and [exhaust]); its
  // birds and particles are not: they start again. restore_state
  // throws StateError on bytes it cannot take and leaves the simulation as it was.
  // `instant`: the world's state when `state` was saved (world_state()); the backend is then built
  // from it (Backend::build_from) instead of restored from the bytes, at once where the bytes'
  // restore replays the run (Backend::restore_replays: Bullet), continuing from the same positions
  // and velocities but not bit for bit (a hot swap's jump). The sandbox's checkpoints use it.
  std::vector<uint8_t> save_state() const;
  void restore_state(const std::vector<uint8_t>& state, const WorldState* instant = nullptr);
  // The world as a backend-neutral state (Backend::export_state) at the Simulation's step count.
  WorldState world_state() const;

  const SceneSpec& spec() const { return spec_; }
  const Backend& backend() const { return *backend_; }
  const std::string& backend_name() const { return backend_name_; }
  const WorldSnapshot& snapshot() const { return snapshot_; }  // refreshed after each step
  StepStats stats() const { return backend_->stats(); }
  bool diverged() const { return backend_->stats().diverged; }
  long steps() const { return steps_; }
  double time() const { return backend_->time(); }
  // Wall milliseconds of the steps since the last rebuild: the last kStepRecords to
  // 2 kStepRecords of them on a long run (bounded_record.hpp), every one on a shorter run.
  const std::vector<double>& step_ms() const { return step_ms_; }
  static constexpr size_t kStepRecords = 1 << 17;  // 36 min of steps at 60 Hz
  // The worst stretch and overlap of every step since the last rebuild.
  const RunMaxima& maxima() const { return maxima_; }

  // The animation layer (flock, exhaust), stepped after each physics step from its snapshot
  // (the motor boosts while the thrust is non-zero). Its time is not in step_ms().
  const anim::AnimWorld& anim() const { return anim_; }
  const AnimSnapshot& anim_snapshot() const { return anim_snapshot_; }  // refreshed after each step
  // Moves both snapshots into `world` and `anim` and takes them afresh (same contents, new
  // buffers). A moved vector keeps its buffer, so a reader that holds pointers into the
  // snapshots (the Python module's numpy views) keeps them valid past the next step by handing
  // them over first: a step, a restore or a new bird count may reallocate the ones in here.
  void hand_over_snapshots(WorldSnapshot& world, AnimSnapshot& anim);
  const anim::AnimSpec& anim_spec() const { return anim_spec_; }
  // The backend's state hash together with the animation layer's parameters: what `lahaut
  // step` reports as the state hash (same scene and seed, same hash; a different flock, a
  // different hash). The birds' positions are not in it: a restored state starts them again.
  uint64_t state_hash() const;
  double anim_ms() const { return anim_ms_; }  // wall ms of the last anim step

 private:
  void rebuild();
  void rebuild_anim();
  SceneSpec spec_;
  std::string backend_name_;
  std::unique_ptr<Backend> backend_;
  WorldSnapshot snapshot_;
  Controls pending_;
  double accumulator_ = 0.0;
  long steps_ = 0;
  std::vector<double> step_ms_;
  RunMaxima maxima_;
  anim::AnimSpec anim_spec_;
  anim::AnimWorld anim_;
  AnimSnapshot anim_snapshot_;
  double anim_ms_ = 0.0;
};

double median(std::vector<double> values);
double percentile(std::vector<double> values, double p);  // p in [0, 1]

}  // namespace lahaut
