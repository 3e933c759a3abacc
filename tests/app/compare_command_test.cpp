// `lahaut compare` as a user runs it: both backends in the CSV, step by step, under the same
// scripted flight (the house rises in the first third, a third of the balloons goes at 2T/3 on
// both), the summary side by side, the plot written or its absence said, bad input refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/bad_input_runner.hpp"
#include "app/cli_runner.hpp"
#include "physics/backend.hpp"
#include "physics/fidelity/fidelity.hpp"
#include "skip_or_fail.hpp"

namespace {

namespace fs = std::filesystem;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

Csv read_csv(const fs::path& p) {
  Csv c;
  std::stringstream ss(slurp(p));
  std::string line;
  if (std::getline(ss, line)) c.header = split(line);
  while (std::getline(ss, line))
    if (!line.empty()) c.rows.push_back(split(line));
  return c;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("lahaut_compare_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

// Per backend, the rows in step order.
std::map<std::string, std::vector<std::vector<std::string>>> by_backend(const Csv& c) {
  std::map<std::string, std::vector<std::vector<std::string>>> out;
  const int b = c.col("backend");
  for (const auto& r : c.rows) out[r[b]].push_back(r);
  return out;
}

// Runs a scripted flight and checks what every flight must show; returns the CSV.
Csv fly(const std::string& args, const fs::path& dir, double seconds, int balloons) {
  const CliResult r = run_lahaut("compare " + args + " --seconds " + std::to_string(seconds) + " --out " +
                                 dir.string() + " --no-plot");
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_TRUE(fs::exists(dir / "summary.md"));
  EXPECT_FALSE(fs::exists(dir / "compare.png"));  // --no-plot
  const Csv csv = read_csv(dir / "compare.csv");
  const auto runs = by_backend(csv);
  EXPECT_EQ(runs.size(), 2u);
  EXPECT_TRUE(runs.count("custom"));
  EXPECT_TRUE(runs.count("bullet"));
  const long steps = std::lround(seconds * 60.0);
  const long third = std::lround(seconds / 3.0 * 60.0), release = std::lround(2.0 * seconds / 3.0 * 60.0);
  const int step = csv.col("step"), y = csv.col("house_y"), x = csv.col("house_x"),
            attached = csv.col("balloons_attached"), phase = csv.col("phase"), div = csv.col("diverged");
  for (const auto& [name, rows] : runs) {
    SCOPED_TRACE(name);
    EXPECT_EQ(static_cast<long>(rows.size()), steps);
    if (static_cast<long>(rows.size()) != steps) continue;
    for (long i = 0; i < steps; ++i) EXPECT_EQ(std::stol(rows[i][step]), i);
    EXPECT_EQ(rows[0][phase], "lift-off");
    EXPECT_EQ(rows[third][phase], "boost");
    EXPECT_EQ(rows[release][phase], "coast");
    // Lift-off: the house rises in the first third.
    EXPECT_GT(std::stod(rows[third - 1][y]), std::stod(rows[0][y]) + 0.2);
    // Boost along +x in the second.
    EXPECT_GT(std::stod(rows[release - 1][x]), std::stod(rows[third - 1][x]) + 0.05);
    // A third of the balloons released at 2T/3, none before.
    EXPECT_EQ(std::stoi(rows[release - 1][attached]), balloons);
    const int left = balloons - (balloons + 1) / 3;
    EXPECT_EQ(std::stoi(rows[release][attached]), left);
    EXPECT_EQ(std::stoi(rows.back()[attached]), left);
    EXPECT_EQ(rows.back()[div], "0");
  }
  return csv;
}

TEST(CompareCommand, SeedFlightOnBothBackends) {
  const fs::path dir = fresh_dir("seed");
  fly("--scene seed --balloons 9", dir, 6.0, 9);
  const std::string md = slurp(dir / "summary.md");
  for (const char* s : {"`custom`", "`bullet`", "## Speed", "## Accuracy", "## Stability", "Trajectories",
                        "median ms per step", "9 / 6"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
  fs::remove_all(dir);
}

TEST(CompareCommand, UpCanopyLiftsOffAndLetsAThirdGo) {
  const fs::path dir = fresh_dir("up");
  const Csv csv = fly("--scene up", dir, 3.0, 400);
  // The two backends fly the same house: their altitudes agree to a fraction of a unit.
  const auto runs = by_backend(csv);
  const int y = csv.col("house_y");
  const auto& c = runs.at("custom");
  const auto& b = runs.at("bullet");
  ASSERT_EQ(c.size(), b.size());
  for (size_t i = 0; i < c.size(); i += 30) EXPECT_NEAR(std::stod(c[i][y]), std::stod(b[i][y]), 0.25) << i;
  fs::remove_all(dir);
}

// The summary's "final altitude (model's equilibrium for the N left: Y)" row: Y and the custom
// column's altitude.
bool equilibrium_row(const std::string& md, int& left, double& stated, double& custom_y) {
  const std::string key = "final altitude (model's equilibrium for the ";
  const size_t at = md.find(key);
  if (at == std::string::npos) return false;
  const std::string line = md.substr(at, md.find('\n', at) - at);
  if (std::sscanf(line.c_str() + key.size(), "%d left: %lf) | %lf", &left, &stated, &custom_y) != 3) return false;
  return true;
}

// Under canopy.size_by_height each balloon lifts (s / s_mean)^3 of one: the stated equilibrium is
// the factors' (H ln(lift sum_i f_i / W), the seed model), where the custom run hovers at the end
// (within the 3% of canopy_size_by_height_test's seed-model hover), and measurably below the one
// equal lifts would give (H ln(n lift / W)), which the line stated before.
TEST(CompareCommand, TheStatedEquilibriumFollowsTheBalloonsLiftFactors) {
  const fs::path dir = fresh_dir("size_by_height");
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "sized.toml");
    f << "extends = \"seed\"\n[canopy]\nsize_by_height = 0.8\n";
  }
  const double seconds = 480.0;  // the seed model bobs a long while: settled after 160 s of coast
  const CliResult r = run_lahaut("compare --scene " + (dir / "sized.toml").string() + " --balloons 15 --seconds " +
                                 std::to_string(seconds) + " --out " + (dir / "out").string() + " --no-plot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(dir / "out" / "summary.md");
  int left = 0;
  double stated = 0.0, custom_y = 0.0;
  ASSERT_TRUE(equilibrium_row(md, left, stated, custom_y)) << md;
  EXPECT_EQ(left, 10);
  ASSERT_GT(stated, 1.0) << "the house must fly for the test to say anything";
  EXPECT_NEAR(custom_y, stated, 0.03 * stated);
  // Equal lifts: H ln(n lift / W) of the seed (H = 10, lift 1 per balloon, W = 4).
  const double equal = 10.0 * std::log(left * 1.0 / 4.0);
  EXPECT_GT(equal - stated, 0.1 * stated) << "the factors do not matter here: the test shows nothing";
  fs::remove_all(dir);
}

TEST(CompareCommand, PlotIsWritten) {
  // The plot needs Debian's python3 with matplotlib (tools/setup.sh installs it); where it is
  // there the picture must be written, not quietly skipped.
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    LAHAUT_SKIP_OR_FAIL_IN_CI("needs /usr/bin/python3 with matplotlib (python3-matplotlib)");
  const fs::path dir = fresh_dir("plot");
  const CliResult r = run_lahaut("compare --scene seed --seconds 1.5 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(dir / "summary.md");
  ASSERT_TRUE(fs::exists(dir / "compare.png")) << md;
  EXPECT_GT(fs::file_size(dir / "compare.png"), 10000u);
  EXPECT_NE(md.find("`compare.png`"), std::string::npos) << md;
  EXPECT_EQ(md.find("Plot skipped"), std::string::npos) << md;
  fs::remove_all(dir);
}

TEST(CompareCommand, AMissingPlotIsSaid) {
  // A python that is not there: the CSV and the summary, and a word on the plot.
  const fs::path dir2 = fresh_dir("noplot");
  const CliResult r2 =
      run_lahaut("compare --scene seed --seconds 1 --python /nonexistent/python3 --out " + dir2.string());
  EXPECT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_TRUE(fs::exists(dir2 / "compare.csv"));
  EXPECT_FALSE(fs::exists(dir2 / "compare.png"));
  EXPECT_NE(slurp(dir2 / "summary.md").find("Plot skipped: /nonexistent/python3 not found."), std::string::npos);
  EXPECT_NE(r2.out.find("Plot skipped"), std::string::npos);
  fs::remove_all(dir2);
}

// --fidelity alone: every closed-form case on every offered backend, each within its bound, the
// numbers the library's own run gives (the command runs the cases, it does not restate them).
TEST(CompareCommand, FidelityJsonHasEveryCaseOnEveryBackend) {
#if defined(__SANITIZE_ADDRESS__)
  // The whole table is 4 s in a release build and ten times that under the sanitizers, which run
  // it in the test below (and the cases in fidelity_test).
  GTEST_SKIP() << "the release suite's";
#endif
  const CliResult r = run_lahaut("compare --fidelity --json");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("all_pass").get<bool>());
  const auto& cases = j.at("cases");
  const std::vector<std::string> names = lahaut::fidelity::case_names();
  const std::vector<std::string> backends = lahaut::backend_names();
  ASSERT_EQ(cases.size(), names.size() * backends.size());
  size_t i = 0;
  for (const std::string& name : names)
    for (const std::string& backend : backends) {
      const auto& c = cases.at(i++);
      SCOPED_TRACE(name + " on " + backend);
      EXPECT_EQ(c.at("case"), name);
      EXPECT_EQ(c.at("backend"), backend);
      EXPECT_TRUE(c.at("pass").get<bool>());
      EXPECT_LE(c.at("error").get<double>(), c.at("bound").get<double>());
      for (const char* k : {"quantity", "formula", "note"}) EXPECT_FALSE(c.at(k).get<std::string>().empty()) << k;
    }
  // The same figure as the library's (deterministic: same case, same backend, same numbers).
  const lahaut::fidelity::Result lib = lahaut::fidelity::run_case(names[0], backends[1]);
  EXPECT_DOUBLE_EQ(cases.at(1).at("value").get<double>(), lib.value);
  EXPECT_DOUBLE_EQ(cases.at(1).at("expected").get<double>(), lib.expected);
}

TEST(CompareCommand, FidelityTextAndBesideTheSpeedInTheSummary) {
  // With --out: the flight, the table on stdout and in summary.md.
  const fs::path dir = fresh_dir("fidelity");
  const CliResult r = run_lahaut("compare --scene seed --seconds 1 --no-plot --fidelity --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& name : lahaut::fidelity::case_names()) EXPECT_NE(r.out.find(name + ": "), std::string::npos) << name;
  EXPECT_NE(r.out.find("all within their bounds"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("OVER"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("median"), std::string::npos) << r.out;  // the flight's own lines
  const std::string md = slurp(dir / "summary.md");
  const size_t speed = md.find("## Speed"), fidelity = md.find("## Fidelity"), accuracy = md.find("## Accuracy");
  ASSERT_NE(fidelity, std::string::npos) << md;
  EXPECT_LT(speed, fidelity);
  EXPECT_LT(fidelity, accuracy);
  EXPECT_NE(md.find("terminal rise speed"), std::string::npos) << md;
  EXPECT_EQ(md.find("**over**"), std::string::npos) << md;
  // Without --fidelity the summary has no such section.
  const fs::path plain = fresh_dir("nofidelity");
  ASSERT_EQ(run_lahaut("compare --scene seed --seconds 1 --no-plot --out " + plain.string()).exit_code, 0);
  EXPECT_EQ(slurp(plain / "summary.md").find("## Fidelity"), std::string::npos);
  fs::remove_all(dir);
  fs::remove_all(plain);
}

// Bad input: exit 2, one stderr line naming the option or the scene, and nothing left in the
// case's own directory (bad_input_runner.hpp).
class CompareBadInput : public lahaut::test::BadInput {};

TEST_P(CompareBadInput, IsRefused) { expect_refused(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Cases, CompareBadInput,
    testing::Values(
        lahaut::test::BadCase{"out_is_required", "compare --scene seed", {"--out", "required"}},
        lahaut::test::BadCase{"json_needs_fidelity", "compare --json", {"--json", "--fidelity"}},
        lahaut::test::BadCase{"fidelity_alone_takes_no_scene", "compare --fidelity --scene film",
                              {"--scene", "--fidelity without --out"}},
        lahaut::test::BadCase{"json_is_the_table_alone", "compare --fidelity --json --out {tmp}/cmp",
                              {"--json", "without --out"}},
        lahaut::test::BadCase{"unknown_scene", "compare --scene nosuchscene --out {tmp}/cmp",
                              {"unknown scene 'nosuchscene'"}},
        lahaut::test::BadCase{"negative_seconds", "compare --scene seed --seconds -1 --out {tmp}/cmp",
                              {"--seconds", "-1 is out of range"}},
        // Both backends, always: --backend is not one of compare's options.
        lahaut::test::BadCase{"backend_not_an_option", "compare --scene seed --backend bullet --out {tmp}/cmp",
                              {"--backend", "not expected"}}),
    lahaut::test::bad_case_name);

TEST(BenchCommand, WithPlainRunsTheUntunedBulletAndGivesTheRatio) {
  const CliResult r = run_lahaut("bench --scene seed --balloons 20 --steps 20 --warmup 5 --backend bullet --with-plain");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("bullet-plain"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bullet-plain/bullet time ratio"), std::string::npos) << r.out;
  const CliResult one = run_lahaut("bench --scene seed --steps 5 --warmup 0 --backend bullet-plain");
  EXPECT_EQ(one.exit_code, 0) << one.err;
  // Not offered to the other commands.
  EXPECT_EQ(run_lahaut("step --scene seed --backend bullet-plain").exit_code, 2);
}

}  // namespace
