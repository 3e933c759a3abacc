// The fidelity cases: small scenes whose outcome a closed form predicts, each run on a named
// backend through the Backend interface (make_backend), returning what it measured against what
// the formula says and the bound that backend holds. The tests (tests/physics/fidelity_test.cpp)
// assert the bounds on both backends; `lahaut compare --fidelity` prints the same table. A bound
// differs between the backends only where their models differ, and the case's `note` says how
// (docs/physics.md, "Closed forms").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace lahaut::fidelity {

struct Result {
  std::string name;  // the case's id (case_names())
  std::string backend;
  std::string quantity;   // what is measured, in words
  std::string formula;    // the closed form it is checked against
  double expected = 0.0;  // the formula's value
  double value = 0.0;     // the backend's
  double error = 0.0;     // the case's error measure (relative unless `note` says otherwise)
  double bound = 0.0;     // what `error` is held to on this backend
  std::string note;       // the error measure, and why the bound is what it is
  bool diverged = false;
  bool pass() const { return !diverged && error <= bound; }
};

// The cases, in the order docs/physics.md tables them.
std::vector<std::string> case_names();
// Runs one case on one backend (any name make_backend takes). Throws std::invalid_argument for
// an unknown case or backend.
Result run_case(std::string_view name, std::string_view backend);

}  // namespace lahaut::fidelity
