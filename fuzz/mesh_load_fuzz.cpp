// libFuzzer target: bytes as a mesh file, through render::load_mesh (assimp import with the
// renderer's flags, node transforms, material groups). A RenderError is the expected answer to
// bad input; anything else is a finding. load_mesh reads a path, so the bytes go to a file in a
// private temporary directory, named with the extension their first bytes suggest (assimp picks
// its importer by extension): the formats docs/assets.md names (OBJ, PLY, STL, OFF, glTF, GLB, FBX).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "render/assets.hpp"
#include "render/mesh_data.hpp"
#include "render/render_error.hpp"

namespace fs = std::filesystem;

namespace {

std::string_view extension_for(std::string_view bytes) {
  const auto starts = [&](std::string_view magic) { return bytes.substr(0, magic.size()) == magic; };
  if (starts("ply")) return ".ply";
  if (starts("solid")) return ".stl";
  if (starts("OFF")) return ".off";
  if (starts("glTF")) return ".glb";
  if (starts("{")) return ".gltf";
  if (starts("Kaydara FBX Binary") || starts("; FBX")) return ".fbx";
  if (bytes.size() >= 84 && (bytes.size() - 84) % 50 == 0) return ".stl";  // binary STL's size
  return ".obj";
}

// Created on first use, removed at exit.
struct WorkDir {
  fs::path path = fs::temp_directory_path() / ("lahaut_mesh_fuzz_" + std::to_string(::getpid()));
  WorkDir() { fs::create_directories(path); }
  ~WorkDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& work_dir() {
  static const WorkDir dir;
  return dir.path;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  lahaut::render::set_warning_stream(nullptr);  // missing textures warn once per input
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const fs::path file = work_dir() / (std::string("input") + std::string(extension_for(bytes)));
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      std::perror("mesh_load_fuzz: cannot write the input file");
      std::abort();
    }
  }
  for (const bool join : {true, false}) {
    try {
      const lahaut::render::MeshData mesh = lahaut::render::load_mesh(file, {.join_vertices = join});
      // What the renderer relies on: every index names a vertex, every part lies in the index list.
      for (const uint32_t i : mesh.indices)
        if (i >= mesh.vertices.size()) std::abort();
      for (const auto& part : mesh.parts)
        if (uint64_t{part.first_index} + part.index_count > mesh.indices.size()) std::abort();
    } catch (const lahaut::render::RenderError&) {
    }
  }
  return 0;
}
