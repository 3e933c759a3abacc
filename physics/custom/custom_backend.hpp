// CustomBackend: the hand-written solver, the original project's methods made sound and fast.
// Each step: the house (semi-implicit Euler, the original's lift model) and the balloons (forces,
// Verlet-listed contacts, tether, ground and house box; velocity pass then position projection)
// in substeps of at most kMaxSubstep; then the strings (backward Euler, one constant tridiagonal
// solve per awake string, stable at any step) and the curtains in their own substeps. Parts live
// in physics/custom/*, one role each.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend.hpp"
#include "balloon_factory.hpp"
#include "divergence.hpp"
#include "custom/balloon_set.hpp"
#include "custom/balloon_solver.hpp"
#include "custom/curtains.hpp"
#include "custom/house.hpp"
#include "custom/strings.hpp"
#include "string_capsules.hpp"

namespace lahaut {

class CustomBackend : public Backend {
 public:
  CustomBackend();
  ~CustomBackend() override;
  CustomBackend(const CustomBackend&) = delete;
  CustomBackend& operator=(const CustomBackend&) = delete;

  std::string_view name() const override { return "custom"; }
  void build(const SceneSpec& spec) override;
  void update_params(const SceneSpec& spec) override;
  // Adds (at the chimney, while there is capacity; beyond it "add" does nothing and draws no
  // random numbers) and releases (most recently attached first) happen at the start of the step.
  // Once diverged, stepping changes nothing.
  void step(double dt, const Controls& controls) override;
  // Non-finite values never reach the snapshot: they are written as 0.
  void snapshot(WorldSnapshot& out) const override;
  StepStats stats() const override { return stats_; }
  uint64_t state_hash() const override;
  double time() const override { return time_; }
  // Every array, bit for bit (custom_state.cpp).
  std::vector<uint8_t> save_state() const override;
  void restore_state(const std::vector<uint8_t>& state) override;
  // The hot swap (custom_world_state.cpp): a sleeping string is exported as its straight line;
  // a world built from a state has every string awake and its solver's order made afresh.
  WorldState export_state() const override;
  void build_from(const SceneSpec& spec, const WorldState& state) override;
  // 1 or 2: a second thread takes half of the balloons' slot passes, of the contact sweeps
  // (the pairs of one half of the canopy, while the caller does the other half's, then the pairs
  // across on one thread) and of the awake strings; the results are the same either way.
  // A second thread is used only while the scene has kParallelFromBalloons balloons or more:
  // below that a step's jobs are too short to pay for handing half of each over (two threads
  // made `up`, 400 balloons, ten times slower), so a small scene keeps to one by itself.
  void set_threads(int threads) override;
  int threads() const override { return parallel_ ? 2 : 1; }
  static constexpr int kParallelFromBalloons = 4000;

  // Access to the parts, for tests and tools (writing into them is for tests).
  const SceneSpec& spec() const { return spec_; }
  const custom::HouseState& house() const { return house_; }
  const custom::BalloonSet& balloons() const { return balloons_; }
  custom::BalloonSet& balloons() { return balloons_; }
  const custom::StringSet& strings() const { return strings_; }
  custom::StringSet& strings() { return strings_; }
  const custom::CurtainSet& curtains() const { return curtains_; }
  int64_t steps() const { return steps_; }

  const custom::BalloonSolver& solver() const { return solver_; }
  // The house and balloons substep at most this long (the scene's substeps may ask for more).
  // A buoyant pile's overlaps shrink as the square of the substep; at 1/60 s two over-relaxed
  // sweeps keep the film's canopy within 5% of a radius (docs/performance.md).
  static constexpr double kMaxSubstep = 1.0 / 60.0;
  // Substeps per step of dt for this scene.
  int substeps(double dt) const;
  // A released balloon rises through the canopy while the canopy around it is at rest: substeps
  // of h are split so that no free balloon within the canopy's reach (and no attached one) moves more than this many
  // of the smallest radius per substep relative to the house (at most kMaxCrossingSplit times),
  // and the projection sweeps resolve what it runs into as they do for a canopy at rest. In
  // `lahaut compare --scene up` the second after the release went from 6.5% overlaps at one
  // substep to 3.3% (0.035 gives 2.1%, 0.02 gives 2.9% overall, the boost's). Attached balloons
  // count too (every one, relative to the house): a canopy swung hard or dragged fast packs into
  // itself the same way (`up` at 1,000 balloons: 15% overlaps at one substep, 2.9% split).
  static constexpr double kCrossingStride = 0.05;
  static constexpr int kMaxCrossingSplit = 8;
  int crossing_split(double h) const;
  // A speed beyond this (scene units per second) or a position beyond kMaxDistance is divergence.
  static constexpr double kMaxSpeed = 1e4;
  static constexpr double kMaxDistance = 1e7;
  // An attached string stretched beyond this (|knot - anchor| / length - 1) is divergence.
  static constexpr double kMaxStretch = kMaxStringStretch;

 private:
  void substep(double h, const Vec3& thrust);
  void add_balloon();
  void release_balloon();
  void remove_expired();
  void measure(double step_ms);
  void start_fresh();  // the end of build() and build_from(): no stats, no findings, a new step
  void watch();  // after measure() in step(): the garbage-while-finite bounds
  std::string find_divergence() const;
  std::string find_overstretched() const;
  std::string divergence_report(const char* part, int index, const char* why) const;
  custom::HouseFrame house_frame() const;
  // strings.collide (string_collisions.cpp): after the strings' step, their capsules pushed out
  // of the balloons' spheres (and the house box; each other's under "all"), the reaction on the
  // balloons. A sleeping string is its chord: one a balloon entered wakes and is pushed; a string
  // in contact stays awake (its sleep clock restarts), so none sleeps draped through a balloon.
  void collide_strings();
  // The capsule grid over the balloons' spheres as they are now.
  void index_spheres();
  // Deepest string penetration into another balloon's sphere, in string radii (StepStats).
  double string_penetration();

  SceneSpec spec_;
  std::optional<BalloonFactory> factory_;  // reads spec_, so it lives beside it
  custom::HouseState house_;
  custom::BalloonSet balloons_;
  std::unique_ptr<custom::Worker> worker_ = std::make_unique<custom::Worker>();
  int threads_allowed_ = 1;  // set_threads's
  bool parallel_ = false;    // the worker is handed to the solver and the strings
  // Hands the worker to the parts, or takes it back, as the balloon count now asks (again:
  // whatever they hold now, as new parts hold none).
  void choose_threads(bool again = false);
  custom::BalloonSolver solver_;
  AirGusts gusts_;  // follows spec_.air and spec_.seed, at each step
  custom::StringSet strings_;
  custom::CurtainSet curtains_;
  std::vector<uint8_t> keep_;
  string_capsules::SphereIndex capsules_;  // scratch of the string collisions and their measure
  std::vector<string_capsules::Sphere> capsule_spheres_;
  std::vector<Vec3> string_reaction_;
  std::vector<double> inv_mass_;
  string_capsules::RollingMeasure string_measure_;
  Vec3 thrust_{0.0};
  double time_ = 0.0;
  double last_dt_ = 0.0;  // of the last step, for the divergence message
  int64_t steps_ = 0;
  int n_attached_ = 0;  // during a step
  double lift_units_ = 0.0;  // their lift factors added up (forces::house_lift)
  Vec3 house_wind_{0.0};  // the air at the house during a step: air.wind and the gusts there
  StepStats stats_;
  SoundnessWatch watch_;       // finite but garbage (divergence.hpp), after each step
  std::string watch_finding_;  // its report once it fired: kept across save/restore
};

}  // namespace lahaut
