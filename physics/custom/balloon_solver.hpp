// BalloonSolver: the balloons' substeps. At the start of a step it copies what moves (position,
// velocity, axis, attachment) out of the BalloonSet into its own slots, which it keeps sorted in
// space (Morton order of their cells, redone whenever the contact list is rebuilt): neighbours
// then sit next to each other in memory and the contact sweeps stay in cache. At the end of the
// step it copies the result back, in the BalloonSet's order (the order balloons were attached,
// which the rest of the solver, the snapshot and the state hash rely on).
//
// A substep: forces (buoyancy in thinner air higher up, weight, drag); the velocity pass over
// contacts (ContactList) and the world constraints (tether, ground, house box: remove the
// violating normal velocity relative to what the balloon leans on); the move; the position
// pass (project overlaps, the ground, the box and last the tether, so it holds exactly; each
// correction also takes away the approach that caused it, never more); the axes.
#pragma once

#include <cstdint>
#include <vector>

#include "air_gusts.hpp"
#include "custom/balloon_set.hpp"
#include "custom/contacts.hpp"
#include "custom/worker.hpp"
#include "canopy_shape.hpp"
#include "canopy_shaper.hpp"
#include "scene_spec.hpp"
#include "state_io.hpp"

namespace lahaut::custom {

struct HouseFrame {
  Vec3 position;  // centre of the base
  Vec3 velocity;
  Vec3 size;
  double ground;
  const CanopyShape* canopy = nullptr;  // the art-directed shape, moving with the house (or none)
};

// What measure() finds in the slots.
struct BalloonMeasure {
  ContactMeasure contacts;
  double max_string_stretch = 0.0;  // attached only: |knot - anchor| / length - 1, >= 0
  double kinetic_energy = 0.0;      // of the balloons
  bool sound = true;                // every position and velocity finite and within the bounds
};

class BalloonSolver {
 public:
  // The set changed (balloons added or removed): everything is copied again at the next step.
  void invalidate() { layout_valid_ = false; }
  // Copies the balloons' state into the slots.
  void begin_step(const BalloonSet& b);
  // First half of a substep, with the house at its old position and its new velocity: forces,
  // contact list, velocity constraints, then the move x += h v.
  void solve_velocities(const SceneSpec& spec, const HouseFrame& house, double h);
  // Second half, with the house moved: position projection with its velocity correction, axes.
  void project_positions(const HouseFrame& house, double h);
  // Copies positions, velocities and axes back to the balloons.
  void end_step(BalloonSet& b) const;
  // Contacts, stretch and energy of the slots as they are (after end_step: the balloons' state).
  BalloonMeasure measure(const Vec3& house_p, double mass, double max_speed, double max_distance) const;

  int candidates() const { return contacts_.size(); }
  // The impulse the balloons gave the house in the last substep: what the tethers and the house's
  // walls took from their velocities, the reaction to it (the ground's share left out; the
  // contacts between balloons cancel). Momentum balances: the house takes it (house.lift_model
  // "tethers").
  const Vec3& house_impulse() const { return house_impulse_; }
  // The second thread to share the work with (nullptr: none). Not owned; the results do not
  // depend on it.
  void set_worker(Worker* worker) { worker_ = worker; }
  // The gust field the forces sample (nullptr or off: none) and the time to sample it at, set
  // before each step. Not owned.
  void set_gusts(const AirGusts* gusts, double t) { gusts_ = gusts && gusts->on() ? gusts : nullptr, gust_t_ = t; }
  int64_t rebuilds() const { return rebuilds_; }
  // Everything that carries over from one step to the next (the slots' order, the contact list
  // and what it was built from), for CustomBackend::save_state; balloon_solver_state.cpp.
  void save(StateWriter& w) const;
  void load(StateReader& r);

