// `lahaut step --save-state / --load-state`: a run cut in two through a state file ends in the
// same state hash as the run in one go, on both backends; a diverged run exits 3 with the JSON's
// diverged and divergence set; a file that is not a state is refused with one line and exit 2; a
// state carries its scene and backend, and options that would change them are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "physics/backend.hpp"

namespace {

namespace fs = std::filesystem;

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("lahaut_state_" + std::to_string(::getpid()) + "_" + name);
}

class StepState : public testing::TestWithParam<std::string> {};

TEST_P(StepState, ARunCutInTwoEndsWhereTheWholeRunEnds) {
  const std::string common = "step --scene up --balloons 80 --backend " + GetParam();
  const CliResult whole = run_lahaut(common + " --seconds 2 --json");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const fs::path file = temp(GetParam() + ".state");
  const CliResult first = run_lahaut(common + " --seconds 1 --save-state " + file.string());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_TRUE(fs::exists(file));
  const CliResult second = run_lahaut("step --load-state " + file.string() + " --seconds 1 --json");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const auto a = nlohmann::json::parse(whole.out), b = nlohmann::json::parse(second.out);
  EXPECT_EQ(a["state_hash"], b["state_hash"]);
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(b["backend"], GetParam());
  EXPECT_DOUBLE_EQ(a["sim_seconds"].get<double>(), b["sim_seconds"].get<double>());
  EXPECT_EQ(a["max_string_stretch"], b["max_string_stretch"]);
  fs::remove(file);
}

INSTANTIATE_TEST_SUITE_P(BothBackends, StepState, testing::ValuesIn(lahaut::backend_names()));

TEST(StepState, ADivergedRunExitsThreeWithTheJsonSaying) {
  const fs::path scene = temp("absurd.toml");
  // Curtains far too stiff for their explicit substeps: they blow up on the first step.
  std::ofstream(scene) << "extends = \"seed\"\n[curtains]\nstiffness = 1e6\n";
  const CliResult r = run_lahaut("step --scene " + scene.string() + " --seconds 1 --json");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["diverged"].get<bool>());
  const std::string why = j["divergence"].get<std::string>();
  EXPECT_EQ(why.rfind("curtain 0: ", 0), 0u) << why;
  EXPECT_NE(why.find("curtains.stiffness = 1e+06"), std::string::npos) << why;
  EXPECT_NE(why.find("dt = 0.0166667"), std::string::npos) << why;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  fs::remove(scene);
}

TEST(StepState, AFileThatIsNotAStateIsRefusedInOneLine) {
  const fs::path bogus = temp("bogus.state");
  std::ofstream(bogus) << "not a state\n";
  CliResult r = run_lahaut("step --load-state " + bogus.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(bogus.string()), std::string::npos) << r.err;
  r = run_lahaut("step --load-state " + temp("missing").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;

  // A real state cut short.
  const fs::path file = temp("cut.state");
  ASSERT_EQ(run_lahaut("step --seconds 0.5 --save-state " + file.string()).exit_code, 0);
  fs::resize_file(file, fs::file_size(file) / 2);
  r = run_lahaut("step --load-state " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  fs::remove(bogus);
  fs::remove(file);
}

TEST(StepState, TheStateDecidesTheSceneAndTheBackend) {
  // A complete state saved on one backend, loaded while asking for the other (or for another
  // scene, count, seed or step): refused in one line naming the option, exit 2, nothing written.
  for (const std::string saved_on : {"custom", "bullet"}) {
    const std::string other = saved_on == "custom" ? "bullet" : "custom";
    const fs::path file = temp(saved_on + "_whole.state"), out = temp(saved_on + "_after.state");
    fs::remove(out);
    ASSERT_EQ(run_lahaut("step --scene seed --backend " + saved_on + " --seconds 0.5 --save-state " + file.string())
                  .exit_code,
              0);
    const std::vector<std::pair<std::string, std::string>> asks{
        {"--backend", "--backend " + other}, {"--scene", "--scene up"}, {"--balloons", "--balloons 7"},
        {"--birds", "--birds 3"},            {"--seed", "--seed 9"},    {"--dt", "--dt 0.01"}};
    for (const auto& [option, args] : asks) {
      const CliResult r = run_lahaut("step --load-state " + file.string() + " " + args + " --seconds 0.1 --json " +
                                     "--save-state " + out.string());
      EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
      EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
      EXPECT_NE(r.err.find("--load-state"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(option + " cannot change"), std::string::npos) << r.err;
      EXPECT_TRUE(r.out.empty()) << args << ": " << r.out;
      EXPECT_FALSE(fs::exists(out)) << args << " wrote a state";
    }
    // Without them the run continues on the backend and scene it was saved on.
    const CliResult r = run_lahaut("step --load-state " + file.string() + " --seconds 0.5 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["backend"], saved_on);
    EXPECT_EQ(j["scene"], "seed");
    EXPECT_NEAR(j["sim_seconds"].get<double>(), 1.0, 1e-9);  // 0.5 s saved, 0.5 s more
    fs::remove(file);
  }
}

}  // namespace
