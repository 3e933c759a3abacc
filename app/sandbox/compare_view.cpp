#include "sandbox/compare_view.hpp"

#include <algorithm>
#include <numeric>

#include "physics/backend.hpp"
#include "physics/scene_toml.hpp"
#include "sim/run_summary.hpp"

namespace lahaut::sandbox {

std::optional<CompareMode> parse_compare_mode(const std::string& name) {
  if (name == "off") return CompareMode::kOff;
  if (name == "split") return CompareMode::kSplit;
  if (name == "ghost") return CompareMode::kGhost;
  return std::nullopt;
}

const char* compare_mode_name(CompareMode mode) {
  switch (mode) {
    case CompareMode::kSplit:
      return "split";
    case CompareMode::kGhost:
      return "ghost";
    default:
      return "off";
  }
}

void CompareTwin::follow(const Simulation& sim) {
  // A hot swap of the sandbox's own (Tab): the twin swaps too, so both flights go on, each on
  // the backend the other left. A twin that diverged cannot: it is rebuilt below.
  if (twin_ != nullptr && followed_ == &sim && followed_backend_ != sim.backend_name() &&
      twin_->backend_name() == sim.backend_name() && sim.steps() >= followed_steps_ &&
      !twin_->diverged()) {
    twin_->switch_backend(other_backend(sim.backend_name()));
    followed_backend_ = sim.backend_name();
  }
  const bool rebuilt = twin_ == nullptr || followed_ != &sim || followed_backend_ != sim.backend_name() ||
                       sim.steps() < followed_steps_ || twin_->spec().name != sim.spec().name;
  if (rebuilt) {
    twin_ = std::make_unique<Simulation>(sim.spec(), other_backend(sim.backend_name()));
    followed_ = &sim;
    followed_backend_ = sim.backend_name();
    physics_ms_ = 0.0;
  } else if (!scene_equal(twin_->spec(), sim.spec())) {
    twin_->apply_live_params(sim.spec());  // a slider moved
  }
  followed_steps_ = sim.steps();
  // The controls queued on the sandbox's simulation and not yet on the twin's (both consume
  // theirs at their next step, and both take the same steps).
  const Controls& want = sim.controls();
  const Controls& have = twin_->controls();
  if (want.add_balloons > have.add_balloons) twin_->add_balloons(want.add_balloons - have.add_balloons);
  if (want.release_balloons > have.release_balloons)
    twin_->release_balloons(want.release_balloons - have.release_balloons);
  twin_->set_thrust(want.thrust);
}

void CompareTwin::step(int steps) {
  if (twin_ == nullptr) return;
  if (!twin_->diverged()) last_good_ = twin_->snapshot();
  const long before = twin_->steps();
  for (int i = 0; i < steps; ++i) twin_->step();
  followed_steps_ += steps;
  const long taken = twin_->steps() - before;
  const auto& ms = twin_->step_ms();
  const size_t k = std::min<size_t>(ms.size(), static_cast<size_t>(std::max(0L, taken)));
  if (k > 0) physics_ms_ = std::accumulate(ms.end() - static_cast<long>(k), ms.end(), 0.0) / static_cast<double>(k);
}

const WorldSnapshot& CompareTwin::snapshot() const { return twin_->diverged() ? last_good_ : twin_->snapshot(); }

SplitSides split_sides(const Simulation& primary, const Simulation& twin) {
  // The first of the registry's backends on the left (custom left, bullet right).
  if (primary.backend_name() == backend_names().front()) return {&primary, &twin};
  return {&twin, &primary};
}

nlohmann::json compare_json(const CompareState& compare, const Simulation& primary) {
  nlohmann::json j;
  j["mode"] = compare_mode_name(compare.mode);
  j[primary.backend_name()] = RunSummary().to_json(primary);
  if (const Simulation* twin = compare.twin.sim(); twin != nullptr)
    j[twin->backend_name()] = RunSummary().to_json(*twin);
  return j;
}

}  // namespace lahaut::sandbox
