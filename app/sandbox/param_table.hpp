// The sandbox's live parameters as one table: for each slider its panel, label, the value it
// moves (an accessor into Tunables, as physics/scene_keys does for SceneSpec), its range and
// the tooltip that says what it does. The parameter panels are drawn by walking this table, so
// a new panel (flock, exhaust) is a few rows and a member of Tunables. Header-only and GL-free.
#pragma once

#include <string_view>
#include <vector>

#include "anim/anim_spec.hpp"
#include "physics/scene_spec.hpp"

namespace lahaut::sandbox {

// Everything a slider may move without a rebuild: the scene's live parameters (handed to
// Simulation::apply_live_params) and the sandbox's own time scale.
struct Tunables {
  SceneSpec scene;
  double time_scale = 1.0;  // simulated seconds per wall second
  anim::AnimSpec anim;      // the flock and the exhaust (anim_param_table.hpp's rows)
};

using TunableRef = double& (*)(Tunables&);

struct ParamRow {
  std::string_view panel;  // "House", "Balloons", ...
  const char* label;
  TunableRef ref;
  double min, max;       // slider range (widened to hold the scene's own value)
  const char* format;    // printf format of the value
  bool logarithmic;      // for quantities that span decades (stiffness, lift)
  std::string_view key;  // the TOML key ("balloons.lift"), empty for the sandbox's own
  const char* tooltip;   // what it does
};

#define LAHAUT_PARAM(panel, label, member, lo, hi, fmt, log, key, tip)                        \
  ParamRow {                                                                                  \
    panel, label, [](Tunables& t) -> double& { return t.member; }, lo, hi, fmt, log, key, tip \
  }

// Panels in display order.
inline const std::vector<std::string_view>& param_panels() {
  static const std::vector<std::string_view> panels{"House",    "Balloons", "Strings", "Air",
                                                    "Curtains", "Thrust",   "Time"};
  return panels;
}

inline const std::vector<ParamRow>& param_rows() {
  static const std::vector<ParamRow> rows{
      LAHAUT_PARAM("House", "drag", scene.house.drag, 0.0, 10.0, "%.3g", false, "house.drag",
                   "Air drag on the house, F = -drag (v - wind).\nMore: it climbs and drifts "
                   "slower and settles sooner."),

      LAHAUT_PARAM("Balloons", "lift", scene.balloons.lift, 0.001, 10.0, "%.4g", true,
                   "balloons.lift",
                   "Net lift each tethered balloon gives the house at ground density.\n"
                   "The house settles where n * lift * rho(y)/rho0 = its weight."),
      LAHAUT_PARAM("Balloons", "buoyancy", scene.balloons.buoyancy, 0.0, 20.0, "%.3g", false,
                   "balloons.buoyancy",
                   "Upward push of the air on each balloon at ground density:\nhow hard the "
                   "balloons pull their strings taut."),
      LAHAUT_PARAM("Balloons", "drag", scene.balloons.drag, 0.0, 5.0, "%.3g", false,
                   "balloons.drag",
                   "Air drag on each balloon, F = -drag (v - wind).\nMore: the canopy sways less "
                   "and follows the wind more."),
      LAHAUT_PARAM("Balloons", "restitution", scene.balloons.restitution, 0.0, 1.0, "%.2f", false,
                   "balloons.restitution",
                   "Bounce of balloon-balloon contacts: 0 dead, 1 elastic."),
      LAHAUT_PARAM("Balloons", "free lifetime", scene.balloons.free_lifetime, 0.0, 30.0, "%.1f s",
                   false, "balloons.free_lifetime",
                   "Seconds a released balloon flies before it leaves the simulation."),

      LAHAUT_PARAM("Strings", "stiffness", scene.strings.stiffness, 1.0, 5000.0, "%.4g", true,
                   "strings.stiffness",
                   "Spring constant between neighbouring string particles (zero rest length).\n"
                   "More: tauter strings, less stretch; very high values need a smaller dt."),
      LAHAUT_PARAM("Strings", "damping", scene.strings.damping, 0.0, 50.0, "%.3g", false,
                   "strings.damping",
                   "Damping of the string particles per unit mass, F = -damping m v.\nMore: "
                   "strings stop swinging sooner."),

      LAHAUT_PARAM("Air", "density", scene.air.density, 0.05, 5.0, "%.3g", true, "air.density",
                   "Air density at the ground, rho0. Lift and buoyancy scale with rho(y)/rho0."),
      LAHAUT_PARAM("Air", "scale height", scene.air.scale_height, 0.0, 100.0, "%.3g", false,
                   "air.scale_height",
                   "Height over which the air thins by e: rho(y) = rho0 exp(-y / H).\n"
                   "Higher: the house climbs higher. 0: uniform air (no ceiling)."),
      LAHAUT_PARAM("Air", "wind x", scene.air.wind.x, -10.0, 10.0, "%.2f", false, "air.wind",
                   "Wind velocity along x (east). Drags the house, the balloons and the curtains."),
      LAHAUT_PARAM("Air", "wind y", scene.air.wind.y, -10.0, 10.0, "%.2f", false, "air.wind",
                   "Wind velocity along y (up): an updraft or a downdraft."),
      LAHAUT_PARAM("Air", "wind z", scene.air.wind.z, -10.0, 10.0, "%.2f", false, "air.wind",
                   "Wind velocity along z (towards the default camera)."),

      LAHAUT_PARAM("Curtains", "stiffness", scene.curtains.stiffness, 1.0, 5000.0, "%.4g", true,
                   "curtains.stiffness",
                   "Structural springs of the cloth (neighbours along rows and columns).\nMore: "
                   "the cloth stretches less."),
      LAHAUT_PARAM("Curtains", "shear", scene.curtains.shear_stiffness, 0.0, 5000.0, "%.4g", false,
                   "curtains.shear_stiffness",
                   "Diagonal springs: how much the cloth resists shearing."),
      LAHAUT_PARAM("Curtains", "bend", scene.curtains.bend_stiffness, 0.0, 5000.0, "%.4g", false,
                   "curtains.bend_stiffness",
                   "Springs to neighbours two away: how much the cloth resists folding."),
      LAHAUT_PARAM("Curtains", "damping", scene.curtains.damping, 0.0, 3.0, "%.3g", false,
                   "curtains.damping",
                   "Air friction on each cloth particle, F = -mu v.\nMore: the curtains settle "
                   "sooner and flutter less."),
      LAHAUT_PARAM("Curtains", "wind scale", scene.curtains.wind_scale, 0.0, 5.0, "%.2f", false,
                   "curtains.wind_scale",
                   "Scales the wind pressure S (w.n) n on the cloth, w = wind - house velocity."),

      LAHAUT_PARAM("Thrust", "per event", scene.thrust.per_event, 0.0, 2.0, "%.2f", false,
                   "thrust.per_event",
                   "Force each arrow key press (or key repeat) adds along its axis."),
      LAHAUT_PARAM("Thrust", "cap", scene.thrust.max, 0.0, 10.0, "%.2f", false, "thrust.max",
                   "Largest motor force per axis (x and z)."),

      LAHAUT_PARAM("Time", "time scale", time_scale, 0.0, 4.0, "%.2fx", false, "",
                   "Simulated seconds per wall second. 1 is real time; the physics still takes\n"
                   "fixed steps of the scene's dt, only more or fewer of them per frame."),
  };
  return rows;
}

#undef LAHAUT_PARAM

// Copies the panel's values from `defaults` (the scene as loaded) into `t`.
inline void reset_panel(std::string_view panel, Tunables& t, const Tunables& defaults) {
  Tunables& d = const_cast<Tunables&>(defaults);  // accessors take non-const; only read here
  for (const ParamRow& r : param_rows())
    if (r.panel == panel) r.ref(t) = r.ref(d);
}

// True when any of the panel's values differs from its default.
inline bool panel_changed(std::string_view panel, const Tunables& t, const Tunables& defaults) {
  Tunables& a = const_cast<Tunables&>(t);
  Tunables& d = const_cast<Tunables&>(defaults);
  for (const ParamRow& r : param_rows())
    if (r.panel == panel && r.ref(a) != r.ref(d)) return true;
  return false;
}

}  // namespace lahaut::sandbox
