#include "sim/canopy_mesh.hpp"

#include <filesystem>
#include <string>

#include "asset_io/asset_error.hpp"
#include "asset_io/asset_paths.hpp"
#include "asset_io/mesh_data.hpp"
#include "physics/canopy_builtin_shapes.hpp"
#include "physics/canopy_shape.hpp"
#include "physics/scene_error.hpp"

namespace lahaut {

namespace fs = std::filesystem;

void load_canopy_mesh(SceneSpec& spec) {
  CanopySpec& c = spec.canopy;
  c.triangles.clear();
  // A built-in shape (a name without a file extension) is built by the physics (CanopyShape).
  if (c.shape.empty() || canopy_shapes::is_builtin(c.shape)) return;
  std::error_code ec;
  fs::path file{c.shape};
  if (!fs::is_regular_file(file, ec)) {
    const fs::path shipped = assets::asset_path("meshes/canopy") / c.shape;
    if (file.is_relative() && fs::is_regular_file(shipped, ec))
      file = shipped;
    else
      throw SceneError("canopy.shape " + c.shape + ": no such file (nor in " +
                       assets::asset_path("meshes/canopy").string() + "), nor a built-in shape (" +
                       canopy_shapes::names_text() + ")");
  }
  assets::MeshData mesh;
  try {
    mesh = assets::load_mesh(file);
  } catch (const assets::AssetError& e) {
    throw SceneError(std::string("canopy.shape: ") + e.what());
  }
  c.triangles.reserve(mesh.indices.size());
  for (const uint32_t i : mesh.indices) {
    const glm::vec3& p = mesh.vertices[i].position;
    c.triangles.push_back(Vec3{p.x, p.y, p.z});
  }
  CanopyShape check(spec);  // closed, manifold, with volume: SceneError else
  (void)check;
}

}  // namespace lahaut
