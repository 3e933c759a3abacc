// The comparison view: a second Simulation of the same scene on the other backend, stepped in
// lockstep with the sandbox's own (the same number of fixed steps each frame, the same controls:
// added and released balloons, the motor; the same live parameters), drawn beside it (split:
// custom left, bullet right, each labelled) or over it (ghost: its balloons and strings
// translucent over the scene). The View panel's toggle and `lahaut run --compare split|ghost`
// switch it; the Stats panel shows both backends in two columns.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "anim/anim_snapshot.hpp"
#include "physics/snapshot.hpp"
#include "sim/simulation.hpp"

namespace lahaut::sandbox {

enum class CompareMode { kOff, kSplit, kGhost };
std::optional<CompareMode> parse_compare_mode(const std::string& name);  // off, split, ghost
const char* compare_mode_name(CompareMode mode);

class CompareTwin {
 public:
  // Before the frame's steps: (re)builds the twin when the sandbox's simulation was rebuilt
  // (reset, another backend, another scene), hands it the same live parameters and the
  // controls queued since the last frame.
  void follow(const Simulation& sim);
  // After them: the same number of steps.
  void step(int steps);
  void clear() { twin_.reset(); }

  const Simulation* sim() const { return twin_.get(); }
  // What is drawn: the last sane state (a diverged twin's numbers are garbage).
  const WorldSnapshot& snapshot() const;
  const AnimSnapshot& anim_snapshot() const { return twin_->anim_snapshot(); }
  double physics_ms() const { return physics_ms_; }

 private:
  std::unique_ptr<Simulation> twin_;
  const Simulation* followed_ = nullptr;  // the sandbox's simulation it was built from
  std::string followed_backend_;
  long followed_steps_ = 0;
  WorldSnapshot last_good_;
  double physics_ms_ = 0.0;
};

struct CompareState {
  CompareMode mode = CompareMode::kOff;
  CompareTwin twin;
};

// Which simulation goes left (custom) and which right (bullet) in the split view.
struct SplitSides {
  const Simulation* left;
  const Simulation* right;
};
SplitSides split_sides(const Simulation& primary, const Simulation& twin);

// The two backends' run summaries (the keys of `lahaut step --json`), by backend name, for
// --stats-on-exit: {"mode": "split", "custom": {...}, "bullet": {...}}.
nlohmann::json compare_json(const CompareState& compare, const Simulation& primary);

}  // namespace lahaut::sandbox
