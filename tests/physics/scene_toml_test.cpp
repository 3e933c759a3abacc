// Loading scenes: registered names, the shipped asset files, extends chains, overrides, the
// TOML round trip and scene_equal.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "scene_keys.hpp"
#include "scene_test_support.hpp"
#include "scenes/scene_registry.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

using test::load_text;
using test::scene_asset;
using test::scene_fixture;

::testing::AssertionResult same_scene(const SceneSpec& a, const SceneSpec& b) {
  std::string diff;
  if (scene_equal(a, b, &diff)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "scenes differ at '" << diff << "'";
}

TEST(SceneRegistry, EveryNamedSceneValidates) {
  ASSERT_FALSE(scene_registry().empty());
  for (const auto& e : scene_registry()) {
    SCOPED_TRACE(e.name);
    const SceneSpec s = e.build();
    EXPECT_EQ(s.name, e.name);
    EXPECT_NO_THROW(validate_scene(s, "scene " + e.name));
  }
}

TEST(SceneRegistry, ResolveByNameGivesTheBuilder) {
  for (const auto& e : scene_registry()) {
    SCOPED_TRACE(e.name);
    EXPECT_TRUE(same_scene(resolve_scene(e.name), e.build()));
  }
}

TEST(SceneRoundTrip, EveryNamedSceneSurvivesTomlAndBack) {
  for (const auto& e : scene_registry()) {
    SCOPED_TRACE(e.name);
    const SceneSpec s = e.build();
    const std::string text = scene_to_toml(s);
    SceneSpec back;
    ASSERT_NO_THROW(back = load_scene_string(text, e.name + ".toml", {})) << text;
    EXPECT_TRUE(same_scene(back, s)) << text;
    EXPECT_EQ(scene_to_toml(back), text);  // and the writer is deterministic
  }
}

TEST(SceneRoundTrip, AwkwardValuesSurviveExactly) {
  SceneSpec s;
  s.name = "quotes \" and \\ backslash\ttab";
  s.description = "two\nlines, a control \x01 char and UTF-8: Là-Haut ✓";
  s.seed = 18446744073709551615ull;  // above TOML's int64: written as a string
  s.dt = 0.1 + 0.2;                  // not 0.3
  s.gravity = {1e-300, -9.80665, 123456789.125};
  s.house.size = {1.0 / 3.0, 2.0 / 3.0, 1e22};
  s.house.fixed = true;
  s.balloons.palette = {{0.0, 1.0, 1.0 / 255.0}};
  s.curtains.count = 3;
  s.curtains.rods = {{0, 0, 0}, {1, 2, 3}, {-0.5, 1e-9, 7}};
  s.curtains.sizes = {{1.0 / 3.0, 2.0}, {1e-9, 1000.0}, {0.1 + 0.2, 7.0}};
  s.balloons.capacity = 1000;
  // Single-precision keys: written as the float's shortest text, read back to the same float.
  s.flock.cohesion = 0.1f + 0.2f;
  s.flock.centre = {1.0f / 3.0f, 1e-30f, 3.4e38f};
  s.flock.steer_to_avoid = false;
  s.exhaust.smoke_color = {1.0f / 255.0f, 0.5f, 1.0f / 3.0f};
  s.exhaust.max_particles = 7;
  s.exhaust_pipes.at = {{0.1, 0.2, -0.3}};
  ASSERT_NO_THROW(validate_scene(s, "awkward"));
  const std::string text = scene_to_toml(s);
  SceneSpec back;
  ASSERT_NO_THROW(back = load_scene_string(text, "awkward.toml", {})) << text;
  EXPECT_TRUE(same_scene(back, s)) << text;
}

TEST(SceneMeshes, KeysRoundTripAndRelativePathsResolveFromTheFilesDirectory) {
  SceneSpec s;
  s.meshes.house = "/abs/my house.glb";
  s.meshes.bird_up = "/abs/up.obj";
  s.meshes.bird_down = "/abs/down.obj";
  const std::string text = scene_to_toml(s);
  EXPECT_NE(text.find("[meshes]"), std::string::npos) << text;
  SceneSpec back;
  ASSERT_NO_THROW(back = load_scene_string(text, "meshes.toml", "/elsewhere")) << text;
  EXPECT_TRUE(same_scene(back, s)) << text;
  EXPECT_EQ(back.meshes.balloon, "");  // empty: the generated mesh

  const SceneSpec rel = load_scene_string("[meshes]\nhouse = \"../m/house.obj\"\nballoon = \"b.gltf\"\n",
                                          "rel.toml", "/scenes/sub");
  EXPECT_EQ(rel.meshes.house, "/scenes/m/house.obj");
  EXPECT_EQ(rel.meshes.balloon, "/scenes/sub/b.gltf");
  EXPECT_NE(test::scene_error_of([] { load_text("[meshes]\nhouse = 3\n"); }).find("'meshes.house' must be a string"),
            std::string::npos);
}

TEST(SceneRoundTrip, WriterGivesEveryKey) {
  const std::string text = scene_to_toml(SceneSpec{});
  for (const auto& k : scene_keys::table())
    EXPECT_NE(text.find("\n" + std::string(k.name) + " = "), std::string::npos) << k.full_name();
  for (auto t : scene_keys::table_names())
    EXPECT_NE(text.find("\n[" + std::string(t) + "]\n"), std::string::npos) << t;
}

// Every registered scene ships as assets/scenes/NAME.toml, and the file is exactly the builder.
TEST(SceneAssets, EachRegisteredSceneShipsAsItsFile) {
  for (const SceneEntry& entry : scene_registry()) {
    SCOPED_TRACE(entry.name);
    const SceneEntry* e = &entry;
    const auto file = scene_asset(entry.name + ".toml");
    ASSERT_TRUE(std::filesystem::exists(file));
    EXPECT_TRUE(same_scene(load_scene_file(file), e->build()));
    EXPECT_TRUE(same_scene(resolve_scene(file.string()), e->build()));
  }
}

TEST(SceneAssets, SeedFileStatesEveryKey) {
  std::ifstream in(scene_asset("seed.toml"));
  ASSERT_TRUE(in);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& k : scene_keys::table())
    EXPECT_NE(text.find("\n" + std::string(k.name) + " = "), std::string::npos) << k.full_name();
}

