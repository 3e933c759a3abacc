// Bad scene input: every case must fail with one line naming the file, the key (and line where
// known) and the reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>

#include "scene_test_support.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

using test::load_text;
using test::one_line_with;
using test::scene_error_of;
using test::scene_fixture;

struct BadText {
  const char* label;
  const char* toml;
  std::initializer_list<std::string> words;  // besides the file name, which every case must hold
};

// Each line: a scene text loaded as "bad.toml", and words its error must contain.
const BadText kBadTexts[] = {
    // Syntax and structure.
    {"syntax", "name = \"x\"\n[house]\nmass 10\n", {"bad.toml:3:", "syntax error"}},
    {"duplicate key", "dt = 0.1\ndt = 0.2\n", {"bad.toml:2:", "syntax error", "dt"}},
    {"unknown key with suggestion",
     "\n[balloons]\ncount = 2\ncuont = 3\n",
     {"bad.toml:4:", "unknown key 'balloons.cuont'", "(did you mean 'balloons.count'?)"}},
    {"unknown key, no close match",
     "[house]\nwobble = 1\n",
     {"bad.toml:2:", "unknown key 'house.wobble'"}},
    {"key in the wrong table",
     "[house]\nradius = 1\n",
     {"bad.toml:2:", "unknown key 'house.radius'", "did you mean 'balloons.radius'"}},
    {"unknown top-level key",
     "gravty = [0, -1, 0]\n",
     {"bad.toml:1:", "unknown key 'gravty'", "did you mean 'gravity'"}},
    {"unknown table",
     "[ballons]\ncount = 1\n",
     {"bad.toml:1:", "unknown table '[ballons]'", "did you mean '[balloons]'"}},
    {"table given as value",
     "house = 3\n",
     {"bad.toml:1:", "'house' must be a table, got integer"}},
    {"first error in file order", "[house]\nzzz = 1\naaa = 2\n", {"bad.toml:2:", "house.zzz"}},
    // Types.
    {"string for a number",
     "[house]\n\nmass = \"heavy\"\n",
     {"bad.toml:3:", "'house.mass' must be a number, got string"}},
    {"float for an integer",
     "[balloons]\ncount = 5.0\n",
     {"bad.toml:2:", "'balloons.count' must be an integer, got float"}},
    {"integer out of range",
     "[balloons]\ncount = 5000000000\n",
     {"bad.toml:2:", "balloons.count", "out of range"}},
    {"bool",
     "[house]\nfixed = 1\n",
     {"bad.toml:2:", "'house.fixed' must be true or false, got integer"}},
    {"string key", "name = 3\n", {"bad.toml:1:", "'name' must be a string, got integer"}},
    {"vector not an array",
     "gravity = -0.4\n",
     {"bad.toml:1:", "'gravity' must be an array of 3 numbers, got float"}},
    {"vector too short",
     "gravity = [0, -0.4]\n",
     {"bad.toml:1:", "'gravity' must be an array of 3 numbers, got 2 elements"}},
    {"vector too long",
     "[air]\nwind = [1, 2, 3, 4]\n",
     {"bad.toml:2:", "'air.wind'", "got 4 elements"}},
    {"vector element",
     "[house]\nsize = [1, \"2\", 3]\n",
     {"bad.toml:2:", "'house.size[1]' must be a number, got string"}},
    {"rod element short",
     "[curtains]\nrods = [[0, 0, 0], [1, 2]]\n",
     {"bad.toml:2:", "'curtains.rods[1]'", "got 2 elements"}},
    {"negative seed", "seed = -1\n", {"bad.toml:1:", "'seed' must be >= 0, got -1"}},
    {"bad seed string", "seed = \"12x\"\n", {"bad.toml:1:", "'seed' must be an integer"}},
    {"extends not a string", "extends = 3\n", {"bad.toml:1:", "'extends' must be a string"}},
    // Palette.
    // [flock] and [exhaust]: the animation layer's keys get the same treatment.
    {"flock unknown key with suggestion", "[flock]\ncohesoin = 0.3\n",
     {"bad.toml:2:", "unknown key 'flock.cohesoin'", "(did you mean 'flock.cohesion'?)"}},
    {"exhaust key in the wrong table", "[flock]\nflame_cone = 0.3\n",
     {"bad.toml:2:", "unknown key 'flock.flame_cone'", "did you mean 'exhaust.flame_cone'"}},
    {"flock bool", "[flock]\nsteer_to_avoid = 0\n",
     {"bad.toml:2:", "'flock.steer_to_avoid' must be true or false, got integer"}},
    {"flock string for a number", "[flock]\ncohesion = \"a lot\"\n",
     {"bad.toml:2:", "'flock.cohesion' must be a number, got string"}},
    {"flock out of range", "[flock]\nseparation_radius = -0.2\n",
     {"bad.toml:2:", "'flock.separation_radius' must be > 0, got -0.2"}},
    {"flock nan", "[flock]\nmax_speed = nan\n",
     {"bad.toml:2:", "'flock.max_speed' must be finite, got nan"}},
    {"exhaust float for an integer", "[exhaust]\nsmoke_per_puff = 2.5\n",
     {"bad.toml:2:", "'exhaust.smoke_per_puff' must be an integer, got float"}},
    {"exhaust colour", "[exhaust]\nsmoke_color = \"#12345\"\n",
     {"bad.toml:2:", "'exhaust.smoke_color'", "#rrggbb"}},
    {"exhaust colour out of range", "[exhaust]\nflame_core = [1.5, 0, 0]\n",
     {"bad.toml:2:", "'exhaust.flame_core[0]' must be in [0, 1], got 1.5"}},
    {"exhaust bell start", "[exhaust]\nbell_start = 1\n",
     {"bad.toml:2:", "'exhaust.bell_start' must be in [0, 1), got 1"}},
    {"exhaust pipe short", "[exhaust]\npipes = [[0.9, 0.4]]\n",
     {"bad.toml:2:", "'exhaust.pipes[0]'", "got 2 elements"}},
    {"palette short hex",
     "[balloons]\npalette = [\"#12345\"]\n",
     {"bad.toml:2:", "'balloons.palette[0]'", "#rrggbb"}},
    {"palette not hex",
     "[balloons]\npalette = [\"#12345g\"]\n",
     {"bad.toml:2:", "'balloons.palette[0]'", "#rrggbb"}},
    {"palette number",
     "[balloons]\npalette = [1, 2]\n",
     {"bad.toml:2:", "'balloons.palette[0]'", "got integer"}},
    {"palette empty",
     "[balloons]\npalette = []\n",
     {"bad.toml:2:", "'balloons.palette'", "at least one colour"}},
    {"palette out of range",
     "[balloons]\npalette = [[0.5, 1.5, 0]]\n",
     {"bad.toml:2:", "'balloons.palette[0]'", "in [0, 1]", "1.5"}},
    {"palette nan",
     "[balloons]\npalette = [[nan, 0, 0]]\n",
     {"bad.toml:2:", "'balloons.palette[0]'", "finite"}},
    // Values: non-finite.
    {"nan", "dt = nan\n", {"bad.toml:1:", "'dt' must be finite, got nan"}},
    {"inf", "[house]\nmass = inf\n", {"bad.toml:2:", "'house.mass' must be finite, got inf"}},
    {"-inf in a vector",
     "[house]\nposition = [0, -inf, 0]\n",
     {"bad.toml:2:", "'house.position[1]' must be finite, got -inf"}},
    {"nan anywhere",
     "[curtains]\ngravity = nan\n",
     {"bad.toml:2:", "'curtains.gravity' must be finite"}},
    // Values: ranges.
    {"negative mass", "[house]\nmass = -3\n", {"bad.toml:2:", "'house.mass' must be > 0, got -3"}},
    {"zero mass", "[house]\nmass = 0\n", {"bad.toml:2:", "'house.mass' must be > 0, got 0"}},
    {"zero dt", "dt = 0\n", {"bad.toml:1:", "'dt' must be in (0, 1], got 0"}},
    {"dt too long", "dt = 2\n", {"bad.toml:1:", "'dt' must be in (0, 1], got 2"}},
    {"substeps zero", "substeps = 0\n", {"bad.toml:1:", "'substeps' must be in [1, 1000], got 0"}},
    {"substeps too many", "substeps = 1001\n", {"bad.toml:1:", "'substeps'", "1001"}},
    {"house size",
     "[house]\nsize = [4, 0, 3]\n",
     {"bad.toml:2:", "'house.size[1]' must be > 0, got 0"}},
    {"negative house drag",
     "[house]\ndrag = -1\n",
     {"bad.toml:2:", "'house.drag' must be >= 0, got -1"}},
    {"negative count",
     "[balloons]\ncount = -1\n",
     {"bad.toml:2:", "'balloons.count' must be >= 0, got -1"}},
    {"capacity below count",
     "[balloons]\ncount = 10\ncapacity = 5\n",
     {"bad.toml:3:", "'balloons.capacity'", "got 5"}},
    {"zero radius", "[balloons]\nradius = 0\n", {"bad.toml:2:", "'balloons.radius' must be > 0"}},
    {"zero scale_min",
     "[balloons]\nscale_min = 0\nscale_max = 1\n",
     {"bad.toml:2:", "'balloons.scale_min' must be > 0"}},
    {"scale_max below min",
     "[balloons]\nscale_min = 1.5\n",
     {"bad.toml:2:", "balloons.scale_max", ">= balloons.scale_min"}},
    {"small_ratio zero",
     "[balloons]\nsmall_ratio = 0\n",
     {"bad.toml:2:", "'balloons.small_ratio' must be in (0, 1]"}},
    {"small_ratio above one",
     "[balloons]\nsmall_ratio = 1.5\n",
     {"bad.toml:2:", "'balloons.small_ratio'"}},
    {"balloon mass", "[balloons]\nmass = -1\n", {"bad.toml:2:", "'balloons.mass' must be > 0"}},
    {"restitution",
     "[balloons]\nrestitution = 1.2\n",
     {"bad.toml:2:", "'balloons.restitution' must be in [0, 1], got 1.2"}},
    {"negative balloon drag",
     "[balloons]\ndrag = -0.1\n",
     {"bad.toml:2:", "'balloons.drag' must be >= 0"}},
    {"negative lifetime",
     "[balloons]\nfree_lifetime = -5\n",
     {"bad.toml:2:", "'balloons.free_lifetime' must be >= 0"}},
    {"string length", "[strings]\nlength = 0\n", {"bad.toml:2:", "'strings.length' must be > 0"}},
    {"string jitter",
     "[strings]\nlength_jitter = -0.5\n",
     {"bad.toml:2:", "'strings.length_jitter' must be >= 0"}},
    {"string length profile",
     "[strings]\nlength_profile = \"cube\"\n",
     {"bad.toml:2:", "'strings.length_profile' must be \"uniform\" or \"ball\", got \"cube\""}},
    {"string particles",
     "[strings]\nparticles = 1\n",
     {"bad.toml:2:", "'strings.particles' must be >= 2, got 1"}},
    {"string stiffness",
     "[strings]\nstiffness = -300\n",
     {"bad.toml:2:", "'strings.stiffness' must be >= 0"}},
    {"string damping",
     "[strings]\ndamping = -8\n",
     {"bad.toml:2:", "'strings.damping' must be >= 0"}},
    {"string particle mass",
     "[strings]\nparticle_mass = 0\n",
     {"bad.toml:2:", "'strings.particle_mass' must be > 0"}},
    {"anchor spread",
     "[strings]\nanchor_spread = -1\n",
     {"bad.toml:2:", "'strings.anchor_spread' must be >= 0"}},
    {"air density", "[air]\ndensity = 0\n", {"bad.toml:2:", "'air.density' must be > 0"}},
    {"scale height",
     "[air]\nscale_height = -10\n",
     {"bad.toml:2:", "'air.scale_height' must be >= 0"}},
    {"curtain rows", "[curtains]\nrows = 1\n", {"bad.toml:2:", "'curtains.rows' must be >= 2"}},
    {"curtain cols", "[curtains]\ncols = 0\n", {"bad.toml:2:", "'curtains.cols' must be >= 2"}},
    {"curtain width", "[curtains]\nwidth = 0\n", {"bad.toml:2:", "'curtains.width' must be > 0"}},
    {"curtain height",
     "[curtains]\nheight = -2\n",
     {"bad.toml:2:", "'curtains.height' must be > 0"}},
    // curtains.sizes: one [w, h] per rod (the default scene has two rods), each in (0, 1000].
    {"curtain sizes, one per rod",
     "[curtains]\nsizes = [[1.0, 1.0]]\n",
     {"bad.toml:2:", "'curtains.sizes' must give one [w, h] per rod (2 in curtains.rods) or be [], got 1"}},
    {"curtain sizes, more than rods",
     "[curtains]\nsizes = [[1.0, 1.0], [1.0, 1.0], [1.0, 1.0]]\n",
     {"bad.toml:2:", "'curtains.sizes' must give one [w, h] per rod", "got 3"}},
    {"curtain sizes, non-positive",
     "[curtains]\nsizes = [[1.0, 1.0], [0.8, 0.0]]\n",
     {"bad.toml:2:", "'curtains.sizes[1]' = [0.8, 0]: width and height must be in (0, 1000]"}},
    {"curtain sizes, negative",
     "[curtains]\nsizes = [[-1.0, 1.0], [0.8, 1.0]]\n",
     {"bad.toml:2:", "'curtains.sizes[0]' = [-1, 1]: width and height must be in (0, 1000]"}},
    {"curtain sizes, absurd",
     "[curtains]\nsizes = [[1.0, 1.0], [1e9, 1.0]]\n",
     {"bad.toml:2:", "'curtains.sizes[1]' = [1e+09, 1]: width and height must be in (0, 1000]"}},
    {"curtain sizes, not finite",
     "[curtains]\nsizes = [[1.0, nan], [1.0, 1.0]]\n",
     {"bad.toml:2:", "'curtains.sizes[0]' = [1, nan]"}},
    {"curtain sizes, three numbers",
     "[curtains]\nsizes = [[1.0, 1.0, 1.0], [1.0, 1.0]]\n",
     {"bad.toml:2:", "'curtains.sizes[0]' must be [w, h], an array of 2 numbers, got 3 elements"}},
    {"curtain sizes, not an array",
     "[curtains]\nsizes = 2.0\n",
     {"bad.toml:2:", "'curtains.sizes' must be an array of [w, h]"}},
    {"curtain sizes, a string inside",
     "[curtains]\nsizes = [[1.0, \"x\"], [1.0, 1.0]]\n",
     {"bad.toml:2:", "'curtains.sizes[0][1]' must be a number"}},
    {"curtain particle mass",
     "[curtains]\nparticle_mass = 0\n",
     {"bad.toml:2:", "'curtains.particle_mass' must be > 0"}},
    {"curtain stiffness",
     "[curtains]\nshear_stiffness = -1\n",
     {"bad.toml:2:", "'curtains.shear_stiffness' must be >= 0"}},
    {"curtain bend",
     "[curtains]\nbend_stiffness = -1\n",
     {"bad.toml:2:", "'curtains.bend_stiffness' must be >= 0"}},
    {"curtain damping",
     "[curtains]\ndamping = -0.3\n",
     {"bad.toml:2:", "'curtains.damping' must be >= 0"}},
    {"curtain substep",
     "[curtains]\nmax_substep = 0\n",
     {"bad.toml:2:", "'curtains.max_substep' must be > 0"}},
    {"curtain count", "[curtains]\ncount = -2\n", {"bad.toml:2:", "'curtains.count' must be >= 0"}},
    {"rods fewer than count",
     "[curtains]\ncount = 3\n",
     {"bad.toml:2:", "'curtains.rods'", "3 curtains", "got 2"}},
    {"rods fewer than count, rods given",
     "[curtains]\nrods = [[0, 0, 0]]\n",
     {"bad.toml:2:", "'curtains.rods'", "got 1"}},
    {"thrust max", "[thrust]\nmax = -1\n", {"bad.toml:2:", "'thrust.max' must be >= 0"}},
    {"thrust per event",
     "[thrust]\nper_event = -0.4\n",
     {"bad.toml:2:", "'thrust.per_event' must be >= 0"}},
    {"ground size", "[ground]\nsize = 0\n", {"bad.toml:2:", "'ground.size' must be > 0"}},
    // Too large for memory.
    {"too many balloons",
     "[balloons]\ncount = 2000000000\n",
     {"bad.toml:2:", "balloons.count = 2000000000", "needs about", "TiB", "more than"}},
    {"too large capacity",
     "[balloons]\ncapacity = 2000000000\n",
     {"bad.toml:2:", "balloons.capacity = 2000000000", "needs about"}},
    {"too many string particles",
     "[strings]\nparticles = 2000000000\n",
     {"bad.toml:2:", "strings.particles = 2000000000", "needs about"}},
    {"too large curtains",
     "[curtains]\nrows = 100000\ncols = 100000\n",
     {"curtains.", "needs about"}},
    // Extends.
    {"extends unknown scene",
     "extends = \"sed\"\n",
     {"bad.toml:1:", "'extends'", "unknown scene 'sed'", "(known: ", "seed", "balloon", "curtain",
      "did you mean 'seed'"}},
    {"extends missing file",
     "extends = \"nowhere.toml\"\n",
     {"bad.toml:1:", "'extends'", "nowhere.toml: cannot open (No such file or directory)"}},
};

