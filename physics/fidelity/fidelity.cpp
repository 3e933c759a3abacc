// The table of fidelity cases: each name with the function that runs it, in one place, so the
// tests and `lahaut compare --fidelity` run the same list.
#include "fidelity/fidelity.hpp"

#include <stdexcept>

#include "backend.hpp"
#include "fidelity/fidelity_cases.hpp"

namespace lahaut::fidelity {

namespace {

struct Case {
  const char* name;
  Result (*run)(std::string_view backend);
};

constexpr Case kCases[] = {
    {"pendulum_period", pendulum_period}, {"pendulum_decay", pendulum_decay},
    {"terminal_speed", terminal_speed},   {"string_sag", string_sag},
    {"altitude_step", altitude_step},     {"altitude_step_tethers", altitude_step_tethers},
    {"pendulum_energy", pendulum_energy}, {"curtain_stretch", curtain_stretch},
};

}  // namespace

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (const Case& c : kCases) names.emplace_back(c.name);
  return names;
}

Result run_case(std::string_view name, std::string_view backend) {
  make_backend(backend);  // throws std::invalid_argument on an unknown backend, before any work
  for (const Case& c : kCases) {
    if (name != c.name) continue;
    Result r = c.run(backend);
    r.name = c.name;
    r.backend = std::string(backend);
    return r;
  }
  throw std::invalid_argument("unknown fidelity case '" + std::string(name) + "'");
}

}  // namespace lahaut::fidelity
