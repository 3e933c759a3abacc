// The house mesh's shape in the physics. A user's house mesh (--house-mesh, or a scene's
// [meshes] house; read with the scene's other files by scene_files.hpp) is fitted as the renderer draws it (scaled uniformly until its footprint fills
// the scene's house.size in x or z, its footprint centred on the house position, its base on it)
// and the physics then takes its shape from the fitted mesh, as plain SceneSpec numbers:
// house.size = the fitted bounds (the custom backend's box), house.hull = at most 64 of its
// extreme points (Bullet's convex hull), house.chimney = where the strings are tied, and the
// curtains' rods and size from its windows. physics/ never sees the mesh (it links no assimp).
#pragma once

#include <string>
#include <vector>

#include "asset_io/mesh_data.hpp"
#include "physics/scene_spec.hpp"

namespace lahaut {

inline constexpr size_t kMaxHullPoints = 64;

// The uniform scale and shift that put `mesh` into a house box of `size` (x, z: its footprint
// at most that, centred; y: its base at 0): fitted = (p + shift) * scale.
struct HouseFit {
  double scale = 1.0;
  Vec3 shift{0.0};
  Vec3 apply(const Vec3& p) const { return (p + shift) * scale; }
};
HouseFit house_fit(const assets::MeshData& mesh, const Vec3& size);

// Fits `mesh` (its source names it in messages) into spec.house and sets the physics' fields
// from it. Notices (a chimney or windows not found) go to `notices`, one line each. Throws
// SceneError, one line, on a mesh without a footprint or a house.chimney_node it does not hold.
void fit_house_mesh(SceneSpec& spec, const assets::MeshData& mesh,
                    std::vector<std::string>& notices);

// The highest point of the mesh's triangles over (x, z), or nothing when no triangle covers it.
bool surface_top(const assets::MeshData& mesh, double x, double z, double& y);

// Loads the house mesh `path` and fits it (fit_house_mesh), its notices added to `notices`.
// `named_by`: the scene key that named it, added to a load error's message, or empty. Throws
// AssetError (the file does not load) or SceneError (it does not fit).
void apply_house_mesh(SceneSpec& spec, const std::string& path, const std::string& named_by,
                      std::vector<std::string>& notices);

}  // namespace lahaut
