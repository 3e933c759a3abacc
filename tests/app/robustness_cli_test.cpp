// Bad input through the real `lahaut` (step, bench, compare): every case of docs/robustness.md's
// "Bad input" table that needs no display. Each must exit 2 with exactly one line on stderr that
// names the file (and line or key) or the option, and leave no output file, not even a partial
// or temporary one, in the run's directory. The render command's cases are in
// tests/render/render_bad_input_command_test.cpp, the sandbox's in sandbox_robustness_test.cpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "app/bad_input_runner.hpp"

namespace fs = std::filesystem;

namespace {

using lahaut::test::BadCase;
using lahaut::test::BadInput;
using lahaut::test::listing;

// The file-size limit of 2 blocks (1 KiB, SIGXFSZ ignored so that write() fails with EFBIG) stops
// a CSV a few rows in: a write that fails midway.
const std::string kSmallDisk = "trap '' XFSZ; ulimit -f 2; ";

const std::vector<BadCase> kCases = {
    // Scene files.
    {"scene_syntax_error",
     "step --scene {data}/scenes/syntax_error.toml --csv {tmp}/out.csv",
     {"syntax_error.toml:5:", "syntax error"}},
    {"scene_binary_file",
     "step --scene {data}/scenes/binary.toml --csv {tmp}/out.csv",
     {"binary.toml:1:", "syntax error"}},
    {"scene_unknown_key",
     "step --scene {data}/scenes/unknown_key.toml --csv {tmp}/out.csv",
     {"unknown_key.toml:4:", "unknown key 'balloons.cuont'", "did you mean 'balloons.count'"}},
    {"scene_wrong_type",
     "step --scene {data}/scenes/wrong_type.toml --csv {tmp}/out.csv",
     {"wrong_type.toml:4:", "'house.mass' must be a number, got string"}},
    {"scene_negative_value",
     "step --scene {data}/scenes/negative_mass.toml --csv {tmp}/out.csv",
     {"negative_mass.toml:4:", "'house.mass' must be > 0, got -3"}},
    {"scene_zero_value",
     "step --scene {data}/scenes/zero_dt.toml --csv {tmp}/out.csv",
     {"zero_dt.toml:3:", "'dt' must be in (0, 1], got 0"}},
    {"scene_nan_value",
     "step --scene {data}/scenes/nan_value.toml --csv {tmp}/out.csv",
     {"nan_value.toml:4:", "'air.density' must be finite, got nan"}},
    {"scene_infinite_value",
     "step --scene {data}/scenes/inf_value.toml --csv {tmp}/out.csv",
     {"inf_value.toml:4:", "'strings.stiffness' must be finite, got inf"}},
    {"scene_count_too_large_for_memory",
     "step --scene {data}/scenes/huge_count.toml --csv {tmp}/out.csv",
     {"huge_count.toml:4:", "balloons.count = 1000000000 needs about", "GiB", "more than the"}},
    {"scene_count_written_as_float",
     "step --scene {data}/scenes/float_count.toml --csv {tmp}/out.csv",
     {"float_count.toml:4:", "'balloons.count' must be an integer, got float 1e+09 (write 1000000000)"}},
    {"scene_extends_missing_file",
     "step --scene {data}/scenes/missing_extends.toml --csv {tmp}/out.csv",
     {"missing_extends.toml:1:", "no_such_file.toml", "cannot open (No such file or directory)"}},
    {"scene_extends_itself",
     "step --scene {data}/scenes/self_extends.toml --csv {tmp}/out.csv",
     {"self_extends.toml:1:", "extends cycle"}},
    {"scene_extends_cycle",
     "step --scene {data}/scenes/cycle_a.toml --csv {tmp}/out.csv",
     {"cycle_b.toml:1:", "extends cycle", "cycle_a.toml -> "}},
    {"scene_file_missing",
     "step --scene {tmp}/nowhere.toml --csv {tmp}/out.csv",
     {"nowhere.toml: cannot open (No such file or directory)"}},
    {"scene_name_unknown",
     "step --scene sed --csv {tmp}/out.csv",
     {"unknown scene 'sed'", "did you mean 'seed'?"}},
    {"scene_steps_too_many",
     "step --scene {data}/scenes/tiny_dt.toml --seconds 10 --csv {tmp}/out.csv",
     {"--seconds 10", "dt of 1e-09", "1e+10 steps", "more than the 1e+09"}},
    // Scene options.
    {"option_dt_nan", "step --dt nan --csv {tmp}/out.csv", {"--dt", "nan is not finite"}},
    {"option_dt_out_of_range", "step --dt 2 --csv {tmp}/out.csv", {"--dt", "2 is out of range", "[1e-06, 1]"}},
    {"option_balloons_negative", "step --balloons -1 --csv {tmp}/out.csv", {"--balloons", "-1 is out of range"}},
    {"option_balloons_not_an_integer",
     "step --balloons 1e9 --csv {tmp}/out.csv",
     {"--balloons", "'1e9' is not an integer"}},
    {"option_balloons_too_large_for_memory",
     "step --balloons 100000000 --csv {tmp}/out.csv",
     {"scene seed with --balloons 100000000", "balloons.count = 100000000 needs about", "GiB"}},
    {"option_birds_out_of_range", "step --birds 100001 --csv {tmp}/out.csv", {"--birds", "100001 is out of range"}},
    {"option_seed_negative", "step --seed -1 --csv {tmp}/out.csv", {"--seed", "-1"}},
    {"option_seed_not_a_number", "step --seed abc --csv {tmp}/out.csv", {"--seed", "abc"}},
    {"option_backend_unknown", "step --backend bulet --csv {tmp}/out.csv", {"--backend", "bulet"}},
    {"option_seconds_negative", "step --seconds -1 --csv {tmp}/out.csv", {"--seconds", "-1 is out of range"}},
    {"option_seconds_infinite", "step --seconds inf --csv {tmp}/out.csv", {"--seconds", "inf is not finite"}},
    {"option_unknown", "step --ballons 3 --csv {tmp}/out.csv", {"--ballons"}},
    {"bench_steps_zero", "bench --steps 0 --csv {tmp}/out.csv", {"--steps", "0 is out of range"}},
    {"bench_warmup_negative", "bench --warmup -1 --csv {tmp}/out.csv", {"--warmup", "-1 is out of range"}},
    {"bench_threads_out_of_range", "bench --threads 3 --csv {tmp}/out.csv", {"--threads", "3 is out of range"}},
    {"compare_seconds_out_of_range", "compare --seconds 0 --out {tmp}/cmp", {"--seconds", "0 is out of range"}},
    {"compare_seconds_nan", "compare --seconds nan --out {tmp}/cmp", {"--seconds", "nan is not finite"}},
    // Output files.
    {"csv_directory_missing",
     "step --scene seed --seconds 0.1 --csv {tmp}/no/such/dir/out.csv",
     {"out.csv: cannot write (No such file or directory)"}},
    {"csv_is_a_directory", "step --scene seed --seconds 0.1 --csv {tmp}", {": cannot write (it is a directory)"}},
    {"csv_write_fails_midway",
     "step --scene seed --seconds 2 --csv {tmp}/out.csv",
     {"out.csv: cannot write (File too large); no file written"},
     kSmallDisk},
    {"bench_csv_write_fails_midway",
     "bench --scene seed --steps 200 --warmup 0 --csv {tmp}/out.csv",
     {"out.csv: cannot write (File too large); no file written"},
     kSmallDisk},
    {"compare_bad_scene_leaves_no_directory",
     "compare --scene {data}/scenes/negative_mass.toml --seconds 1 --no-plot --out {tmp}/cmp",
     {"negative_mass.toml:4:", "house.mass"}},
    {"compare_out_is_a_file",
     "compare --scene seed --seconds 1 --no-plot --out {tmp}/taken",
     {"taken: cannot create the output directory (a file is there)"},
     "",
     "touch {tmp}/taken"},
    {"compare_write_fails_midway",
     "compare --scene seed --seconds 3 --no-plot --out {tmp}/cmp",
     {"compare.csv: cannot write (File too large); no file written"},
     kSmallDisk},
};

// Named in docs/robustness.md as Cases/BadInput.Cli/LABEL.
TEST_P(BadInput, Cli) { expect_refused(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(kCases), lahaut::test::bad_case_name);

// The same commands succeed once the input is good, and then write their file: the cases above
// fail for the reason they name, not because the command cannot write at all.
TEST(GoodCli, TheSameOutputsAreWrittenWhenTheInputIsGood) {
  const fs::path dir = fs::temp_directory_path() / ("lahaut_good_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string exe = LAHAUT_EXE;
  const std::string quiet = " >/dev/null 2>&1";
  EXPECT_EQ(std::system((exe + " step --scene seed --seconds 0.5 --csv " + (dir / "s.csv").string() + quiet).c_str()), 0);
  EXPECT_EQ(std::system((exe + " bench --scene seed --steps 5 --warmup 0 --csv " + (dir / "b.csv").string() + quiet).c_str()), 0);
  EXPECT_EQ(std::system((exe + " compare --scene seed --seconds 0.5 --no-plot --out " + (dir / "cmp").string() + quiet).c_str()), 0);
  // 0.5 s at the seed's dt of 1/60: a header and 30 rows.
  std::ifstream csv(dir / "s.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 31);
  EXPECT_TRUE(fs::exists(dir / "b.csv"));
  EXPECT_TRUE(fs::exists(dir / "cmp" / "compare.csv"));
  EXPECT_TRUE(fs::exists(dir / "cmp" / "summary.md"));
  // Nothing else: no temporary left beside them.
  std::set<std::string> expected = {"s.csv", "b.csv", "cmp", "cmp/compare.csv", "cmp/summary.md"};
  EXPECT_EQ(listing(dir), expected);
  fs::remove_all(dir);
}

// A run that fails midway leaves an older file of the same name as it was.
TEST(BadOutput, AFailedRunKeepsTheOlderFile) {
  const fs::path dir = fs::temp_directory_path() / ("lahaut_old_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path csv = dir / "out.csv";
  std::ofstream(csv) << "an older run\n";
  const std::string cmd = kSmallDisk + LAHAUT_EXE + " step --scene seed --seconds 2 --csv " + csv.string() +
                          " >/dev/null 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(lahaut::test::read_text(csv), "an older run\n");
  EXPECT_EQ(listing(dir), std::set<std::string>{"out.csv"});
  fs::remove_all(dir);
}

TEST(RobustnessDocs, EveryCliCaseHasARowInTheTable) {
  lahaut::test::expect_rows_in_docs(kCases, "Cases/BadInput.Cli");
}

}  // namespace
