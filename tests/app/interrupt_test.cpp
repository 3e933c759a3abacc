// Ctrl+C (SIGINT) or SIGTERM while `step --csv` or `compare --out` writes: no hidden .partial
// file is left behind (nor the directory compare created), and the process ends killed by that
// signal, as the shell that started it expects. The signal goes to the run's process group, as
// a terminal's Ctrl+C does. tests/render/render_interrupt_command_test.cpp does `render`.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <string>

#include "app/argv_runner.hpp"

namespace fs = std::filesystem;
using lahaut::test::fresh_dir;
using lahaut::test::partial_written;
using lahaut::test::start_lahaut;
using lahaut::test::tree;
using lahaut::test::wait_lahaut;
using lahaut::test::wait_until;

namespace {

class Interrupted : public ::testing::TestWithParam<int> {
 protected:
  // Starts the command in dir, waits until it has written into a temporary, signals it.
  void interrupt(const std::vector<std::string>& args, const fs::path& dir) {
    const auto started = start_lahaut(args, dir);
    ASSERT_GT(started.pid, 0);
    const bool writing = wait_until([&] { return partial_written(dir); });
    ::kill(-started.pid, GetParam());
    const auto r = wait_lahaut(started);
    ASSERT_TRUE(writing) << "the run never started writing: " << r.err;
    EXPECT_FALSE(r.exited) << "exit " << r.exit_code << ": " << r.err;
    EXPECT_EQ(r.signal, GetParam()) << r.err;
  }
};

TEST_P(Interrupted, StepCsvLeavesNoPartialFile) {
  const fs::path dir = fresh_dir("interrupt_step_" + std::to_string(GetParam()));
  // Hours of steps: it is still writing when the signal comes.
  interrupt({"step", "--scene", "seed", "--seconds", "1000000", "--csv", "out.csv"}, dir);
  EXPECT_TRUE(tree(dir).empty()) << *tree(dir).begin();
  fs::remove_all(dir);
}

TEST_P(Interrupted, CompareLeavesNoPartialFileNorTheDirectoryItMade) {
  const fs::path dir = fresh_dir("interrupt_compare_" + std::to_string(GetParam()));
  interrupt({"compare", "--scene", "seed", "--seconds", "100000", "--out", "cmp"}, dir);
  EXPECT_TRUE(tree(dir).empty()) << *tree(dir).begin();
  fs::remove_all(dir);
}

TEST_P(Interrupted, CompareIntoAnExistingDirectoryLeavesItAsItWas) {
  const fs::path dir = fresh_dir("interrupt_compare_existing_" + std::to_string(GetParam()));
  fs::create_directory(dir / "cmp");
  std::ofstream(dir / "cmp" / "mine.txt") << "the user's\n";
  interrupt({"compare", "--scene", "seed", "--seconds", "100000", "--out", "cmp"}, dir);
  EXPECT_EQ(tree(dir), (std::set<std::string>{"cmp", "cmp/mine.txt"}));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupted, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(i.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

// A run started with SIGINT ignored (nohup, `cmd &` in a script) keeps ignoring it: the handler
// is not put in its place.
TEST(Interrupt, AnIgnoredSigintStaysIgnored) {
  const fs::path dir = fresh_dir("interrupt_ignored");
  struct sigaction ign {}, old {};
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  ::sigaction(SIGINT, &ign, &old);  // inherited through fork and exec
  const auto started = start_lahaut({"step", "--scene", "seed", "--seconds", "1000000", "--csv", "out.csv"}, dir);
  ::sigaction(SIGINT, &old, nullptr);
  ASSERT_TRUE(wait_until([&] { return partial_written(dir); }));
  ::kill(started.pid, SIGINT);
  // Still running a while later; then ended for good.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(::waitpid(started.pid, nullptr, WNOHANG), 0) << "SIGINT ended a run that ignores it";
  ::kill(started.pid, SIGTERM);
  const auto r = wait_lahaut(started);
  EXPECT_EQ(r.signal, SIGTERM);
  EXPECT_TRUE(tree(dir).empty());
  fs::remove_all(dir);
}

}  // namespace
