// The animation layer's parameters: the flock and the exhaust (their plain structs live with the
// scene spec in physics/flock_exhaust_spec.hpp, so that a scene file holds them; see there).
#pragma once

#include "physics/flock_exhaust_spec.hpp"

namespace lahaut::anim {

using lahaut::ExhaustSpec;
using lahaut::FlockSpec;
using lahaut::PipeSpec;

struct AnimSpec {
  FlockSpec flock;
  ExhaustSpec exhaust;
};

}  // namespace lahaut::anim
