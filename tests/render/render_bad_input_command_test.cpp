// Bad input to `lahaut render` (run under xvfb-run by ctest): out-of-range options, meshes and
// textures that are missing, empty, truncated, not a mesh or not an image, a bird pair whose
// vertex counts differ, and an .mp4 whose encoder fails midway. Each is a row of
// docs/robustness.md's "Bad input" table: exit 2, one line on stderr naming the file or option
// and the reason, and no output file (tests/app/bad_input_runner.hpp).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/bad_input_runner.hpp"
#include "asset_io/asset_paths.hpp"
#include "asset_io/mesh_data.hpp"
#include "render/render_error.hpp"
#include "skip_or_fail.hpp"

namespace fs = std::filesystem;

namespace {

using lahaut::test::BadCase;
using lahaut::test::BadInput;

// A small, quick render of the one-balloon scene: every case below fails before its frame.
const std::string kRender = "render --scene balloon --seconds 0 --width 64 --height 64 ";
const std::string kOut = "--out {tmp}/out.png ";

const std::vector<BadCase> kCases = {
    // Options.
    {"render_width_too_small", kRender + kOut + "--width 10", {"--width", "10 is out of range", "[16, 8192]"}},
    {"render_height_too_large", kRender + kOut + "--height 9000", {"--height", "9000 is out of range"}},
    {"render_fps_zero", kRender + kOut + "--fps 0", {"--fps", "0 is out of range"}},
    {"render_fps_nan", kRender + kOut + "--fps nan", {"--fps", "nan is not finite"}},
    {"render_frames_zero", kRender + kOut + "--frames 0", {"--frames", "0 is out of range"}},
    {"render_samples_out_of_range", kRender + kOut + "--samples 17", {"--samples", "17 is out of range"}},
    {"render_seconds_negative", kRender + kOut + "--seconds -1", {"--seconds", "-1 is out of range"}},
    {"render_camera_unknown", kRender + kOut + "--camera nope", {"--camera: unknown camera 'nope'", "follow"}},
    {"render_motor_nan", kRender + kOut + "--motor 1,nan,0", {"--motor", "nan is not finite"}},
    {"render_hide_unknown", kRender + kOut + "--hide house,sea", {"--hide", "sea not in {house,ground,sky}"}},
    {"render_out_bad_extension", kRender + "--out {tmp}/out.txt", {"--out {tmp}/out.txt", "expected FILE.png"}},
    {"render_out_directory_missing",
     kRender + "--out {tmp}/no/such/out.png",
     {"cannot write {tmp}/no/such/out.png: no directory"}},
    {"render_mp4_odd_size",
     "render --scene balloon --seconds 0 --width 65 --height 64 --out {tmp}/out.mp4",
     {"out.mp4", "even width and height", "65x64"}},
    // PNG sequences: the frames go into a hidden folder, moved into place only once all are
    // written, so a failure leaves no half sequence. A directory in the way of the second frame
    // (the old code wrote the first frame, then failed), a write that fails (the file size
    // limit), and a target that is a file.
    {"render_sequence_frame_in_the_way",
     "render --scene balloon --seconds 0.3 --fps 10 --width 64 --height 64 --out {tmp}/seq/",
     {"cannot write {tmp}/seq/frame_00001.png: it is a directory; no frames written"},
     "",
     "mkdir -p {tmp}/seq/frame_00001.png"},
    {"render_sequence_write_fails",
     "render --scene balloon --seconds 0.3 --fps 10 --width 64 --height 64 --out {tmp}/seq/",
     {"cannot write frame 0 into {tmp}/seq (disk full or not writable); no frames written"},
     "trap '' XFSZ; ulimit -f 2; "},
    {"render_sequence_into_a_file",
     "render --scene balloon --seconds 0.3 --fps 10 --width 64 --height 64 --out {tmp}/taken/",
     {"cannot write frames into {tmp}/taken: not a writable directory"},
     "",
     "touch {tmp}/taken"},
    // Meshes.
    {"mesh_missing", kRender + kOut + "--house-mesh {data}/bad/missing.obj", {"missing.obj: file not found"}},
    {"mesh_empty", kRender + kOut + "--house-mesh {data}/bad/empty.obj", {"empty.obj: OBJ-file is too small"}},
    {"mesh_truncated",
     kRender + kOut + "--balloon-mesh {data}/bad/truncated.stl",
     {"cannot load mesh {data}/bad/truncated.stl:", "STL"}},
    {"mesh_not_a_mesh",
     kRender + kOut + "--house-mesh {data}/bad/not_a_mesh.obj",
     {"not_a_mesh.obj: no mesh in the file"}},
    {"mesh_an_image_named_obj",
     kRender + kOut + "--house-mesh {data}/bad/picture.obj",
     {"picture.obj: no mesh in the file"}},
    {"mesh_unknown_format",
     kRender + kOut + "--house-mesh {data}/bad/unknown_format.dat",
     {"unknown_format.dat: No suitable reader found"}},
    {"mesh_no_triangles",
     kRender + kOut + "--house-mesh {data}/bad/no_triangles.obj",
     {"no_triangles.obj: no triangles in the file, only points or lines"}},
    {"mesh_nan_vertex",
     kRender + kOut + "--house-mesh {data}/bad/nan_vertex.obj",
     {"nan_vertex.obj: vertex 1 is not finite"}},
    {"mesh_from_a_scene_key",
     "render --scene {data}/scenes/bad_mesh.toml --seconds 0 --width 64 --height 64 " + kOut,
     {"cannot load mesh {data}/bad/empty.obj: OBJ-file is too small",
      "([meshes] house of scene {data}/scenes/bad_mesh.toml)"}},
    {"bird_pair_vertex_counts_differ",
     kRender + kOut + "--bird-meshes {data}/bad/bird_3_vertices.obj,{data}/bad/bird_4_vertices.obj",
     {"bird_3_vertices.obj", "bird_4_vertices.obj", "3 vs 6 vertices"}},
    // Textures.
    {"texture_not_an_image",
     kRender + kOut + "--house-mesh {data}/bad/textured_bad.obj",
     {"cannot load texture {data}/bad/not_an_image.png: not an image", "named by {data}/bad/textured_bad.obj"}},
    {"texture_truncated",
     kRender + kOut + "--house-mesh {data}/bad/textured_truncated.obj",
     {"cannot load texture {data}/bad/truncated.png: truncated", "named by {data}/bad/textured_truncated.obj"}},
    // An encoder that dies midway: a stand-in ffmpeg first on PATH reads a little, writes a partial
    // file where it was told to (its last argument, "file:PATH") and fails.
    {"render_mp4_encoder_fails_midway",
     "render --scene balloon --seconds 1 --fps 10 --width 64 --height 64 --out {tmp}/out.mp4",
     {"ffmpeg failed to write {tmp}/out.mp4; no file written"},
     "PATH={tmp}/bin:$PATH ",
     "mkdir {tmp}/bin && printf '#!/bin/sh\\nfor last; do :; done\\nhead -c 20000 >/dev/null\\n"
     "echo partial > \"${last#file:}\"\\nexit 1\\n' > {tmp}/bin/ffmpeg && chmod +x {tmp}/bin/ffmpeg"},
};

TEST_P(BadInput, Render) {
  if (std::getenv("DISPLAY") == nullptr) LAHAUT_SKIP_OR_FAIL_IN_CI("needs a display (ctest runs this under xvfb-run)");
  expect_refused(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(kCases), lahaut::test::bad_case_name);

TEST(RobustnessDocs, EveryRenderCaseHasARowInTheTable) {
  lahaut::test::expect_rows_in_docs(kCases, "Cases/BadInput.Render");
}

// A text mesh cut mid-face has no count to betray it: the complete faces load, and the face cut
// short is reported as a warning naming the file.
TEST(BadMesh, ATruncatedObjLoadsItsCompleteFacesAndWarns) {
  std::ostringstream warnings;
  lahaut::assets::set_warning_stream(&warnings);
  const fs::path file = fs::path(LAHAUT_TEST_DATA) / "bad" / "truncated.obj";
  const lahaut::assets::MeshData m = lahaut::assets::load_mesh(file);
  lahaut::assets::set_warning_stream(&std::cerr);
  EXPECT_EQ(m.indices.size(), 3u);  // "f 1 2 3" whole, "f 2 4" cut
  EXPECT_NE(warnings.str().find("mesh " + file.string() + ": 1 points or lines ignored"), std::string::npos)
      << warnings.str();
}

}  // namespace
