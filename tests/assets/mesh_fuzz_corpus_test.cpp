// The mesh fuzzer's corpus (tests/fuzz_corpus/mesh/FORMAT/: tiny OBJ/PLY/STL/OFF/glTF/GLB/FBX/DAE/3DS files and every
// input a fuzzer ever stopped on), run in the ordinary suite so the asan preset checks it without
// clang: each file loads to well-formed triangles or is refused with a one-line AssetError.
// No GL: lahaut_assets only, so it runs in a -DLAHAUT_GUI=OFF build too.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <tuple>

#include "asset_io/asset_paths.hpp"
#include "asset_io/mesh_data.hpp"
#include "asset_io/asset_error.hpp"

namespace lahaut::assets {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(LAHAUT_TEST_DATA) / ".." / "fuzz_corpus" / "mesh";

std::string refusal(const fs::path& file) {
  try {
    const MeshData mesh = load_mesh(file);
    for (const uint32_t i : mesh.indices) EXPECT_LT(i, mesh.vertices.size()) << file;
    EXPECT_EQ(mesh.indices.size() % 3, 0u) << file;
  } catch (const AssetError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshFuzzCorpus, EveryFileLoadsOrIsRefusedOnOneLine) {
  set_warning_stream(nullptr);
  int files = 0, loaded = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kCorpus)) {  // one folder per format
    if (!entry.is_regular_file()) continue;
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
  EXPECT_GE(files, 14);
  EXPECT_GE(loaded, 11);  // one tiny file per format or more, each a triangle or more
}

// Each fuzzer (fuzz/mesh_fuzz.cpp) has a seed of its format that loads: a target whose seeds are
// all refused would only ever fuzz the importer's first error.
TEST(MeshFuzzCorpus, EveryFormatHasASeedThatLoads) {
  set_warning_stream(nullptr);
  for (const char* format : {"obj", "ply", "stl", "off", "gltf", "fbx", "dae", "3ds"}) {
    int loaded = 0;
    for (const auto& entry : fs::directory_iterator(kCorpus / format))
      if (refusal(entry.path()).empty()) ++loaded;
    EXPECT_GE(loaded, 1) << format;
  }
  set_warning_stream(&std::cerr);
}

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The fuzzers call load_mesh_from_memory with a format hint; users' files go through load_mesh.
// Both must give the same answer on every corpus file (the same triangles, or both a refusal),
// or fuzzing one would say little about the other. (No corpus file needs a file beside it:
// quad_glass.obj's mtllib names a missing one.)
TEST(MeshFuzzCorpus, FromMemoryWithTheExtensionAsHintMatchesTheFile) {
  set_warning_stream(nullptr);
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kCorpus)) {
    if (!entry.is_regular_file()) continue;
    const fs::path& file = entry.path();
    const std::string bytes = read_bytes(file);
    const std::string format = file.extension().string().substr(1);
    std::string file_error, memory_error;
    MeshData from_file, from_memory;
    try {
      from_file = load_mesh(file);
    } catch (const AssetError& e) {
      file_error = e.what();
    }
    try {
      from_memory = load_mesh_from_memory(bytes, format, file);
    } catch (const AssetError& e) {
      memory_error = e.what();
    }
    EXPECT_EQ(file_error.empty(), memory_error.empty()) << file << ": file '" << file_error << "', memory '" << memory_error << "'";
    if (!memory_error.empty()) {
      EXPECT_EQ(memory_error.rfind("cannot load mesh " + file.string() + ": ", 0), 0u) << memory_error;
      EXPECT_EQ(memory_error.find('\n'), std::string::npos) << memory_error;
    }
    EXPECT_EQ(from_file.vertices.size(), from_memory.vertices.size()) << file;
    EXPECT_EQ(from_file.indices, from_memory.indices) << file;
    EXPECT_EQ(from_file.parts.size(), from_memory.parts.size()) << file;
    ++compared;
  }
  set_warning_stream(&std::cerr);
  EXPECT_GE(compared, 14);
}

