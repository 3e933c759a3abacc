// MeshData: triangles on the CPU (positions, normals, uvs, indices) in parts, one per material.
// load_mesh reads a file with assimp; procedural.hpp makes the fallbacks.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lahaut::render {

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

struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<MeshPart> parts;
  std::string source;  // file it came from, or "procedural ..."
  glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};

  void compute_bounds();
};

struct MeshLoadOptions {
  // Merge identical vertices. Off for morph targets (bird_up/bird_down), whose vertex order
  // must stay as written.
  bool join_vertices = true;
};

// Throws RenderError "cannot load mesh FILE: reason" (missing file, parse error, no triangles).
MeshData load_mesh(const std::filesystem::path& file, const MeshLoadOptions& options = {});

}  // namespace lahaut::render
