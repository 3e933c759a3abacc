// ReplayLog: what BulletBackend was asked since its last build (the scene it was built from, each
// step's dt and controls, each change of the live parameters), so that its state can be saved as
// those and restored by building the same scene again and replaying them: Bullet keeps solver
// caches, contact manifolds and broadphase pair orders that no byte copy of the bodies restores,
// and a deterministic replay gives the very same state, bit for bit. Runs of identical steps are
// kept as one entry with a count, so a long steady run costs a few bytes. A world built from a
// state (a hot swap) records that state, and its replay starts there: Bullet's build_from is as
// deterministic as build.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "backend.hpp"
#include "state_io.hpp"
#include "world_state.hpp"

namespace lahaut::bullet {

class ReplayLog {
 public:
  // A step (dt, controls, repeated `repeat` times) or a call of update_params (params[index]).
  struct Entry {
    int32_t params = -1;
    double dt = 0.0;
    Controls controls;
    uint64_t repeat = 1;
    bool is_params() const { return params >= 0; }
  };

  void start(const SceneSpec& built) {
    built_ = built;
    from_.reset();
    entries_.clear();
    params_.clear();
  }
  // Built from a state (a hot swap, BulletBackend::build_from): the replay starts from it.
  void start(const SceneSpec& built, const WorldState& from) {
    start(built);
    from_ = from;
  }
  void record_step(double dt, const Controls& c);
  void record_params(const SceneSpec& spec);

  const SceneSpec& built() const { return built_; }
  const std::optional<WorldState>& built_from() const { return from_; }
  const std::vector<Entry>& entries() const { return entries_; }
  const SceneSpec& params(const Entry& e) const { return params_[e.params]; }
  uint64_t steps() const;

  void save(StateWriter& w) const;
  // Reads a log saved by save() (by one that knew no world state: with_origin false); throws
  // StateError.
  static ReplayLog load(StateReader& r, bool with_origin = true);

 private:
  SceneSpec built_;
  std::optional<WorldState> from_;
  std::vector<Entry> entries_;
  std::vector<SceneSpec> params_;
};

}  // namespace lahaut::bullet
