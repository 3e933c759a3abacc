// The built-in canopy shapes (`canopy.shape = "cloud"`, a name without a file extension): closed
// meshes built here, so that a scene (the registered `film` among them) can name one without the
// asset library, and `lahaut canopy-shape NAME --out FILE.obj` writes one out as an OBJ for an
// artist to start their own from. assets/meshes/canopy/NAME.obj are that command's output.
//
//   ellipsoid  semi-axes 1.3 x 0.8 x 1.0 (x, y up, z): wider than tall
//   box        1.4 x 0.9 x 1.0, twelve triangles
//   heart      the classic heart surface (x^2 + 9/4 z^2 + y^2 - 1)^3 - x^2 y^3 - 9/80 z^2 y^3 = 0,
//              y up, its point down
//   cloud      the film's canopy: a rounded mass 1.0 x 0.62 x 0.8, flatter underneath, with nine
//              lumps on its top and sides (slightly irregular, not a ball)
//
// All but the box are star-shaped around their centre: an icosphere (subdivided 4 times, 5,120
// triangles) whose vertices are pushed out to the surface along their directions, so every mesh
// is closed, manifold and wound outward. Deterministic: the same doubles on every run.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "scene_spec.hpp"

namespace lahaut::canopy_shapes {

struct ShapeMesh {
  std::string title;  // a line on what it is (the OBJ's comment)
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;  // 0-based, wound outward
};

// The names, sorted: what `canopy.shape` may name without a file.
const std::vector<std::string>& names();
// The same joined for a message: "box, cloud, ellipsoid, heart".
std::string names_text();
// A built-in name: one of names() (so no file extension, no folder).
bool is_builtin(const std::string& shape);
// Throws SceneError for a name that is not built in ("canopy.shape NAME: ...").
ShapeMesh mesh(const std::string& name);
// The mesh as triangle corners (three per triangle), as SceneSpec::canopy.triangles holds them.
std::vector<Vec3> triangles(const std::string& name);
// The mesh as an OBJ file's text (vertices to 6 decimals, then faces; '\n' line ends).
std::string obj_text(const std::string& name);

}  // namespace lahaut::canopy_shapes
