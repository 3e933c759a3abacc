// fit_to_box: a mesh's bounds stretched onto a box, its normals by the inverse transpose.
#include "asset_io/mesh_fit.hpp"

#include <glm/geometric.hpp>

namespace lahaut::assets {

void fit_to_box(MeshData& mesh, const glm::vec3& lo, const glm::vec3& hi) {
  mesh.compute_bounds();
  const glm::vec3 ext = mesh.bounds_max - mesh.bounds_min;
  glm::vec3 k{1.0f};
  for (int a = 0; a < 3; ++a) k[a] = ext[a] > 1e-9f ? (hi[a] - lo[a]) / ext[a] : 1.0f;
  const glm::vec3 from = 0.5f * (mesh.bounds_min + mesh.bounds_max), to = 0.5f * (lo + hi);
  for (Vertex& v : mesh.vertices) {
    v.position = (v.position - from) * k + to;
    const glm::vec3 n = v.normal / k;  // the inverse transpose of a scale
    if (glm::length(n) > 0.0f) v.normal = glm::normalize(n);
  }
  mesh.compute_bounds();
}

}  // namespace lahaut::assets
