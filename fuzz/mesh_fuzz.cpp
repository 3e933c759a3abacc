// libFuzzer target, one executable per mesh format family (mesh_obj_fuzz, mesh_ply_fuzz, ...):
// bytes through assets::load_mesh_from_memory with that family's format hint, so assimp asks
// only that family's importer instead of probing all of them for every input (which held the one
// all-format target at about 11 executions a second). The same import and checks as the file
// loader users hit (asset_io/mesh_loader.cpp). An AssetError is the expected answer to bad input;
// anything else (a crash, a sanitizer report, a malformed mesh) is a finding.
// LAHAUT_FUZZ_FORMAT is the hint (fuzz/CMakeLists.txt); "gltf" picks glb for bytes starting with
// glTF's binary magic, as a .glb file's extension would.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "asset_io/asset_error.hpp"
#include "asset_io/asset_paths.hpp"
#include "asset_io/mesh_data.hpp"

#ifndef LAHAUT_FUZZ_FORMAT
#error "LAHAUT_FUZZ_FORMAT (obj, ply, stl, off, gltf, fbx, dae, 3ds) is set by fuzz/CMakeLists.txt"
#endif

namespace {

std::string_view format_of(std::string_view bytes) {
  constexpr std::string_view kFormat = LAHAUT_FUZZ_FORMAT;
  if (kFormat == "gltf" && bytes.substr(0, 4) == "glTF") return "glb";
  return kFormat;
}

// What the renderer relies on: every index names a vertex, every part lies in the index list.
void check(const lahaut::assets::MeshData& mesh) {
  for (const uint32_t i : mesh.indices)
    if (i >= mesh.vertices.size()) std::abort();
  for (const auto& part : mesh.parts)
    if (uint64_t{part.first_index} + part.index_count > mesh.indices.size()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  lahaut::assets::set_warning_stream(nullptr);  // missing textures warn once per input
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string_view format = format_of(bytes);
  try {
    check(lahaut::assets::load_mesh_from_memory(bytes, format, "input", {.join_vertices = true}));
    // Only inputs that load reach the vertex order the morph targets keep (join off): importing
    // every input twice would halve the rate for a code path that refused inputs never reach.
    check(lahaut::assets::load_mesh_from_memory(bytes, format, "input", {.join_vertices = false}));
  } catch (const lahaut::assets::AssetError&) {
  }
  return 0;
}
