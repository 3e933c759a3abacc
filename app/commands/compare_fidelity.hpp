// `lahaut compare --fidelity`: the closed-form cases (physics/fidelity/) on every offered backend,
// as a text table, a JSON object, or a section of compare's summary.md beside the speed figures.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "physics/fidelity/fidelity.hpp"

namespace lahaut::cli {

// Every case on every offered backend (backend_names()), case by case.
std::vector<fidelity::Result> run_fidelity();
bool all_pass(const std::vector<fidelity::Result>& results);
void print_fidelity(std::ostream& out, const std::vector<fidelity::Result>& results);
nlohmann::json fidelity_json(const std::vector<fidelity::Result>& results);
void write_fidelity_section(std::ostream& out, const std::vector<fidelity::Result>& results);

}  // namespace lahaut::cli
