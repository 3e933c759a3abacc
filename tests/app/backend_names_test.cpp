// The backend registry (physics/backend_factory.cpp) is the one place backends are named: every
// name it gives makes a backend of that name, the offered ones and the references do not
// overlap, and the commands take exactly the registry's names (`step --backend` the offered
// ones, `bench --backend` those, "both" and the references; `compare --with-plain` flies them all).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "app/cli_runner.hpp"
#include "physics/backend.hpp"

namespace {

using lahaut::all_backend_names;
using lahaut::backend_names;
using lahaut::reference_backend_names;

std::set<std::string> as_set(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

TEST(BackendNames, EveryNameMakesABackendOfThatName) {
  for (const std::string& n : all_backend_names()) EXPECT_EQ(lahaut::make_backend(n)->name(), n);
  EXPECT_THROW(lahaut::make_backend("bulet"), std::invalid_argument);
}

TEST(BackendNames, OfferedAndReferencesPartitionTheRegistry) {
  const auto offered = as_set(backend_names()), refs = as_set(reference_backend_names());
  ASSERT_EQ(offered.size(), 2u) << "the sandbox's split view and compare pair two backends";
  for (const auto& r : refs) {
    EXPECT_FALSE(offered.count(r)) << r;
    EXPECT_TRUE(offered.count(lahaut::reference_of(r))) << r << " is the baseline of " << lahaut::reference_of(r);
  }
  for (const auto& n : offered) EXPECT_EQ(lahaut::reference_of(n), "");
  EXPECT_EQ(offered.size() + refs.size(), all_backend_names().size());
}

TEST(BackendNames, TheOtherBackendIsTheOtherOfferedOne) {
  for (const std::string& n : backend_names()) {
    const std::string o = lahaut::other_backend(n);
    EXPECT_NE(o, n);
    EXPECT_TRUE(as_set(backend_names()).count(o));
    EXPECT_EQ(lahaut::other_backend(o), n);
  }
}

TEST(BackendNames, StepTakesTheOfferedBackendsAndNoReference) {
  for (const std::string& n : backend_names()) {
    const CliResult r = run_lahaut("step --scene seed --seconds 0.1 --json --backend " + n);
    ASSERT_EQ(r.exit_code, 0) << n << ": " << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["backend"], n);
  }
  for (const std::string& n : reference_backend_names())
    EXPECT_EQ(run_lahaut("step --scene seed --seconds 0.1 --backend " + n).exit_code, 2) << n;
}

TEST(BackendNames, BenchRunsWhatEachChoiceNames) {
  const auto ran = [](const std::string& args) {
    const CliResult r = run_lahaut("bench --scene seed --steps 2 --warmup 0 --json " + args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    std::set<std::string> names;
    if (r.exit_code != 0) return names;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const auto& [k, v] : j["backends"].items()) names.insert(k);
    return names;
  };
  for (const std::string& n : all_backend_names()) EXPECT_EQ(ran("--backend " + n), std::set<std::string>{n});
  EXPECT_EQ(ran("--backend both"), as_set(backend_names()));
  EXPECT_EQ(ran("--backend both --with-plain"), as_set(all_backend_names()));
  EXPECT_EQ(run_lahaut("bench --backend bulet").exit_code, 2);
}

}  // namespace
