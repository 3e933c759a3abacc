// No user string reaches a shell: `step --csv` and `compare --out` (its plot script included)
// take output names made of shell syntax (quotes, `;`, `$(...)`, backticks, pipes) as plain
// names. Each run happens in a fresh directory; the check is that the output is there under
// exactly that name and nothing else is (a command a shell ran would have left its PWNED file).
// tests/render/render_output_names_command_test.cpp does the same for `render --out`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "app/argv_runner.hpp"

namespace fs = std::filesystem;
using lahaut::test::file_text;
using lahaut::test::fresh_dir;
using lahaut::test::hostile_names;
using lahaut::test::run_lahaut_argv;
using lahaut::test::tree;

namespace {

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

TEST(OutputNames, StepCsvTakesTheNameAsItIs) {
  for (const std::string& name : hostile_names()) {
    SCOPED_TRACE(name);
    const fs::path dir = fresh_dir("names_step");
    // 0.25 s of the seed scene at dt 1/60: 15 steps, 15 rows under the header.
    const auto r = run_lahaut_argv({"step", "--scene", "seed", "--seconds", "0.25", "--csv", name}, dir);
    ASSERT_TRUE(r.exited && r.exit_code == 0) << r.err;
    EXPECT_EQ(tree(dir), std::set<std::string>{name});
    const std::string csv = file_text(dir / name);
    EXPECT_EQ(csv.rfind("time,house_x", 0), 0u) << csv.substr(0, 80);
    EXPECT_EQ(lines(csv), 16u);
    fs::remove_all(dir);
  }
}

// The real plot script where python3 has matplotlib: the picture arrives in the named directory.
TEST(OutputNames, CompareOutTakesTheNameAsItIs) {
  for (const std::string& name : hostile_names()) {
    SCOPED_TRACE(name);
    const fs::path dir = fresh_dir("names_compare");
    const auto r = run_lahaut_argv({"compare", "--scene", "seed", "--seconds", "0.5", "--out", name}, dir);
    ASSERT_TRUE(r.exited && r.exit_code == 0) << r.err;
    const std::string summary = file_text(dir / name / "summary.md");
    std::set<std::string> want = {name, name + "/compare.csv", name + "/summary.md"};
    // Plotted, or skipped for want of python3 or matplotlib; never failed.
    EXPECT_EQ(summary.find("Plot failed"), std::string::npos) << summary;
    if (summary.find("`compare.png`:") != std::string::npos) want.insert(name + "/compare.png");
    EXPECT_EQ(tree(dir), want);
    fs::remove_all(dir);
  }
}

// A stand-in python records the arguments it was given: each is the name as the user wrote it,
// one argument each (the plot script's own path is one of those names too).
TEST(OutputNames, ThePlotScriptGetsEachPathAsOneArgument) {
  const fs::path tools = fresh_dir("names_plot_tools");
  const fs::path log = tools / "args.log";
  const fs::path python = tools / "python";
  {
    std::ofstream f(python);
    // Exit 3 is the real script's "no matplotlib": the run goes on without a picture.
    f << "#!/bin/sh\nprintf '%s\\n' \"$@\" > '" << log.string() << "'\nexit 3\n";
  }
  fs::permissions(python, fs::perms::owner_all);
  const fs::path script = tools / (hostile_names()[0] + ".py");
  std::ofstream(script) << "# never run: the stand-in python only lists its arguments\n";
  for (const std::string& name : hostile_names()) {
    SCOPED_TRACE(name);
    const fs::path dir = fresh_dir("names_plot");
    fs::remove(log);
    const auto r = run_lahaut_argv({"compare", "--scene", "seed", "--seconds", "0.2", "--out", name, "--python",
                                    python.string(), "--plot-script", script.string()},
                                   dir);
    ASSERT_TRUE(r.exited && r.exit_code == 0) << r.err;
    std::istringstream args(file_text(log));
    std::vector<std::string> got;
    for (std::string line; std::getline(args, line);) got.push_back(line);
    ASSERT_EQ(got.size(), 4u) << file_text(log);
    EXPECT_EQ(got[0], script.string());
    EXPECT_EQ(got[1], name + "/compare.csv");
    // The picture goes to a hidden temporary beside compare.png, renamed once whole.
    EXPECT_EQ(got[2].rfind(name + "/.compare.partial-", 0), 0u) << got[2];
    EXPECT_TRUE(got[2].ends_with(".png")) << got[2];
    EXPECT_EQ(got[3], "seed");
    EXPECT_EQ(tree(dir), (std::set<std::string>{name, name + "/compare.csv", name + "/summary.md"}));
    EXPECT_NE(file_text(dir / name / "summary.md").find("Plot skipped"), std::string::npos);
    fs::remove_all(dir);
  }
  fs::remove_all(tools);
}

}  // namespace