void PrintTo(const BadText& c, std::ostream* os) { *os << c.label; }

class SceneBadText : public ::testing::TestWithParam<BadText> {};

TEST_P(SceneBadText, FailsWithFileKeyAndReason) {
  const BadText& c = GetParam();
  const std::string msg = scene_error_of([&] { load_text(c.toml, "bad.toml"); });
  EXPECT_TRUE(one_line_with(msg, {"bad.toml"}));
  EXPECT_TRUE(one_line_with(msg, c.words));
}

std::string case_name(const ::testing::TestParamInfo<BadText>& info) {
  std::string n;
  for (const char* p = info.param.label; *p; ++p)
    n += std::isalnum(static_cast<unsigned char>(*p)) ? *p : '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Cases, SceneBadText, ::testing::ValuesIn(kBadTexts), case_name);

TEST(SceneErrors, SyntaxErrorInAFileGivesLineAndColumn) {
  const std::string msg =
      scene_error_of([] { load_scene_file(scene_fixture("syntax_error.toml")); });
  EXPECT_TRUE(one_line_with(msg, {"syntax_error.toml:5:", "syntax error"}));
}

TEST(SceneErrors, ExtendsCycle) {
  const std::string msg = scene_error_of([] { load_scene_file(scene_fixture("cycle_a.toml")); });
  EXPECT_TRUE(one_line_with(msg, {"cycle_b.toml:1:", "extends cycle", "cycle_a.toml -> ",
                                  "cycle_b.toml -> ", "cycle_a.toml"}));
  const auto first = msg.find("cycle_a.toml -> "), last = msg.rfind("cycle_a.toml");
  EXPECT_LT(first, last);  // the chain closes on the file it started from
}

TEST(SceneErrors, SelfExtension) {
  const std::string msg =
      scene_error_of([] { load_scene_file(scene_fixture("self_extends.toml")); });
  EXPECT_TRUE(
      one_line_with(msg, {"self_extends.toml:1:", "extends cycle", "self_extends.toml -> "}));
}

TEST(SceneErrors, ExtendsMissingFileNamesBothFiles) {
  const std::string msg =
      scene_error_of([] { load_scene_file(scene_fixture("missing_extends.toml")); });
  EXPECT_TRUE(one_line_with(msg, {"missing_extends.toml:1:", "no_such_file.toml",
                                  "cannot open (No such file or directory)"}));
}

TEST(SceneErrors, ABadValueInAnExtendedFileNamesThatFile) {
  const std::string msg = scene_error_of([] { load_scene_file(scene_fixture("bad_child.toml")); });
  EXPECT_TRUE(one_line_with(msg, {"bad_base.toml:5:", "'house.mass' must be > 0, got -3"}));
}

TEST(SceneErrors, AnErrorInAnExtendedFileNamesThatFile) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("lahaut_scene_errors_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "base.toml") << "[balloons]\ncuont = 3\n";
  std::ofstream(dir / "child.toml") << "extends = \"base.toml\"\n";
  const std::string msg = scene_error_of([&] { load_scene_file(dir / "child.toml"); });
  EXPECT_TRUE(
      one_line_with(msg, {"base.toml:2:", "balloons.cuont", "did you mean 'balloons.count'"}));
  EXPECT_EQ(msg.find("child.toml"), std::string::npos) << msg;
  std::filesystem::remove_all(dir);
}

TEST(SceneErrors, MissingFile) {
  const std::string path = scene_fixture("does_not_exist.toml").string();
  EXPECT_TRUE(one_line_with(scene_error_of([&] { load_scene_file(path); }),
                            {path + ": cannot open (No such file or directory)"}));
  EXPECT_TRUE(one_line_with(scene_error_of([&] { resolve_scene(path); }),
                            {path + ": cannot open (No such file or directory)"}));
}

TEST(SceneErrors, DirectoryIsNotAScene) {
  const std::string path = scene_fixture("").string();
  EXPECT_TRUE(one_line_with(scene_error_of([&] { resolve_scene(path); }),
                            {"cannot open (Is a directory)"}));
}

TEST(SceneErrors, UnknownSceneName) {
  EXPECT_TRUE(one_line_with(scene_error_of([] { resolve_scene("nosuchscene"); }),
                            {"unknown scene 'nosuchscene'", "(known: ", "seed", "balloon",
                             "curtain", "; or a .toml file)"}));
  EXPECT_TRUE(
      one_line_with(scene_error_of([] { resolve_scene("ballon"); }), {"did you mean 'balloon'?"}));
}

TEST(SceneErrors, ValidateNamesWhere) {
  SceneSpec s = seed_scene();
  s.house.mass = -3;
  EXPECT_TRUE(one_line_with(scene_error_of([&] { validate_scene(s, "seed.toml"); }),
                            {"seed.toml: 'house.mass' must be > 0, got -3"}));
  s = seed_scene();
  s.balloons.count = 2000000000;
  EXPECT_TRUE(
      one_line_with(scene_error_of([&] { validate_scene(s, "scene huge"); }),
                    {"scene huge: balloons.count = 2000000000 needs about", "more than the"}));
}

TEST(SceneErrors, AValueFromARegisteredBaseIsBlamedOnTheTopFile) {
  // curtains.rods comes from the registered seed (no file): the message names the file at hand.
  const std::string msg =
      scene_error_of([] { load_text("extends = \"seed\"\n[curtains]\ncount = 4\n", "top.toml"); });
  EXPECT_TRUE(one_line_with(msg, {"top.toml", "'curtains.rods'", "4 curtains"}));
}

}  // namespace
}  // namespace lahaut