  // Gauss-Seidel sweeps per substep: velocities (impulses) then positions (projection).
  static constexpr int kVelocityIterations = 1;  // at least 1: its last world pass moves
  static constexpr int kPositionIterations = 3;
  static constexpr int kMaxPositionIterations = 12;  // while a sweep still meets a deep pair
  // The Verlet skin: at least this many radii of the largest balloon, and enough for the
  // fastest relative mover to keep going for about kRebuildSubsteps substeps. Wider keeps the
  // list valid longer but makes it longer.
  static constexpr double kSkin = 0.05;
  static constexpr double kRebuildSubsteps = 8.0;
  // Balloon drag is explicit up to this h c / m (stable below 2; accurate well below 1).
  static constexpr double kExplicitDrag = 0.5;

  // The slots, for tests and benchmarks.
  int slots() const { return n_; }
  const ContactList& contacts() const { return contacts_; }
  const std::vector<Vec3>& slot_positions() const { return p_; }
  const std::vector<Vec3>& slot_velocities() const { return v_; }
  const std::vector<Vec3>& slot_small_offsets() const { return ls_; }
  const std::vector<double>& slot_big_radii() const { return big_; }
  const std::vector<double>& slot_small_radii() const { return small_; }

 private:
  void gather_layout(const BalloonSet& b);
  void rebuild(double margin);
  // [lo, hi) of the slots; move_h > 0 also moves them by move_h v.
  // half: which half of the slots (where its share of house_impulse goes).
  void world_velocities(const HouseFrame& house, int half, int lo, int hi, double move_h);
  void world_positions(const HouseFrame& house, double h, bool axes, int half, int lo, int hi,
                       Vec3& sum, Vec3& vsum);
  // f(half, lo, hi) on both halves of the slots, on two threads when there is a worker.
  template <class F>
  void halves(F&& f);
  // group(0) and group(1) of the contact list (together, with a worker), then group(2).
  template <class F>
  void sweep(F&& group);

  Worker* worker_ = nullptr;
  const AirGusts* gusts_ = nullptr;
  double gust_t_ = 0.0;
  int n_ = 0;
  bool layout_valid_ = false;
  bool list_valid_ = false;
  // Per slot.
  std::vector<Vec3> p_, v_, u_;
  std::vector<Vec3> p0_;      // where the substep started
  std::vector<Vec3> anchor_;  // house frame
  std::vector<double> reach_, offset_, length_, knot_;  // knot_: offset + small radius
  std::vector<uint8_t> attached_;
  std::vector<int32_t> balloon_;  // slot -> balloon
  std::vector<Vec3> ls_;  // small sphere centre minus p: -u offset
  std::vector<double> big_, small_;  // radii
  // Contact list and what it was built from.
  ContactList contacts_;
  std::vector<Vec3> built_;  // sphere centres relative to centroid_ at the last build
  Vec3 centroid_{0.0};       // of the slots' positions as they are
  Vec3 mean_v_{0.0};         // of their velocities at the end of the last substep
  double allowed_ = 0.0;     // how far a sphere may move from built_ before the list is stale
  double r_max_ = 0.0, offset_max_ = 0.0;
  int64_t rebuilds_ = 0;
  // house_impulse: per half during a substep (summed in a fixed order: the same with one thread
  // or two), and the sum.
  double mass_ = 1.0;
  Vec3 house_dv_[2] = {Vec3{0.0}, Vec3{0.0}};
  Vec3 house_impulse_{0.0};
  SpatialHash grid_;
  // Scratch.
  std::vector<Vec3> centres_;
  std::vector<forces::CanopyPull> hold_;  // the shaper's spring and damper per slot (canopy.hold)
  Vec3 hold_reaction_{0.0};  // its opposite's impulse on the house this substep (tethers model)
  std::vector<double> radii_;
  std::vector<SpherePair> found_;
  std::vector<int32_t> order_, renumber_;
  std::vector<Vec3> tmp3_;
  std::vector<double> tmp1_;
  std::vector<uint8_t> tmp8_;
  std::vector<int32_t> tmpi_;
};

}  // namespace lahaut::custom
