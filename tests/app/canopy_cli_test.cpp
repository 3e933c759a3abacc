// A canopy shape the scene cannot use (docs/robustness.md's canopy rows): an open mesh, a
// non-manifold one, one that encloses no volume, one too small for the scene's balloons, one that
// is not there, and a size_by_height out of its range. Each: `lahaut step` exits 2 with one line
// on stderr naming the key (canopy.shape: the file and the reason), and leaves nothing behind
// (nothing is built: the export writes no file either). And the built-in shapes
// (canopy_builtin_shapes.hpp): `lahaut canopy-shape NAME --out FILE.obj` writes exactly the
// committed assets/meshes/canopy/NAME.obj, a scene names one without a file, and a bad name,
// extension or path is refused the same way.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/bad_input_runner.hpp"

namespace {

using lahaut::test::BadCase;
using lahaut::test::BadInput;

const std::vector<BadCase> kCases = {
    {"canopy_open_mesh", "step --scene {data}/canopy/open.toml --seconds 0.1",
     {"canopy.shape", "open.obj", "the mesh is open", "closed surface"}},
    {"canopy_non_manifold_mesh", "step --scene {data}/canopy/fin.toml --seconds 0.1",
     {"canopy.shape", "fin.obj", "not manifold", "an edge of 3 triangles"}},
    {"canopy_no_volume", "step --scene {data}/canopy/flat.toml --seconds 0.1",
     {"canopy.shape", "flat.obj", "the shape has no volume"}},
    {"canopy_too_small", "step --scene {data}/canopy/small.toml --seconds 0.1",
     {"canopy.shape ellipsoid.obj holds about ", " balloons, the scene has 400"}},
    {"canopy_missing_file", "step --scene {data}/canopy/missing.toml --seconds 0.1",
     {"canopy.shape no_such_cloud.obj: no such file"}},
    {"canopy_size_by_height_out_of_range", "step --scene {data}/canopy/by_height.toml --seconds 0.1",
     {"by_height.toml:4", "canopy.size_by_height", "must be in [0, 4], got -0.5"}},
    {"canopy_too_small_export", "export --scene {data}/canopy/small.toml --seconds 0.1 --out {tmp}/out.glb",
     {"holds about ", " balloons, the scene has 400"}},
    {"canopy_unknown_builtin", "step --scene {data}/canopy/unknown_builtin.toml --seconds 0.1",
     {"canopy.shape blob: no such file", "nor a built-in shape (box, cloud, ellipsoid, heart)"}},
    {"canopy_shape_unknown_name", "canopy-shape blob --out {tmp}/blob.obj",
     {"canopy-shape blob: not a built-in shape (box, cloud, ellipsoid, heart)"}},
    {"canopy_shape_not_obj", "canopy-shape cloud --out {tmp}/cloud.stl", {"--out", "cloud.stl", "ends in .obj"}},
    {"canopy_shape_unwritable", "canopy-shape cloud --out {tmp}/no_such_dir/cloud.obj",
     {"no_such_dir/cloud.obj: cannot write"}},
};

// Named in docs/robustness.md as Cases/BadInput.Canopy/LABEL.
TEST_P(BadInput, Canopy) { expect_refused(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(kCases), lahaut::test::bad_case_name);

TEST(CanopyBadInput, EveryCaseHasItsRowInTheDocs) {
  lahaut::test::expect_rows_in_docs(kCases, "Cases/BadInput.Canopy");
}

std::string run(const std::string& args) {
  const std::string cmd = std::string(LAHAUT_EXE) + " " + args + " >/dev/null 2>&1 </dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? std::to_string(WEXITSTATUS(status)) : "a signal";
}

// The shipped OBJs are the command's output, byte for byte: an artist's starting point and the
// shape a scene names without a file are one mesh.
TEST(CanopyBuiltinShapes, TheShippedObjsAreTheCommandsOutput) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("lahaut_canopy_shape_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path shipped = fs::path(LAHAUT_TEST_DATA) / ".." / ".." / "assets" / "meshes" / "canopy";
  int shipped_count = 0;
  for (const auto& e : fs::directory_iterator(shipped)) shipped_count += e.path().extension() == ".obj";
  EXPECT_EQ(shipped_count, 4) << "every shipped shape is a built-in one";
  for (const std::string name : {"box", "cloud", "ellipsoid", "heart"}) {
    SCOPED_TRACE(name);
    const fs::path out = dir / (name + ".obj");
    ASSERT_EQ(run("canopy-shape " + name + " --out " + out.string()), "0");
    const std::string written = lahaut::test::read_text(out);
    EXPECT_GT(written.size(), 200u);
    EXPECT_TRUE(written == lahaut::test::read_text(shipped / (name + ".obj")))
        << name << ".obj differs from `lahaut canopy-shape " << name << "`";
  }
  fs::remove_all(dir);
}

// A scene names a built-in shape without a file and flies it (the physics builds the mesh).
TEST(CanopyBuiltinShapes, ASceneNamesOneWithoutAFile) {
  EXPECT_EQ(run("step --scene " + std::string(LAHAUT_TEST_DATA) + "/canopy/builtin_heart.toml --seconds 0.5"), "0");
}

}  // namespace
