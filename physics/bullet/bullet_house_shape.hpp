// The house's collision shape on Bullet: the box of house.size, or, for a house mesh, the convex
// hull of house.hull (at most 64 of the fitted mesh's extreme points; app/sim/house_mesh_fit)
// so that it lands on its own footprint and the balloons rest on its roof.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>

#include "scene_spec.hpp"

namespace lahaut::bullet {

// In the house body's frame, whose origin is half house.size.y above the base (as the box's).
std::unique_ptr<btCollisionShape> make_house_shape(const HouseSpec& house);

}  // namespace lahaut::bullet
