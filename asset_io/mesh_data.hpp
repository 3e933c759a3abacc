// MeshData: triangles on the CPU (positions, normals, uvs, indices) in parts, one per material.
// load_mesh reads a file with assimp (load_mesh_from_memory: bytes with a format hint, the same
// checks); procedural.hpp makes the fallbacks. No GL: the renderer uploads what these return.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace lahaut::assets {

struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
};

struct Material {
  std::string name;
  glm::vec3 color{0.8f};        // linear RGB (the .mtl's Kd)
  std::filesystem::path texture;  // resolved diffuse texture, empty when none
  float specular = 0.05f;
  float shininess = 16.0f;
  float opacity = 1.0f;
  bool glass = false;  // drawn last, blended (windows)
};

struct MeshPart {
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  Material material;
};

// A named node or mesh of the file (an OBJ's `o`/`g`, a glTF node, ...) and the bounds of the
// triangles under it, transforms baked in: how a house mesh tells where its chimney and windows
// are (app/sim/house_mesh_fit.cpp).
struct NamedPart {
  std::string name;
  glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};
};

struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<MeshPart> parts;
  std::string source;  // file it came from, or "procedural ..."
  glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};
  std::vector<NamedPart> named;  // load order, parents after their children; a name may repeat

  void compute_bounds();
};

struct MeshLoadOptions {
  // Merge identical vertices. Off for morph targets (bird_up/bird_down), whose vertex order
  // must stay as written.
  bool join_vertices = true;
};

// Throws AssetError "cannot load mesh FILE: reason" (missing file, parse error, no triangles,
// a texture it names that exists but cannot be decoded).
MeshData load_mesh(const std::filesystem::path& file, const MeshLoadOptions& options = {});

// The same import from bytes already in memory. `format` is the file extension without its dot
// (obj, ply, stl, off, gltf, glb, fbx, dae, 3ds, ...): assimp asks only the importers that claim
// that extension instead of probing every one. `name` stands for the file in messages, and its
// folder is where the textures a material names are looked for. Files the format refers to by
// name (an OBJ's .mtl, a glTF's .bin) are not read: only embedded data is. Throws AssetError
// "cannot load mesh NAME: reason".
MeshData load_mesh_from_memory(std::string_view bytes, std::string_view format, const std::filesystem::path& name,
                               const MeshLoadOptions& options = {});

}  // namespace lahaut::assets
