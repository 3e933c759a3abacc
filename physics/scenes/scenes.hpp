// Builders of the named scenes (one file each); registered in scene_registry.cpp.
#pragma once

#include "scene_spec.hpp"

namespace lahaut {

// The strings of the scenes where balloons lift a house (up, film, liftoff): ribbon that weighs
// about 3% of its balloon's net lift. An 11-inch latex balloon holds about 14 L of helium, which
// lifts about 1 g a litre at sea level: 14 g, about 11 g net of its 3 g of latex; 1.5 m of curling
// ribbon at about 0.25 g/m weighs 0.4 g, 3.4% of that. In scene units a balloon's net lift at the
// ground is 5 - 1 x 0.4 = 4.6, 3% of it 0.138, a mass of 0.345 under g = 0.4. Drag: a ribbon 5 mm
// wide and 1.5 m long shows about 75 cm2 side-on against the balloon's 600 cm2 cross-section, so
// about a tenth of a balloon's drag of 0.9.
constexpr double kStringMass = 0.345;  // 0.03 x 4.6 / 0.4
constexpr double kStringDrag = 0.09;

SceneSpec seed_scene();
SceneSpec balloon_scene();
SceneSpec curtain_scene();
SceneSpec up_scene();
SceneSpec film_scene();
SceneSpec liftoff_scene();
SceneSpec film_flight_scene();
SceneSpec stress_scene();
SceneSpec flock_scene();

}  // namespace lahaut