TEST(MeshFromMemory, EmptyBytesOrNoFormatIsAOneLineError) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(load_mesh_from_memory(tri, "OBJ", "t.obj").indices.size(), 3u);  // the hint's case does not matter
  for (const auto& [bytes, format, reason] : {std::tuple<std::string, std::string, std::string>{"", "obj", "empty file"},
                                              {tri, "", "no format given"},
                                              {tri, "../obj", "no format given"}}) {
    try {
      (void)load_mesh_from_memory(bytes, format, "mem.obj");
      ADD_FAILURE() << "no error for format '" << format << "'";
    } catch (const AssetError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("cannot load mesh mem.obj: " + reason, 0), 0u) << e.what();
    }
  }
}

// From memory, assimp reads nothing but the bytes given: an OBJ's mtllib that names a real
// file next to the working folder is not opened (the material stays assimp's default).
TEST(MeshFromMemory, ReadsNoFileTheBytesName) {
  const fs::path dir = fs::temp_directory_path() / ("lahaut_mem_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream(dir / "red.mtl") << "newmtl red\nKd 1 0 0\n";
  }
  const std::string obj = "mtllib red.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  {
    std::ofstream(dir / "tri.obj") << obj;
  }
  const MeshData from_file = load_mesh(dir / "tri.obj");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  const MeshData from_memory = load_mesh_from_memory(obj, "obj", "tri.obj");
  fs::current_path(cwd);
  fs::remove_all(dir);
  ASSERT_EQ(from_file.parts.size(), 1u);
  ASSERT_EQ(from_memory.parts.size(), 1u);
  EXPECT_FLOAT_EQ(from_file.parts[0].material.color.g, 0.0f);  // red.mtl read beside the file
  EXPECT_NE(from_memory.parts[0].material.color.g, 0.0f);      // not read from memory
  EXPECT_EQ(from_file.indices, from_memory.indices);
}

// A PLY face naming a vertex past the vertex count (found by fuzz/mesh_ply_fuzz): assimp passes it
// on, and the renderer would have drawn out of its vertex buffer; load_mesh refuses it.
TEST(MeshFuzzCorpus, PlyFaceIndexPastTheVerticesIsRefused) {
  const std::string why = refusal(kCorpus / "ply" / "index_past_vertices.ply");
  EXPECT_NE(why.find("face 4 names vertex 4 of 4"), std::string::npos) << why;
}

