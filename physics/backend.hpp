// The one interface both solvers implement: build from a SceneSpec, step with controls,
// fill a snapshot, report statistics and a state hash.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "scene_spec.hpp"
#include "snapshot.hpp"
#include "world_state.hpp"

namespace lahaut {

// Inputs for one step. add/release are counts of balloons to add at the chimney or to
// release (the most recently attached first) during this step.
struct Controls {
  Vec3 thrust{0.0, 0.0, 0.0};  // already capped by the caller (see forces::cap_thrust)
  int add_balloons = 0;
  int release_balloons = 0;
};

struct StepStats {
  double step_ms = 0.0;             // wall time of the last step
  double step_cpu_ms = 0.0;         // CPU time of the stepping thread in the last step
  double max_string_stretch = 0.0;  // max over attached strings of |knot - anchor| / length - 1, >= 0
  double max_penetration = 0.0;     // deepest balloon-balloon overlap after the step (scene units)
  double max_penetration_ratio = 0.0;  // the same divided by the radius of the smaller sphere involved
  // Deepest penetration of a string segment (a capsule of strings.radius) into a balloon sphere
  // other than its own balloon's, after the step, in string radii (0: none; 1: the segment's
  // axis touches the sphere; a sleeping string counts as its chord from anchor to knot).
  double max_string_penetration = 0.0;
  int balloons_attached = 0;
  int balloons_free = 0;            // released and not yet removed
  int strings_awake = 0;            // strings simulated at full resolution this step
  int contacts = 0;                 // balloon-balloon sphere pairs in contact
  double kinetic_energy = 0.0;      // house + balloons + string particles + curtains
  // The force the balloons put on the house, the mean over the last step: under house.lift_model
  // "tethers" the pull of their tethers (and, on the custom backend, their pushes on its walls;
  // at rest its sum balances the house's weight), under "seed" the formula's lift.
  Vec3 house_pull{0.0};
  bool diverged = false;
  std::string divergence;           // which part diverged and why, when diverged
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string_view name() const = 0;
  // Rebuild the world from scratch.
  virtual void build(const SceneSpec& spec) = 0;
  // Take the live keys (scene_keys.hpp: Key::live, copied by scene_keys::copy_live) from spec
  // without rebuilding; every other key (counts, sizes, masses) is ignored until the next build.
  virtual void update_params(const SceneSpec& spec) = 0;
  // Advance by dt (the scene's substeps happen inside).
  virtual void step(double dt, const Controls& controls) = 0;
  virtual void snapshot(WorldSnapshot& out) const = 0;
  virtual StepStats stats() const = 0;
  virtual uint64_t state_hash() const = 0;
  virtual double time() const = 0;
  // Threads a step may use (`lahaut bench --threads`); a backend that cannot use more ignores
  // it. The custom backend's results do not depend on it.
  virtual void set_threads(int /*threads*/) {}
  // Threads its steps use now: at most what set_threads allowed (the custom backend takes a
  // second one only where a step has enough work to share).
  virtual int threads() const { return 1; }
  // The whole state of the world, scene and live parameters included: restore_state of these
  // bytes (on any backend object of the same kind, built or not) continues exactly as this one
  // would, bit for bit (docs/robustness.md says how each backend does it). restore_state throws
  // StateError (state_io.hpp) on bytes it cannot take, leaving the backend as it was.
  virtual std::vector<uint8_t> save_state() const = 0;
  virtual void restore_state(const std::vector<uint8_t>& state) = 0;
  // Whether restore_state replays the steps since the build (taking as long as they took) instead
  // of copying the state back: Bullet's does. Where it does, the sandbox's checkpoints restore by
  // build_from instead (Simulation::restore_state's `instant`): at once, not bit for bit.
  virtual bool restore_replays() const { return false; }
  // The hot swap (Simulation::switch_backend): the world's state in backend-neutral numbers
  // (world_state.hpp), and a world of `spec` built as that state has it instead of at t = 0.
  // Any backend's export builds on any backend: positions carry over to float precision (Bullet
  // keeps floats), what a backend keeps beyond the state (caches, sleep) starts afresh.
  // build_from throws StateError on a state whose arrays disagree with their counts, leaving the
  // backend as it was.
  virtual WorldState export_state() const = 0;
  virtual void build_from(const SceneSpec& spec, const WorldState& state) = 0;
};

// The backend registry (backend_factory.cpp). make_backend takes any name of
// all_backend_names() and throws std::invalid_argument for any other.
std::unique_ptr<Backend> make_backend(std::string_view name);
// The backends offered to users, in order ("custom", "bullet"): --backend, the sandbox's menu.
std::vector<std::string> backend_names();
// The references, for measurements only ("bullet-plain"): bench and compare --with-plain.
std::vector<std::string> reference_backend_names();
std::vector<std::string> all_backend_names();  // both of the above, offered ones first
// The offered backend a reference is the baseline of ("bullet-plain" -> "bullet"); "" for others.
std::string reference_of(std::string_view reference);
// The other offered backend: what the sandbox switches to and compares against.
std::string other_backend(std::string_view name);

}  // namespace lahaut
