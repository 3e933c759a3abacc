// The key table against SceneSpec: each key reaches its own member, and the table has as many
// keys as SceneSpec has fields, so a field added to scene_spec.hpp without a key fails here
// (it would otherwise be silently missing from files, the writer and scene_equal).
#include "scene_keys.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <set>
#include <type_traits>

#include "scene_toml.hpp"

namespace lahaut {
namespace {

using scene_keys::table;

// Change one value so that it differs from before.
struct Perturb {
  void operator()(double& v) const { v += 1.0; }
  void operator()(float& v) const { v += 1.0f; }
  void operator()(glm::vec3& v) const { v += glm::vec3(1.0f); }
  void operator()(int& v) const { v += 1; }
  void operator()(uint64_t& v) const { v += 1; }
  void operator()(bool& v) const { v = !v; }
  void operator()(std::string& v) const { v += "x"; }
  void operator()(Vec3& v) const { v += Vec3(1.0); }
  void operator()(std::vector<Vec3>& v) const { v.push_back(Vec3(0.5)); }
  void operator()(std::vector<Vec2>& v) const { v.push_back(Vec2(0.5)); }
};

TEST(SceneKeys, EachKeyReachesItsOwnMember) {
  const SceneSpec base;
  for (const auto& k : table()) {
    SCOPED_TRACE(k.full_name());
    SceneSpec changed = base;
    k.visit(changed, Perturb{});
    for (const auto& other : table()) {
      const bool same =
          other.visit_pair(base, changed, [](const auto& a, const auto& b) { return a == b; });
      EXPECT_EQ(same, &other != &k)
          << "changing '" << k.full_name() << "' changed '" << other.full_name() << "'";
    }
  }
}

TEST(SceneKeys, NamesAreUniqueAndTablesContiguous) {
  std::set<std::string> names;
  for (const auto& k : table()) EXPECT_TRUE(names.insert(k.full_name()).second) << k.full_name();
  std::set<std::string_view> tables(scene_keys::table_names().begin(),
                                    scene_keys::table_names().end());
  EXPECT_EQ(tables.size(), scene_keys::table_names().size())
      << "a table's keys are split in two runs";
}

TEST(SceneKeys, AsManyKeysAsSceneSpecHasFields) {
  std::map<std::string_view, int> count;
  for (const auto& k : table()) ++count[k.table];
  // Field counts of scene_spec.hpp, with the struct sizes they give on this ABI (g++, x86-64).
  // When a field is added there, add its key to physics/scene_keys.cpp, then update both here.
  constexpr size_t d = sizeof(double), v = sizeof(Vec3), vec = sizeof(std::vector<Vec3>),
                   str = sizeof(std::string);
  EXPECT_EQ(count[""], 7);  // name description units gravity dt substeps seed
  EXPECT_EQ(sizeof(SceneSpec) - sizeof(GroundSpec) - sizeof(HouseSpec) - sizeof(BalloonSpec) -
                sizeof(StringSpec) - sizeof(AirSpec) - sizeof(CurtainSpec) - sizeof(ThrustSpec) -
                sizeof(BirdsSpec) - sizeof(FlockSpec) - sizeof(ExhaustSpec) - sizeof(PipeLayout) -
                sizeof(MeshSpec) - sizeof(CanopySpec),
            3 * str + v + d + 8 /* int substeps, padded */ + sizeof(uint64_t) +
                4 /* BirdsSpec's padding at the end */);
  EXPECT_EQ(count["house"], 10);
  EXPECT_EQ(sizeof(HouseSpec), 2 * d + 3 * v + 8 /* 2 bools, padded */ + vec + 2 * str);
  EXPECT_EQ(count["balloons"], 16);
  EXPECT_EQ(sizeof(BalloonSpec), 2 * sizeof(int) + 13 * d + vec);
  EXPECT_EQ(count["strings"], 14);
  EXPECT_EQ(sizeof(StringSpec), 11 * d + 2 * str + 8 /* int particles, padded */);
  EXPECT_EQ(count["air"], 6);
  EXPECT_EQ(sizeof(AirSpec), 5 * d + v);
  EXPECT_EQ(count["curtains"], 16);
  EXPECT_EQ(sizeof(CurtainSpec), 16 /* 3 ints, padded */ + 10 * d + vec + 8 /* bool, padded */ +
                                     sizeof(std::vector<Vec2>));
  EXPECT_EQ(count["thrust"], 2);
  EXPECT_EQ(sizeof(ThrustSpec), 2 * d);
  EXPECT_EQ(count["ground"], 3);
  EXPECT_EQ(sizeof(GroundSpec), 3 * d);
  EXPECT_EQ(count["birds"], 1);
  EXPECT_EQ(sizeof(BirdsSpec), sizeof(int));
  EXPECT_EQ(count["meshes"], 4);
  EXPECT_EQ(sizeof(MeshSpec), 4 * str);
  EXPECT_EQ(count["canopy"], 5);  // shape size offset hold size_by_height; triangles is no key (the app loads it)
  EXPECT_EQ(sizeof(CanopySpec), str + 3 * d + v + vec);
  // FlockSpec: 34 float keys, 2 boolean keys (scale_with_count, steer_to_avoid) and the centre;
  // count (birds.count), threads and seed are no keys (anim_spec_for_scene sets them).
  constexpr size_t f = sizeof(float), fv = sizeof(glm::vec3), i = sizeof(int);
  EXPECT_EQ(count["flock"], 37);
  EXPECT_EQ(sizeof(FlockSpec), 34 * f + fv + 2 * 4 /* bools, padded */ + 2 * i /* count threads */ +
                                   4 /* padding */ + sizeof(uint64_t));
  // ExhaustSpec: 26 float keys, 2 integer keys, 3 colours; pipes and seed are no keys. The
  // [exhaust] table adds the pipes' layout (PipeLayout: pipes, pipe_radius, pipe_length).
  EXPECT_EQ(count["exhaust"], 26 + 2 + 3 + 3);
  EXPECT_EQ(sizeof(ExhaustSpec), sizeof(std::vector<PipeSpec>) + 26 * f + 2 * i + 3 * fv +
                                     4 /* padding */ + sizeof(uint64_t));
  EXPECT_EQ(sizeof(PipeLayout), vec + 2 * d);
  EXPECT_EQ(count.size(), 13u);
}

TEST(SceneKeys, RangesDescribeThemselves) {
  EXPECT_EQ(scene_keys::kPositive.describe(), "> 0");
  EXPECT_EQ(scene_keys::kNonNegative.describe(), ">= 0");
  EXPECT_EQ(scene_keys::kUnit.describe(), "in [0, 1]");
  EXPECT_EQ(scene_keys::kUnitOpenLow.describe(), "in (0, 1]");
  EXPECT_EQ(scene_keys::at_least(2).describe(), ">= 2");
  EXPECT_TRUE(scene_keys::kUnitOpenLow.contains(1.0));
  EXPECT_FALSE(scene_keys::kUnitOpenLow.contains(0.0));
}

TEST(SceneKeys, DoublesAreWrittenShortestAndExact) {
  EXPECT_EQ(scene_keys::format_double(0.1), "0.1");
  EXPECT_EQ(scene_keys::format_double(-3), "-3");
  EXPECT_EQ(scene_keys::format_double(std::numeric_limits<double>::infinity()), "inf");
  for (double x : {1.0 / 3.0, 1e-300, 6.02214076e23, 0.1 + 0.2})
    EXPECT_EQ(std::stod(scene_keys::format_double(x)), x);
}

}  // namespace
}  // namespace lahaut