// assimp 5.2's OFF reader reads freed memory (SEGV) on a face line whose corner count is 40
// (found by fuzz/mesh_off_fuzz); load_mesh checks the OFF text first.
TEST(MeshFuzzCorpus, OffFaceCornerCountOutOfRangeIsRefusedBeforeAssimp) {
  const std::string why = refusal(kCorpus / "off" / "segv_off_face_corner_count.off");
  EXPECT_NE(why.find("face 0 does not start with its corner count (1 to 9)"), std::string::npos) << why;
  const std::string text = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  for (const auto& [bytes, reason] :
       {std::pair<std::string, std::string>{text, "the header counts 4 vertices and 1 faces, the file has 4 lines"},
        {text + "4 0 1 2 7\n", "face 0 names no vertex of the 4"},
        {text + "4 0 1 2\n", "face 0 names no vertex of the 4 (corner 3)"},
        {"OFF\n4 1\n", "three counts"},
        {"4 1 0\n", "no OFF header"},
        {text + "4 0 1 2 3 " + std::string(5000, ' ') + "\n", "4096 characters or longer"}}) {
    try {
      (void)load_mesh_from_memory(bytes, "off", "m.off");
      ADD_FAILURE() << "loaded: " << reason;
    } catch (const AssetError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(load_mesh_from_memory(text + "4 0 1 2 3\n", "off", "m.off").indices.size(), 6u);
  EXPECT_EQ(load_mesh_from_memory("COFF 3 1 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n0 1 0 1 0 0 1\n3 0 1 2\n", "off", "c.off")
                .indices.size(),
            3u);
}

// assimp 5.2's COLLADA reader writes past (or through a null) <float_array> sized by a count that
// is missing or below its values (found by fuzz/mesh_dae_fuzz); load_mesh checks the counts first.
TEST(MeshFuzzCorpus, DaeArrayCountThatDisagreesIsRefusedBeforeAssimp) {
  EXPECT_NE(refusal(kCorpus / "dae" / "segv_float_array_without_count.dae").find("<float_array> without a count"),
            std::string::npos);
  EXPECT_NE(refusal(kCorpus / "dae" / "segv_float_array_count_below_values.dae")
                .find("<float_array> holds 9 values, its count says 0"),
            std::string::npos);
  EXPECT_TRUE(refusal(kCorpus / "dae" / "tri.dae").empty());  // the seed's counts agree
}

// assimp 5.2's GLB reader allocates and reads what the chunk lengths say: a JSON chunk of 2.4 GB
// in a 401-byte file ran for minutes (found by fuzz/mesh_gltf_fuzz); load_mesh checks the lengths.
TEST(MeshFuzzCorpus, GlbChunkPastTheEndIsRefusedBeforeAssimp) {
  EXPECT_NE(refusal(kCorpus / "gltf" / "timeout_glb_json_chunk_length.glb").find("GLB"), std::string::npos);
  EXPECT_TRUE(refusal(kCorpus / "gltf" / "tri.glb").empty());  // the seed's lengths fit
  std::string glb = read_bytes(kCorpus / "gltf" / "tri.glb");
  glb.resize(glb.size() - 8);  // cut into the binary chunk
  try {
    (void)load_mesh_from_memory(glb, "glb", "cut.glb");
    ADD_FAILURE() << "a cut GLB loaded";
  } catch (const AssetError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot load mesh cut.glb: the GLB header says"), std::string::npos) << e.what();
  }
}

// From memory, assimp's own ReadFileFromMemory answered "exists" for the OBJ's fallback material
// file and parsed the OBJ's bytes again as MTL, where assimp's MTL parser crashed (found by
// fuzz/mesh_obj_fuzz; a file on disk never did this). load_mesh_from_memory serves one file only.
TEST(MeshFuzzCorpus, ObjFromMemoryNeverReadsItselfAsItsMaterialLibrary) {
  const fs::path file = kCorpus / "obj" / "segv_memory_read_obj_as_mtl.obj";
  std::string memory_error, file_error;
  try {
    (void)load_mesh_from_memory(read_bytes(file), "obj", file);
  } catch (const AssetError& e) {
    memory_error = e.what();
  }
  try {
    (void)load_mesh(file);
  } catch (const AssetError& e) {
    file_error = e.what();
  }
  EXPECT_EQ(memory_error.empty(), file_error.empty()) << memory_error << " | " << file_error;
}

// assimp 5.2's FBX converter recurses without end along a cycle of Connections links: an object
// linked to itself overflowed the stack (found by fuzz/mesh_fbx_fuzz); load_mesh refuses cycles.
TEST(MeshFuzzCorpus, FbxConnectionCycleIsRefusedBeforeAssimp) {
  EXPECT_NE(refusal(kCorpus / "fbx" / "stack_overflow_self_link.fbx").find("object 200 is linked to itself"),
            std::string::npos);
  std::string cycle = read_bytes(kCorpus / "fbx" / "tri_ascii.fbx");
  const std::string link = "C: \"OO\",200,0";
  ASSERT_NE(cycle.find(link), std::string::npos);
  cycle.replace(cycle.find(link), link.size(), "C: \"OO\",200,100");  // model under its geometry, geometry under it
  try {
    (void)load_mesh_from_memory(cycle, "fbx", "cycle.fbx");
    ADD_FAILURE() << "a cycle loaded";
  } catch (const AssetError& e) {
    EXPECT_NE(std::string(e.what()).find("form a cycle"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(refusal(kCorpus / "fbx" / "tri_ascii.fbx").empty());
}

// assimp 5.2.4 loops forever on a PLY header without end_header; load_mesh refuses it first.
TEST(MeshFuzzCorpus, PlyWithoutEndHeaderIsRefused) {
  const std::string why = refusal(kCorpus / "ply" / "hang_ply_no_end_header.ply");
  EXPECT_NE(why.find("PLY header without end_header"), std::string::npos) << why;
}

}  // namespace
}  // namespace lahaut::assets