TEST(SceneDefaults, EmptyFileIsTheSeedNumbers) {
  const SceneSpec s = load_text("");
  SceneSpec seed = seed_scene();
  seed.name = SceneSpec{}.name;
  seed.description = SceneSpec{}.description;
  EXPECT_TRUE(same_scene(s, seed));
  EXPECT_EQ(s.name, "custom");
}

TEST(SceneExtends, ByNameThenOverridesNestedKeys) {
  const SceneSpec s = load_scene_file(scene_fixture("extends_name.toml"));
  SceneSpec want = balloon_scene();
  want.name = "three_balloons";
  want.balloons.count = 3;
  want.house.chimney = {0.0, 3.0, 0.0};
  EXPECT_TRUE(same_scene(s, want));
}

TEST(SceneExtends, OverridingOneKeyOfATableKeepsTheOthers) {
  const SceneSpec s =
      load_text("extends = \"seed\"\n[house]\nmass = 12\n[strings]\nparticles = 4\n");
  SceneSpec want = seed_scene();
  want.house.mass = 12.0;  // an integer where a float is due reads as that float
  want.strings.particles = 4;
  EXPECT_TRUE(same_scene(s, want));
}

TEST(SceneExtends, DottedKeysAndInlineTablesWorkToo) {
  const SceneSpec s =
      load_text("extends = \"seed\"\nhouse.mass = 11.5\nair = { wind = [1, 0, 0] }\n");
  SceneSpec want = seed_scene();
  want.house.mass = 11.5;
  want.air.wind = {1.0, 0.0, 0.0};
  EXPECT_TRUE(same_scene(s, want));
}

TEST(SceneExtends, ChainedRelativeFilesResolveFromEachFilesDirectory) {
  // chain_top -> sub/chain_mid -> ../chain_base -> ../../../assets/scenes/curtain.toml -> seed.toml
  const SceneSpec s = resolve_scene(scene_fixture("chain_top.toml").string());
  SceneSpec want = curtain_scene();
  want.name = "chain_top";
  want.curtains.rows = 10;  // chain_top overrides chain_base's 8
  want.curtains.cols = 6;
  want.air.wind = {0.0, 0.0, 3.0};
  EXPECT_TRUE(same_scene(s, want));
}

TEST(SceneExtends, RelativeToTheBaseDirOfAString) {
  const SceneSpec s =
      load_scene_string("extends = \"balloon.toml\"\n[balloons]\ncount = 2\n", "inline.toml",
                        std::filesystem::path(LAHAUT_ASSET_DIR) / "scenes");
  SceneSpec want = balloon_scene();
  want.balloons.count = 2;
  EXPECT_TRUE(same_scene(s, want));
}

