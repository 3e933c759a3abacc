// A canopy shape the scene cannot use (docs/robustness.md's canopy rows): an open mesh, a
// non-manifold one, one that encloses no volume, one too small for the scene's balloons, one that
// is not there, and a size_by_height out of its range. Each: `lahaut step` exits 2 with one line
// on stderr naming the key (canopy.shape: the file and the reason), and leaves nothing behind
// (nothing is built: the export writes no file either).
#include <gtest/gtest.h>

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
};

// Named in docs/robustness.md as Cases/BadInput.Canopy/LABEL.
TEST_P(BadInput, Canopy) { expect_refused(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(kCases), lahaut::test::bad_case_name);

TEST(CanopyBadInput, EveryCaseHasItsRowInTheDocs) {
  lahaut::test::expect_rows_in_docs(kCases, "Cases/BadInput.Canopy");
}

}  // namespace
