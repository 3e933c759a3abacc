// `lahaut run` without a window: bad scenes and options are refused with one line and exit 2
// before any window opens, and no display is answered with one line too.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/cli_runner.hpp"

namespace {

// run_lahaut with an environment prefix ("env -u DISPLAY").
CliResult run_lahaut_env(const std::string& env, const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string stem = "lahaut_sandbox_cli_" + std::to_string(::getpid());
  const auto out = dir / (stem + ".out"), err = dir / (stem + ".err");
  const std::string cmd =
      env + " " + LAHAUT_EXE + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(SandboxCli, UnknownSceneExitsTwoWithOneLine) {
  const CliResult r = run_lahaut("run --scene does_not_exist");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("does_not_exist"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(SandboxCli, BadSceneFileExitsTwoWithOneLine) {
  const CliResult r =
      run_lahaut(std::string("run --scene ") + LAHAUT_TEST_DATA + "/scenes/syntax_error.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("syntax_error.toml"), std::string::npos) << r.err;
}

TEST(SandboxCli, UnknownBackendExitsTwo) {
  const CliResult r = run_lahaut("run --scene seed --backend nope");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
}

TEST(SandboxCli, HelpListsTheAutomationOptions) {
  const CliResult r = run_lahaut("run --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt :
       {"--scene", "--backend", "--quit-after", "--screenshot-on-exit", "--stats-on-exit"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST(SandboxCli, NoDisplayIsOneLine) {
  const CliResult r =
      run_lahaut_env("env -u DISPLAY -u WAYLAND_DISPLAY", "run --scene seed --quit-after 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("OpenGL"), std::string::npos) << r.err;
}

}  // namespace