TEST(SceneExtends, OnlyTheMergedSceneIsValidated) {
  // fixing_base alone has capacity 4 < count 10; its child sets capacity back to 0.
  const SceneSpec s = load_scene_file(scene_fixture("fixing_child.toml"));
  EXPECT_EQ(s.balloons.count, 10);
  EXPECT_EQ(s.balloons.capacity, 0);
}

TEST(SceneValues, HexAndArrayColoursMix) {
  const SceneSpec s = load_scene_file(scene_fixture("hex_palette.toml"));
  ASSERT_EQ(s.balloons.palette.size(), 3u);
  EXPECT_EQ(s.balloons.palette[0], Vec3(1.0, 0.0, 0.0));
  EXPECT_EQ(s.balloons.palette[1], Vec3(0.0, 0.5, 1.0));
  EXPECT_EQ(s.balloons.palette[2], Vec3(0.0, 1.0, 128.0 / 255.0));
}

TEST(SceneValues, ArraysReplaceTheirBase) {
  const SceneSpec s = load_text("extends = \"seed\"\n[curtains]\ncount = 1\nrods = [[0, 1, 2]]\n");
  ASSERT_EQ(s.curtains.rods.size(), 1u);
  EXPECT_EQ(s.curtains.rods[0], Vec3(0.0, 1.0, 2.0));
}

TEST(SceneValues, CurtainSizesReadOnePerRod) {
  const SceneSpec s = load_text("extends = \"seed\"\n[curtains]\nsizes = [[0.5, 1], [2, 1.5]]\n");
  ASSERT_EQ(s.curtains.sizes.size(), 2u);
  EXPECT_EQ(s.curtains.size_of(0), Vec2(0.5, 1.0));
  EXPECT_EQ(s.curtains.size_of(1), Vec2(2.0, 1.5));
  const SceneSpec plain = load_text("extends = \"seed\"\n");
  EXPECT_TRUE(plain.curtains.sizes.empty());  // []: every curtain width x height
  EXPECT_EQ(plain.curtains.size_of(1), Vec2(plain.curtains.width, plain.curtains.height));
}

TEST(SceneValues, LargeSeedAsIntegerOrString) {
  EXPECT_EQ(load_text("seed = 9223372036854775807").seed, 9223372036854775807ull);
  EXPECT_EQ(load_text("seed = \"18446744073709551615\"").seed, 18446744073709551615ull);
}

TEST(SceneEqual, NamesTheFirstDifferingKey) {
  SceneSpec a = seed_scene(), b = seed_scene();
  std::string diff;
  EXPECT_TRUE(scene_equal(a, b, &diff));
  b.strings.sleep_age = 2.5;
  EXPECT_FALSE(scene_equal(a, b, &diff));
  EXPECT_EQ(diff, "strings.sleep_age");
  b = a;
  b.balloons.palette.back().z = 0.73;
  EXPECT_FALSE(scene_equal(a, b, &diff));
  EXPECT_EQ(diff, "balloons.palette");
  a.dt = b.dt = std::nan("");
  b.balloons.palette = a.balloons.palette;
  EXPECT_TRUE(scene_equal(a, b));  // NaN equals NaN: a spec always equals itself
}

TEST(SceneMemory, NamedScenesAreFarBelowTheLimit) {
  // Both backends at once (the sandbox's split view), except Pixar's stress test: 125,000
  // balloons are the custom solver's measure (Bullet's world would take some 3.5 GB of it).
  for (const auto& e : scene_registry())
    EXPECT_LT(estimate_scene_bytes(e.build(), e.name == "stress" ? "custom" : "both"), scene_memory_limit_bytes() / 4)
        << e.name;
  EXPECT_GT(scene_memory_limit_bytes(), 0.0);
  EXPECT_LE(scene_memory_limit_bytes(), 16.0 * 1024 * 1024 * 1024);
  SceneSpec big = seed_scene();
  big.balloons.count = 20622;  // the film's lift-off canopy
  EXPECT_GT(estimate_scene_bytes(big), 20622.0 * 10 * 48);
  EXPECT_NO_THROW(validate_scene(big, "scene liftoff"));
}

}  // namespace
}  // namespace lahaut
