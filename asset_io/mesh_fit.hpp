// Fitting a user's mesh to the shape the physics gives it: its bounds stretched (per axis) onto a
// box, normals kept perpendicular to the surface. A user balloon is fitted to the balloon's two
// spheres, in the frame the renderer scales by each balloon's radius: whatever its own size, it
// then covers the big sphere (radius 1 at the origin) and the knot below, as the generated one.
#pragma once

#include <glm/vec3.hpp>

#include "asset_io/mesh_data.hpp"

namespace lahaut::assets {

// The generated balloon's bounds (assets/meshes/balloon.obj, asset_io/procedural.cpp's profile):
// the big sphere's equator and top, the knot's tip.
inline constexpr glm::vec3 kBalloonBoundsMin{-1.0f, -1.755f, -1.0f};
inline constexpr glm::vec3 kBalloonBoundsMax{1.0f, 1.0f, 1.0f};

// Maps the mesh's bounds onto [lo, hi] axis by axis (a flat axis is centred on the box's).
void fit_to_box(MeshData& mesh, const glm::vec3& lo, const glm::vec3& hi);
inline void fit_balloon(MeshData& mesh) { fit_to_box(mesh, kBalloonBoundsMin, kBalloonBoundsMax); }

}  // namespace lahaut::assets
