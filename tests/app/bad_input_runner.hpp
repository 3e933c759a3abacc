// Runs `lahaut` on a bad input and checks what docs/robustness.md promises for every row of its
// "Bad input" table: exit code 2, exactly one line on stderr holding the given words (the file
// and line or key, or the option, and the reason), and no file left in the run's directory that
// was not there before (no output, no partial or temporary file). Used by the app and render tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace lahaut::test {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// Every path under dir, relative to it.
inline std::set<std::string> listing(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    names.insert(e.path().lexically_relative(dir).string());
  return names;
}

struct BadCase {
  const char* label;  // the test's name, as docs/robustness.md's table gives it
  std::string args;   // after `lahaut`: {data} is tests/data, {tmp} the case's own directory
  std::vector<std::string> words;  // the one line on stderr holds every one of them
  std::string prefix = {};         // shell run first, in the same shell (ulimit, PATH=...)
  std::string setup = {};          // shell run before, whose files may stay (a file in the way)
};

inline void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

inline std::string bad_case_name(const ::testing::TestParamInfo<BadCase>& info) { return info.param.label; }

// A fresh directory per case; the case's check.
class BadInput : public ::testing::TestWithParam<BadCase> {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("lahaut_bad_input_" + std::to_string(::getpid()) + "_" + GetParam().label);
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string expand(const std::string& s) const {
    return replace_all(replace_all(s, "{data}", LAHAUT_TEST_DATA), "{tmp}", dir_.string());
  }

  void expect_refused(const BadCase& c) {
    const std::filesystem::path err = dir_.string() + ".stderr";
    if (!c.setup.empty()) {
      ASSERT_EQ(std::system(expand(c.setup).c_str()), 0) << c.setup;
    }
    const std::set<std::string> before = listing(dir_);
    const std::string cmd = expand(c.prefix) + LAHAUT_EXE + " " + expand(c.args) + " >/dev/null 2>" + err.string() +
                            " </dev/null";
    const int status = std::system(cmd.c_str());
    const std::string e = read_text(err);
    std::filesystem::remove(err);
    ::testing::Test::RecordProperty("stderr", e);  // in --gtest_output=xml: the docs table's text
    ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal: " << e;
    EXPECT_EQ(WEXITSTATUS(status), 2) << e;
    ASSERT_FALSE(e.empty());
    EXPECT_EQ(e.find('\n'), e.size() - 1) << "not exactly one line:\n" << e;
    for (const auto& w : c.words) EXPECT_NE(e.find(expand(w)), std::string::npos) << "'" << w << "' missing: " << e;
    EXPECT_EQ(listing(dir_), before) << "an output (or temporary) file was left behind";
  }

  std::filesystem::path dir_;
};

// The "Bad input" table of docs/robustness.md names `Cases/BadInput.<suite>/<label>` for each
// case: the check that every case has its row.
inline void expect_rows_in_docs(const std::vector<BadCase>& cases, const std::string& test_name) {
  const std::string doc = read_text(std::filesystem::path(LAHAUT_TEST_DATA) / ".." / ".." / "docs" / "robustness.md");
  ASSERT_FALSE(doc.empty()) << "docs/robustness.md not found";
  for (const BadCase& c : cases)
    EXPECT_NE(doc.find(test_name + "/" + c.label), std::string::npos)
        << c.label << " has no row in docs/robustness.md";
}

}  // namespace lahaut::test
