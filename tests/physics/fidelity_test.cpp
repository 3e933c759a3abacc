// The fidelity cases (physics/fidelity/) on both backends: each measured value within its
// closed form's stated bound, and the bounds are real ones (the formula's value is not what the
// backend reports by construction: each case also checks the outcome is of the formula's size).
#include "fidelity/fidelity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

namespace lahaut {
namespace {

using Param = std::tuple<std::string, std::string>;  // case, backend

class Fidelity : public ::testing::TestWithParam<Param> {};

TEST_P(Fidelity, WithinItsClosedFormsBound) {
  const auto& [name, backend] = GetParam();
#if defined(__SANITIZE_ADDRESS__)
  // Four minutes of 25 balloons on Bullet: 1.3 to 2 s in a release build, ten times that under the
  // sanitizers; the release suite runs it, the custom backend's runs here too.
  if (name == "altitude_step_tethers" && backend == "bullet") GTEST_SKIP() << "the release suite's";
#endif
  const fidelity::Result r = fidelity::run_case(name, backend);
  ASSERT_FALSE(r.diverged) << name << " on " << backend;
  EXPECT_LE(r.error, r.bound) << r.quantity << ": " << r.value << " against " << r.expected << " ("
                              << r.formula << "; " << r.note << ")";
  EXPECT_TRUE(std::isfinite(r.value));
  // Energy expects 0; every other case a non-trivial value the backend could have missed.
  if (name != "pendulum_energy") {
    EXPECT_GT(std::abs(r.expected), 0.0);
    EXPECT_NEAR(r.value, r.expected, 0.6 * std::abs(r.expected));
  }
  RecordProperty("value", std::to_string(r.value));
  RecordProperty("expected", std::to_string(r.expected));
  RecordProperty("error", std::to_string(r.error));
  RecordProperty("bound", std::to_string(r.bound));
  RecordProperty("note", r.note);
}

INSTANTIATE_TEST_SUITE_P(Cases, Fidelity,
                         ::testing::Combine(::testing::ValuesIn(fidelity::case_names()),
                                            ::testing::Values("custom", "bullet")),
                         [](const ::testing::TestParamInfo<Param>& i) {
                           return std::get<0>(i.param) + "_" + std::get<1>(i.param);
                         });

TEST(FidelityCases, UnknownNamesAreRefused) {
  EXPECT_THROW(fidelity::run_case("nope", "custom"), std::invalid_argument);
  EXPECT_THROW(fidelity::run_case("string_sag", "nope"), std::invalid_argument);
}

}  // namespace
}  // namespace lahaut
