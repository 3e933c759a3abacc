// The fidelity figures of `lahaut compare`: each closed-form case run on each offered backend
// (physics/fidelity/), printed for a person, as JSON for a script, or tabled in summary.md.
#include "commands/compare_fidelity.hpp"

#include <iomanip>
#include <sstream>
#include <string>

#include "physics/backend.hpp"

namespace lahaut::cli {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

std::string percent(double v) {
  std::ostringstream s;
  s << std::setprecision(3) << 100.0 * v << "%";
  return s.str();
}

// "6.23100 (formula 6.23255, error 0.025% <= 1%)"
std::string cell(const fidelity::Result& r) {
  if (r.diverged) return "diverged";
  return num(r.value) + " (formula " + num(r.expected) + ", error " + percent(r.error) +
         " <= " + percent(r.bound) + (r.pass() ? ")" : ": **over**)");
}

}  // namespace

std::vector<fidelity::Result> run_fidelity() {
  std::vector<fidelity::Result> out;
  for (const std::string& name : fidelity::case_names())
    for (const std::string& backend : backend_names())
      out.push_back(fidelity::run_case(name, backend));
  return out;
}

bool all_pass(const std::vector<fidelity::Result>& results) {
  for (const auto& r : results)
    if (!r.pass()) return false;
  return true;
}

void print_fidelity(std::ostream& out, const std::vector<fidelity::Result>& results) {
  out << "lahaut compare --fidelity: " << fidelity::case_names().size()
      << " closed forms on each backend\n";
  std::string last;
  for (const auto& r : results) {
    if (r.name != last) out << r.name << ": " << r.quantity << "\n  " << r.formula << "\n";
    last = r.name;
    out << "  " << std::setw(8) << std::left << r.backend << std::right << " " << num(r.value)
        << " against " << num(r.expected) << ", error " << percent(r.error) << " (bound "
        << percent(r.bound) << ") "
        << (r.diverged ? "DIVERGED"
            : r.pass() ? "ok"
                       : "OVER")
        << "\n";
  }
  out << (all_pass(results) ? "all within their bounds\n" : "some outside their bounds\n");
}

nlohmann::json fidelity_json(const std::vector<fidelity::Result>& results) {
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& r : results)
    cases.push_back({{"case", r.name},
                     {"backend", r.backend},
                     {"quantity", r.quantity},
                     {"formula", r.formula},
                     {"expected", r.expected},
                     {"value", r.value},
                     {"error", r.error},
                     {"bound", r.bound},
                     {"pass", r.pass()},
                     {"diverged", r.diverged},
                     {"note", r.note}});
  return {{"cases", cases}, {"all_pass", all_pass(results)}};
}

void write_fidelity_section(std::ostream& out, const std::vector<fidelity::Result>& results) {
  const std::vector<std::string> backends = backend_names();
  out << "## Fidelity\n\nSmall scenes against closed forms (`physics/fidelity/`, docs/physics.md), "
         "each on every "
         "backend: the value, the formula's, and the error against the bound that backend "
         "holds.\n\n";
  out << "| case | formula";
  for (const auto& b : backends) out << " | `" << b << "`";
  out << " |\n|---|---";
  for (size_t i = 0; i < backends.size(); ++i) out << "|---";
  out << "|\n";
  for (const std::string& name : fidelity::case_names()) {
    std::string quantity, formula, cells;
    for (const auto& b : backends)
      for (const auto& r : results)
        if (r.name == name && r.backend == b) {
          quantity = r.quantity, formula = r.formula;
          cells += " | " + cell(r);
        }
    out << "| " << quantity << " | `" << formula << "`" << cells << " |\n";
  }
  out << "\n";
}

}  // namespace lahaut::cli
