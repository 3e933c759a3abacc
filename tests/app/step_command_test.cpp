// `lahaut step` as a user runs it: JSON keys, the seed equilibrium on both backends, CSV rows,
// and bad input answered with one line and exit code 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "physics/backend.hpp"

namespace {

nlohmann::json step_json(const std::string& args) {
  const CliResult r = run_lahaut("step " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// The subcommands as the code registers them: the name of every add_subcommand("NAME", ...)
// in app/commands/ (the GUI's, in app/commands/gui/, only in a build with the GUI).
std::set<std::string> registered_subcommands() {
  namespace fs = std::filesystem;
  const fs::path commands = fs::path(LAHAUT_TEST_DATA) / ".." / ".." / "app" / "commands";
  const std::regex call(R"re(add_subcommand\(\s*"([^"]+)")re");
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(commands)) {
    if (e.path().extension() != ".cpp") continue;
#ifndef LAHAUT_WITH_GUI
    if (e.path().parent_path().filename() == "gui") continue;
#endif
    const std::string text = slurp(e.path());
    for (std::sregex_iterator m(text.begin(), text.end(), call), end; m != end; ++m) names.insert((*m)[1]);
  }
  return names;
}

TEST(StepCommand, HelpListsEverySubcommand) {
  const std::set<std::string> names = registered_subcommands();
  ASSERT_GE(names.size(), 3u) << "step, bench and compare at least";
  const CliResult r = run_lahaut("--help");
  EXPECT_EQ(r.exit_code, 0);
  // The "Subcommands:" section: one line "  NAME   description" per subcommand.
  const size_t at = r.out.find("Subcommands:");
  ASSERT_NE(at, std::string::npos) << r.out;
  std::set<std::string> listed;
  std::istringstream lines(r.out.substr(at));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line) && line.rfind("  ", 0) == 0) {
    std::istringstream words(line);
    std::string name;
    words >> name;
    listed.insert(name);
  }
  EXPECT_EQ(listed, names) << r.out;
  for (const std::string& name : names) {  // and each answers its own --help
    const CliResult sub = run_lahaut(name + " --help");
    EXPECT_EQ(sub.exit_code, 0) << name << ": " << sub.err;
    EXPECT_NE(sub.out.find("Usage:"), std::string::npos) << name << ": " << sub.out;
    EXPECT_NE(sub.out.find(" " + name), std::string::npos) << name << ": " << sub.out;
  }
}

TEST(StepCommand, JsonHasTheDocumentedKeys) {
  const auto j = step_json("--scene seed --seconds 1");
  for (const char* key : {"scene", "backend", "steps", "dt", "sim_seconds", "wall_ms_per_step", "house_altitude",
                          "balloons_attached", "balloons_free", "max_string_stretch", "max_penetration", "diverged",
                          "max_string_penetration", "final_string_penetration", "strings_collide", "state_hash"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["steps"], 60);
  EXPECT_EQ(j["state_hash"].get<std::string>().size(), 16u);
}

// canopy.size_by_height states the canopy's lift: balloon_lift_units is the attached balloons'
// count when it is off, and under it their lift factors' sum, below the count when the bottom
// balloons are smaller (tests/data/canopy/by_height_on.toml: 10 balloons, ratio 0.5, equal drawn sizes).
TEST(StepCommand, JsonStatesTheCanopysLift) {
  const auto off = step_json("--scene seed --seconds 0.1");
  EXPECT_DOUBLE_EQ(off["balloon_lift_units"].get<double>(), off["balloons_attached"].get<double>());
  const auto on = step_json("--scene " + std::string(LAHAUT_TEST_DATA) + "/canopy/by_height_on.toml --seconds 0.1");
  ASSERT_EQ(on["balloons_attached"], 10);
  const double units = on["balloon_lift_units"].get<double>();
  // Each balloon lifts (0.5 + 0.5 t)^3 of one, t its height fraction in the canopy: between 1/8 and 1.
  EXPECT_GT(units, 10.0 / 8.0);
  EXPECT_LT(units, 9.0);
}

// The string capsules' measure (docs/strings.md) reaches `bench --json` on both backends, with
// the strings.collide it ran under (the seed's: "none").
TEST(StepCommand, BenchJsonHasTheStringPenetration) {
  const CliResult r = run_lahaut("bench --scene seed --steps 30 --warmup 0 --backend both --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* b : {"custom", "bullet"}) {
    ASSERT_TRUE(j["backends"].contains(b)) << b;
    const auto& run = j["backends"][b];
    ASSERT_TRUE(run.contains("max_string_penetration")) << b;
    EXPECT_GE(run["max_string_penetration"].get<double>(), 0.0) << b;
    EXPECT_EQ(run["strings_collide"], "none") << b;
  }
}

// bench's mean is its steps' mean: the mean of the per-step ms its --csv writes (to the CSV's six
// digits), between their least and greatest, and steps per second is 1000 over it.
TEST(StepCommand, BenchMeanIsTheMeanOfItsSteps) {
  const std::string csv = (std::filesystem::temp_directory_path() / "lahaut_bench_mean_test.csv").string();
  const CliResult r = run_lahaut("bench --scene up --steps 40 --warmup 5 --json --csv " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto run = nlohmann::json::parse(r.out)["backends"]["custom"];
  std::istringstream rows(slurp(csv));
  std::filesystem::remove(csv);
  std::string line;
  std::getline(rows, line);  // backend,step,ms,...
  double sum = 0.0, lo = 1e300, hi = 0.0;
  int n = 0;
  while (std::getline(rows, line)) {
    std::istringstream cells(line);
    std::string backend, step, ms;
    std::getline(cells, backend, ','), std::getline(cells, step, ','), std::getline(cells, ms, ',');
    const double v = std::stod(ms);
    sum += v, lo = std::min(lo, v), hi = std::max(hi, v), ++n;
  }
  ASSERT_EQ(n, 40);
  const double mean = run["mean_ms"].get<double>();
  EXPECT_NEAR(mean, sum / n, 1e-5 * mean + 1e-6);
  EXPECT_GE(mean, lo - 1e-6);
  EXPECT_LE(mean, hi + 1e-6);
  EXPECT_NEAR(run["steps_per_second"].get<double>() * mean, 1000.0, 1e-6);
  EXPECT_GT(run["cpu_mean_ms"].get<double>(), 0.0);
}

// Sound or said: a run that stays finite but leaves the accuracy bounds (overlap 5% of a
// radius, stretch 2%) says so. A gale (tests/data/scenes/gale.toml: 1,000 balloons on a fixed
// house in a 100 m/s wind) leaves custom's canopy about 14% deep; up at its own count stays under 2%.
TEST(StepCommand, ARunPastTheAccuracyBoundsSaysSo) {
  const auto past = step_json("--scene " + std::string(LAHAUT_TEST_DATA) + "/scenes/gale.toml --backend custom --seconds 3");
  ASSERT_FALSE(past["diverged"].get<bool>());
  EXPECT_GT(past["max_penetration_ratio"].get<double>(), 0.05);
  EXPECT_FALSE(past["within_bounds"].get<bool>());
  EXPECT_EQ(past["bounds_exceeded"], "overlap");
  const auto sound = step_json("--scene up --backend custom --seconds 3");
  EXPECT_LT(sound["max_penetration_ratio"].get<double>(), 0.05);
  EXPECT_TRUE(sound["within_bounds"].get<bool>());
  EXPECT_EQ(sound["bounds_exceeded"], "");
}

// The original's equilibrium: the house settles where n e^(-y/10) = 4, y = 10 ln(n/4).
class SeedEquilibrium : public ::testing::TestWithParam<std::string> {};

TEST_P(SeedEquilibrium, TenBalloonsSettleAtTenLnTwoAndAHalf) {
  const auto j = step_json("--scene seed --backend " + GetParam() + " --balloons 10 --seconds 60");
  EXPECT_NEAR(j["house_altitude"].get<double>(), 10.0 * std::log(10.0 / 4.0), 0.1 * 9.16);
  EXPECT_EQ(j["balloons_attached"], 10);
  EXPECT_FALSE(j["diverged"].get<bool>());
}

TEST_P(SeedEquilibrium, SameRunSameHash) {
  const auto a = step_json("--scene seed --backend " + GetParam() + " --seconds 3");
  const auto b = step_json("--scene seed --backend " + GetParam() + " --seconds 3");
  EXPECT_EQ(a["state_hash"], b["state_hash"]);
  const auto c = step_json("--scene seed --backend " + GetParam() + " --seconds 3 --seed 7");
  EXPECT_NE(a["state_hash"], c["state_hash"]);
}

INSTANTIATE_TEST_SUITE_P(Backends, SeedEquilibrium, ::testing::ValuesIn(lahaut::backend_names()));

TEST(StepCommand, CsvHasOneRowPerStep) {
  const std::string csv = (std::filesystem::temp_directory_path() / "lahaut_step_test.csv").string();
  const CliResult r = run_lahaut("step --scene seed --seconds 0.5 --csv " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(csv);
  EXPECT_EQ(count_lines(text), 1 + 30);
  EXPECT_EQ(text.rfind("time,house_x,house_y", 0), 0u);
  std::filesystem::remove(csv);
}

struct BadInput {
  std::string args;
  std::string expect_in_message;
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.args; }

class StepBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(StepBadInput, OneLineAndExitCodeTwo) {
  const CliResult r = run_lahaut("step " + GetParam().args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().expect_in_message), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, StepBadInput,
    ::testing::Values(BadInput{"--scene nowhere", "unknown scene 'nowhere'"},
                      BadInput{"--scene /nonexistent/x.toml", "/nonexistent/x.toml"},
                      BadInput{"--backend havok", "havok"},
                      BadInput{"--balloons -3", "balloons"},
                      BadInput{"--seconds -1", "seconds"},
                      BadInput{"--dt 0", "dt"},
                      BadInput{"--scene " LAHAUT_TEST_DATA "/scenes/negative_mass.toml", "house.mass"},
                      BadInput{"--balloons 99999999", "needs about"},
                      BadInput{"--scene " LAHAUT_TEST_DATA "/scenes/negative_string_radius.toml", "strings.radius"},
                      BadInput{"--scene " LAHAUT_TEST_DATA "/scenes/fat_string.toml", "strings.radius"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return "case" + std::to_string(info.index); });

}  // namespace

// The flock's figures: the seed's 20 birds (the original's count), none below the ground;
// --birds 0 leaves the keys out; the flock scene runs.
TEST(StepCommand, JsonHasTheFlockFiguresWithBirds) {
  const auto j = step_json("--scene seed --seconds 4");
  for (const char* key : {"birds", "min_bird_distance", "mean_distance_to_house", "birds_below_ground", "abrupt_turns"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["birds"], 20);
  EXPECT_EQ(j["birds_below_ground"], 0);
  EXPECT_GT(j["min_bird_distance"].get<double>(), 0.0);
  EXPECT_LT(j["mean_distance_to_house"].get<double>(), 40.0);
}

TEST(StepCommand, BirdsZeroRemovesTheFlockFigures) {
  const auto j = step_json("--scene seed --seconds 1 --birds 0");
  EXPECT_FALSE(j.contains("birds"));
  EXPECT_FALSE(j.contains("min_bird_distance"));
  // The birds are drawn only: the physics is the same with or without them; the state hash,
  // which covers the flock's parameters, is not.
  EXPECT_EQ(j["physics_hash"], step_json("--scene seed --seconds 1 --birds 35")["physics_hash"]);
  EXPECT_NE(j["state_hash"], step_json("--scene seed --seconds 1 --birds 35")["state_hash"]);
  EXPECT_EQ(step_json("--scene seed --seconds 1 --birds 35")["birds"], 35);
}

TEST(StepCommand, TheFlockSceneRuns) {
  const auto j = step_json("--scene flock --seconds 10");
  EXPECT_EQ(j["scene"], "flock");
  EXPECT_EQ(j["birds"], 20);
  EXPECT_EQ(j["balloons_attached"], 0);
  EXPECT_FALSE(j["diverged"].get<bool>());
  EXPECT_EQ(j["birds_below_ground"], 0);
  EXPECT_GT(j["house_position"][0].get<double>(), 1.0);  // the wind carries the target along x
  EXPECT_LT(j["mean_distance_to_house"].get<double>(), 25.0);
}
