// RunSummary: what a run amounts to (the keys of `lahaut step --json`, also written by the
// sandbox's --stats-on-exit).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sim/simulation.hpp"

namespace lahaut {

class RunSummary {
 public:
  // The summary of the run so far (its maxima are the Simulation's, kept at every step).
  nlohmann::json to_json(const Simulation& sim) const;
};

std::string hex64(uint64_t v);

}  // namespace lahaut
