// set_scene_key: one key set from a TOML value outside a file (what the Python module's
// scene["key"] = value calls) says what a scene file's line says, and leaves the scene as it
// was on a refusal.
#include "scene_key_set.hpp"

#include <gtest/gtest.h>

#include "scene_keys.hpp"
#include "scene_toml.hpp"

namespace lahaut {
namespace {

std::string error_of(SceneSpec& spec, const std::string& key, const toml::node& value) {
  try {
    set_scene_key(spec, key, value, "scene seed");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// The reason a file gives for the same line ("<text>:2: REASON" -> "REASON").
std::string file_reason(const std::string& toml_text) {
  try {
    load_scene_string("extends = \"seed\"\n" + toml_text, "<text>", {});
  } catch (const SceneError& e) {
    const std::string m = e.what();
    return m.substr(m.find(": ") + 2);
  }
  return "";
}

TEST(SceneKeySet, SetsAKeyThroughTheTable) {
  SceneSpec spec = resolve_scene("seed");
  set_scene_key(spec, "balloons.count", toml::value<int64_t>(12), "scene seed");
  set_scene_key(spec, "dt", toml::value<double>(0.01), "scene seed");
  toml::array wind{1.0, 0.0, 2.0};
  set_scene_key(spec, "air.wind", wind, "scene seed");
  EXPECT_EQ(spec.balloons.count, 12);
  EXPECT_EQ(spec.dt, 0.01);
  EXPECT_EQ(spec.air.wind, Vec3(1.0, 0.0, 2.0));
}

TEST(SceneKeySet, RefusesAsAFileDoesAndLeavesTheSceneAsItWas) {
  SceneSpec spec = resolve_scene("seed");
  const SceneSpec before = spec;
  EXPECT_EQ(error_of(spec, "balloons.count", toml::value<double>(1.5)),
            "scene seed: " + file_reason("[balloons]\ncount = 1.5\n"));
  EXPECT_EQ(error_of(spec, "balloons.count", toml::value<int64_t>(-1)),
            "scene seed: " + file_reason("[balloons]\ncount = -1\n"));
  EXPECT_EQ(error_of(spec, "dt", toml::value<double>(std::numeric_limits<double>::quiet_NaN())),
            "scene seed: " + file_reason("dt = nan\n"));
  EXPECT_EQ(error_of(spec, "balloons.cuont", toml::value<int64_t>(3)),
            "scene seed: " + file_reason("[balloons]\ncuont = 3\n"));
  EXPECT_NE(error_of(spec, "balloons.cuont", toml::value<int64_t>(3)).find("did you mean 'balloons.count'"),
            std::string::npos);
  std::string diff;
  EXPECT_TRUE(scene_equal(spec, before, &diff)) << diff;
}

TEST(SceneKeySet, FindsKeysByTheirFullName) {
  EXPECT_EQ(find_scene_key("dt", "x").full_name(), "dt");
  EXPECT_EQ(find_scene_key("balloons.count", "x").full_name(), "balloons.count");
  EXPECT_THROW(find_scene_key("balloons", "x"), SceneError);
  EXPECT_THROW(find_scene_key("", "x"), SceneError);
}

}  // namespace
}  // namespace lahaut
