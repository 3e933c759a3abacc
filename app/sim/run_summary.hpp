// RunSummary: what a run amounts to (the keys of `lahaut step --json`, also written by the
// sandbox's --stats-on-exit), accumulated step by step.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sim/simulation.hpp"

namespace lahaut {

class RunSummary {
 public:
  // Call after every step.
  void observe(const StepStats& s);
  // The summary of the run so far.
  nlohmann::json to_json(const Simulation& sim) const;

  double max_string_stretch() const { return max_stretch_; }
  double max_penetration() const { return max_penetration_; }

 private:
  double max_stretch_ = 0.0;
  double max_penetration_ = 0.0;
  double max_penetration_ratio_ = 0.0;
};

std::string hex64(uint64_t v);

}  // namespace lahaut
