// `lahaut export` on bad input: exit 2, one line on stderr naming the option or file and why, and
// no file (output or temporary) left behind (tests/app/bad_input_runner.hpp); each case is a row of
// docs/robustness.md's "Bad input" table.
#include <gtest/gtest.h>

#include "app/bad_input_runner.hpp"

namespace {

using lahaut::test::BadCase;
using lahaut::test::BadInput;

const std::string kExport = "export --scene seed --seconds 0.2 ";

const std::vector<BadCase> kCases = {
    {"export_unknown_extension", kExport + "--out {tmp}/flight.obj", {"--out", "flight.obj", "unknown extension '.obj'", ".glb or .gltf"}},
    {"export_no_extension", kExport + "--out {tmp}/flight", {"--out", "flight: no extension", ".glb or .gltf"}},
    {"export_unwritable", kExport + "--out {tmp}/missing/dir/flight.glb", {"flight.glb", "cannot write"}},
    {"export_directory", kExport + "--out {tmp}/d.glb", {"d.glb", "cannot write", "directory"}, "", "mkdir {tmp}/d.glb"},
    {"export_zero_frames", "export --scene seed --frames 0 --out {tmp}/f.glb", {"--frames", "0 is out of range"}},
    {"export_zero_seconds", "export --scene seed --seconds 0 --out {tmp}/f.glb", {"--seconds", "out of range"}},
    {"export_frames_and_seconds", "export --scene seed --frames 3 --seconds 1 --out {tmp}/f.glb", {"--frames", "--seconds"}},
    {"export_fps_zero", kExport + "--fps 0 --out {tmp}/f.glb", {"--fps", "out of range"}},
    {"export_fps_absurd", kExport + "--fps 1e9 --out {tmp}/f.glb", {"--fps", "out of range"}},
    {"export_scale_nan", kExport + "--scale nan --out {tmp}/f.glb", {"--scale", "not finite"}},
    {"export_scale_absurd", kExport + "--scale 1e12 --out {tmp}/f.glb", {"--scale", "out of range"}},
    {"export_strings_word", kExport + "--strings some --out {tmp}/f.glb", {"--strings", "'some'", "all, none"}},
    {"export_absurd_size", "export --scene up --frames 10000000 --out {tmp}/f.glb", {"export of scene up", "more than the 2.0 GiB", "--max-balloons"}},
    {"export_missing_mesh", kExport + "--house-mesh {data}/bad/missing.obj --out {tmp}/f.glb", {"missing.obj", "not found"}},
    {"export_bad_bird_pair",
     kExport + "--bird-meshes {data}/bad/bird_3_vertices.obj,{data}/bad/bird_4_vertices.obj --out {tmp}/f.glb",
     {"bird meshes", "differ"}},
};

TEST_P(BadInput, Export) { expect_refused(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(kCases), lahaut::test::bad_case_name);

// Every case has its row in docs/robustness.md's "Bad input" table.
TEST(BadInputRows, EveryExportCaseIsInTheDocs) { lahaut::test::expect_rows_in_docs(kCases, "Cases/BadInput.Export"); }

}  // namespace
