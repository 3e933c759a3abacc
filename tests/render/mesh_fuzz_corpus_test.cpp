// The mesh fuzzer's corpus (tests/fuzz_corpus/mesh: tiny OBJ/PLY/STL/OFF/glTF/GLB files and every
// input a fuzzer ever stopped on), run in the ordinary suite so the asan preset checks it without
// clang: each file loads to well-formed triangles or is refused with a one-line RenderError.
// No GL: load_mesh is CPU only.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <string>

#include "render/assets.hpp"
#include "render/mesh_data.hpp"
#include "render/render_error.hpp"

namespace lahaut::render {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(LAHAUT_TEST_DATA) / ".." / "fuzz_corpus" / "mesh";

std::string refusal(const fs::path& file) {
  try {
    const MeshData mesh = load_mesh(file);
    for (const uint32_t i : mesh.indices) EXPECT_LT(i, mesh.vertices.size()) << file;
    EXPECT_EQ(mesh.indices.size() % 3, 0u) << file;
  } catch (const RenderError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshFuzzCorpus, EveryFileLoadsOrIsRefusedOnOneLine) {
  set_warning_stream(nullptr);
  int files = 0, loaded = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    ++files;
    const std::string why = refusal(entry.path());
    if (why.empty()) {
      ++loaded;
      continue;
    }
    EXPECT_EQ(why.rfind("cannot load mesh " + entry.path().string() + ": ", 0), 0u) << why;
    EXPECT_EQ(why.find('\n'), std::string::npos) << why;
  }
  set_warning_stream(&std::cerr);
  EXPECT_GE(files, 8);
  EXPECT_GE(loaded, 8);  // one tiny file per format, each a triangle or more
}

// assimp 5.2.4 loops forever on a PLY header without end_header; load_mesh refuses it first.
TEST(MeshFuzzCorpus, PlyWithoutEndHeaderIsRefused) {
  const std::string why = refusal(kCorpus / "hang_ply_no_end_header.ply");
  EXPECT_NE(why.find("PLY header without end_header"), std::string::npos) << why;
}

}  // namespace
}  // namespace lahaut::render
