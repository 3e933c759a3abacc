// docs/scenes.md against the key table: every key has a row in its table's section, with the
// table's type and unit, the default the writer gives and where it is set (its sandbox panel,
// or the file only); no row documents a key that is gone.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "scene_keys.hpp"
#include "scene_test_support.hpp"

namespace lahaut {
namespace {

struct Row {
  std::string type, default_value, unit, meaning, sandbox;
};
using Key = std::pair<std::string, std::string>;  // (table, key); table "" for top-level keys

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::map<Key, Row> docs_rows() {
  std::ifstream in(test::docs_file("scenes.md"));
  EXPECT_TRUE(in) << test::docs_file("scenes.md");
  std::map<Key, Row> rows;
  bool in_keys = false;  // inside a section of key rows
  std::string section, line;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      const auto a = line.find("`["), b = line.find("]`");
      in_keys = line.rfind("### ", 0) == 0 && (line.find("Top-level keys") != std::string::npos ||
                                               (a != std::string::npos && b > a));
      section = in_keys && a != std::string::npos ? line.substr(a + 2, b - a - 2) : "";
      continue;
    }
    if (!in_keys || line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string c; std::getline(ss, c, '|');) cells.push_back(trim(c));
    EXPECT_GE(cells.size(), 6u) << line;
    if (cells.size() < 6) continue;
    const std::string key = cells[0].substr(1, cells[0].size() - 2);
    EXPECT_TRUE(rows.emplace(Key{section, key}, Row{cells[1], cells[2], cells[3], cells[4], cells[5]}).second)
        << "documented twice: " << section << "." << key;
  }
  return rows;
}

// What scene_to_toml writes for each key of the defaults (SceneSpec{}: the seed numbers).
std::map<Key, std::string> written_defaults() {
  std::map<Key, std::string> out;
  std::stringstream ss(scene_to_toml(SceneSpec{}));
  std::string table, line;
  while (std::getline(ss, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      table = line.substr(1, line.size() - 2);
      continue;
    }
    const auto eq = line.find(" = ");
    out[{table, line.substr(0, eq)}] = line.substr(eq + 3);
  }
  return out;
}

TEST(SceneDocs, EveryKeyIsDocumentedWithItsTypeUnitAndDefault) {
  const auto rows = docs_rows();
  const auto defaults = written_defaults();
  ASSERT_FALSE(rows.empty());
  for (const auto& k : scene_keys::table()) {
    SCOPED_TRACE(k.full_name());
    const auto it = rows.find({std::string(k.table), std::string(k.name)});
    ASSERT_NE(it, rows.end()) << "no row for '" << k.full_name() << "' in docs/scenes.md";
    const Row& r = it->second;
    EXPECT_EQ(r.type, k.type_name());
    EXPECT_EQ(r.unit, k.unit);
    EXPECT_EQ(r.default_value,
              "`" + defaults.at({std::string(k.table), std::string(k.name)}) + "`");
    EXPECT_EQ(r.default_value, "`" + k.default_text() + "`");
    EXPECT_FALSE(r.meaning.empty());
  }
}

// The last column says where a user sets the key: its sandbox panel ("Balloons panel"), or
// "file only" for a key without a slider ("file only, live" when a running scene takes it, as
// Backend::update_params does for the palette). So every key is in a panel or documented as
// file-only, and the docs cannot claim a slider that is not there.
TEST(SceneDocs, EveryKeyIsInAPanelOrDocumentedAsFileOnly) {
  const auto rows = docs_rows();
  for (const auto& k : scene_keys::table()) {
    SCOPED_TRACE(k.full_name());
    const auto it = rows.find({std::string(k.table), std::string(k.name)});
    ASSERT_NE(it, rows.end());
    const std::string want = k.has_panel() ? std::string(k.slider.panel) + " panel"
                                           : (k.live ? "file only, live" : "file only");
    EXPECT_EQ(it->second.sandbox, want);
  }
}

TEST(SceneDocs, ExtendsIsDocumented) {
  const auto rows = docs_rows();
  EXPECT_TRUE(rows.count({"", "extends"}));
}

TEST(SceneDocs, NoRowForAKeyThatIsNotInTheTable) {
  for (const auto& [key, row] : docs_rows()) {
    if (key == Key{"", "extends"}) continue;
    EXPECT_NE(scene_keys::find(key.first, key.second), nullptr)
        << "docs/scenes.md documents '" << (key.first.empty() ? "" : key.first + ".") << key.second
        << "', which the loader does not know";
  }
}

TEST(SceneDocs, EveryTableHasASection) {
  const auto rows = docs_rows();
  for (auto t : scene_keys::table_names()) {
    bool found = false;
    for (const auto& [key, row] : rows) found = found || key.first == t;
    EXPECT_TRUE(found) << "no section `[" << t << "]` in docs/scenes.md";
  }
}

TEST(SceneDocs, TheExampleLoads) {
  std::ifstream in(test::docs_file("scenes.md"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto begin = text.find("```toml\n");
  ASSERT_NE(begin, std::string::npos);
  const auto end = text.find("```", begin + 8);
  const std::string example = text.substr(begin + 8, end - begin - 8);
  SceneSpec s;
  ASSERT_NO_THROW(s = load_scene_string(example, "scenes.md", {})) << example;
  EXPECT_EQ(s.name, "windy");
  EXPECT_EQ(s.balloons.count, 12);
  ASSERT_EQ(s.balloons.palette.size(), 2u);
}

}  // namespace
}  // namespace lahaut
