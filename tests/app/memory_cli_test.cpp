// Memory is predicted and bounded (issue 17), through the real `lahaut`: a count whose estimate
// is above --max-memory is refused up front with one line naming the count, the need and the cap
// (exit 2); a large count is either sound or refused clearly; an allocation that fails later
// becomes one line and exit 2, never "std::bad_alloc" with exit 1.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "app/cli_runner.hpp"

namespace {

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(MemoryCli, ATinyCapRefusesWithTheCountTheNeedAndTheCap) {
  const CliResult r = run_lahaut("step --scene up --balloons 20000 --max-memory 16M --seconds 1 --json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("scene up with 20000 balloons needs about "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("more than the --max-memory cap of 16 MiB"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  // The same for bench and compare, which share the option.
  const auto cmp = std::filesystem::temp_directory_path() / ("lahaut_mem_cmp_" + std::to_string(::getpid()));
  for (const std::string& cmd : {std::string("bench --steps 1 --warmup 0"),
                                "compare --seconds 1 --no-plot --out " + cmp.string()}) {
    const CliResult b = run_lahaut(cmd + " --scene up --balloons 20000 --max-memory 16M");
    EXPECT_EQ(b.exit_code, 2) << cmd << ": " << b.err;
    EXPECT_EQ(lines(b.err), 1) << b.err;
    EXPECT_NE(b.err.find("more than the --max-memory cap of 16 MiB"), std::string::npos) << cmd << ": " << b.err;
  }
  EXPECT_FALSE(std::filesystem::exists(cmp)) << "compare leaves no directory";
}

TEST(MemoryCli, ABadSizeIsRefusedByTheOption) {
  const CliResult r = run_lahaut("step --scene up --max-memory 12x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--max-memory"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'12x' is not a memory size"), std::string::npos) << r.err;
}

TEST(MemoryCli, TwentyThousandBalloonsAreSoundOrRefusedClearly) {
  // On custom (the default cap holds them): a sound start, within the overlap bound.
  const CliResult r = run_lahaut("step --scene up --balloons 20000 --seconds 0.1 --json");
  if (r.exit_code == 2) {
    EXPECT_NE(r.err.find("needs about"), std::string::npos) << r.err;
  } else {
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["diverged"].get<bool>()) << j["divergence"];
    EXPECT_LT(j["max_penetration_ratio"].get<double>(), 0.05);
    EXPECT_EQ(j["balloons_attached"].get<int>(), 20000);
  }
  // On Bullet (25 KiB a balloon) under a 256 MiB cap: refused, with Bullet's need.
  const CliResult b = run_lahaut("step --scene up --backend bullet --balloons 20000 --max-memory 256M --json");
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_EQ(lines(b.err), 1) << b.err;
  EXPECT_NE(b.err.find("scene up with 20000 balloons needs about"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("MiB, more than the --max-memory cap of 256 MiB"), std::string::npos) << b.err;
}

TEST(MemoryCli, AnAllocationThatFailsLaterIsOneLineAndExitTwo) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of address space for its shadow at start-up, so under
  // `ulimit -v` the asan build of lahaut cannot start at all (and limit_memory skips RLIMIT_AS
  // there for the same reason). The release suite runs this case.
  GTEST_SKIP() << "an address-space limit cannot be tested under AddressSanitizer";
#endif
  // The address space capped by the shell below what the run needs, the estimate under the cap:
  // the build's allocations fail, and main turns std::bad_alloc into one line.
  const std::string cmd = std::string("bash -c 'ulimit -v 200000; exec ") + LAHAUT_EXE +
                          " step --scene seed --balloons 300000 --max-memory 8G --seconds 0.1 --json'";
  const auto dir = std::filesystem::temp_directory_path();
  const auto err = dir / ("lahaut_oom_" + std::to_string(::getpid()) + ".err");
  const auto out = dir / ("lahaut_oom_" + std::to_string(::getpid()) + ".out");
  const int status = std::system((cmd + " >" + out.string() + " 2>" + err.string()).c_str());
  const std::string e = slurp(err), o = slurp(out);
  std::filesystem::remove(err);
  std::filesystem::remove(out);
  ASSERT_TRUE(WIFEXITED(status)) << "killed instead of failing cleanly: " << e;
  EXPECT_EQ(WEXITSTATUS(status), 2) << e;
  EXPECT_EQ(lines(e), 1) << e;
  EXPECT_NE(e.find("lahaut: out of memory: scene seed with 300000 balloons (estimated at "), std::string::npos) << e;
  EXPECT_NE(e.find("under the --max-memory cap of 8.0 GiB"), std::string::npos) << e;
  EXPECT_EQ(e.find("std::bad_alloc"), std::string::npos) << e;
  EXPECT_EQ(o, "");
}

}  // namespace
