#include "sim/scene_files.hpp"

#include "asset_io/asset_error.hpp"
#include "physics/scene_error.hpp"
#include "physics/scene_notices.hpp"
#include "sim/canopy_mesh.hpp"
#include "sim/house_mesh_fit.hpp"

namespace lahaut {

std::vector<std::string> read_scene_files(SceneSpec& spec, const std::string& house_named_by) {
  std::vector<std::string> notices;
  load_canopy_mesh(spec);
  if (!spec.meshes.house.empty() && spec.house.hull.empty()) {
    try {
      apply_house_mesh(spec, spec.meshes.house, house_named_by, notices);
    } catch (const assets::AssetError& e) {  // a file the physics needs: the scene's error
      throw SceneError(e.what());
    }
  }
  for (std::string& n : scene_notices(spec)) notices.push_back(std::move(n));
  return notices;
}

}  // namespace lahaut
