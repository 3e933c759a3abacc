// Conversions between the scene's double vectors, Bullet's float vectors and the snapshot's glm
// floats.
#pragma once

#include <LinearMath/btVector3.h>

#include <cmath>
#include <glm/vec3.hpp>

#include "scene_spec.hpp"

namespace lahaut::bullet {

inline btVector3 to_bt(const Vec3& v) {
  return {static_cast<btScalar>(v.x), static_cast<btScalar>(v.y), static_cast<btScalar>(v.z)};
}
inline Vec3 to_vec(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline glm::vec3 to_glm(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline bool finite(const btVector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace lahaut::bullet
