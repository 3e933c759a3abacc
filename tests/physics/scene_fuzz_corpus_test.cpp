// The scene fuzzer's corpus (tests/fuzz_corpus/scene_toml: the shipped scenes and every input a
// fuzzer ever stopped on), run in the ordinary suite so the asan preset checks it without clang:
// each file loads or is refused with a one-line SceneError naming it, and nothing else happens.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scene_toml.hpp"

namespace lahaut {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(LAHAUT_TEST_DATA) / ".." / "fuzz_corpus" / "scene_toml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The message of the SceneError `text` is refused with, "" when it loads.
std::string refusal(const std::string& text) {
  try {
    (void)load_scene_string(text, "corpus.toml", fs::path());
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFuzzCorpus, EveryFileLoadsOrIsRefusedOnOneLine) {
  int files = 0, loaded = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    ++files;
    const std::string why = refusal(slurp(entry.path()));
    if (why.empty()) {
      ++loaded;
      continue;
    }
    EXPECT_EQ(why.rfind("corpus.toml", 0), 0u) << entry.path() << ": " << why;
    EXPECT_EQ(why.find('\n'), std::string::npos) << entry.path() << ": " << why;
  }
  EXPECT_GE(files, 10);
  EXPECT_GE(loaded, 7);  // the seven shipped scenes, minimised, load
}

// toml++ 3.3.0 reaches __builtin_unreachable on a non-ASCII letter (U+045B) in a bare key
// (marzer/tomlplusplus#295); Debian's compiled library happens to report a syntax error.
TEST(SceneFuzzCorpus, NonAsciiInABareKeyIsASyntaxError) {
  const std::string why = refusal(slurp(kCorpus / "toml_unreachable.toml"));
  EXPECT_NE(why.find("corpus.toml:1:5: syntax error"), std::string::npos) << why;
}

}  // namespace
}  // namespace lahaut
