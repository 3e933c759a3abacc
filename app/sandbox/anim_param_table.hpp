// The Flock and Exhaust panels' sliders: the animation layer's parameters (anim::AnimSpec,
// floats) as a table parallel to param_table's (whose rows move SceneSpec's doubles). Each row
// names its panel, label, the member it moves in Tunables::anim, its range and what it does.
// Changes go to Simulation::set_anim_params at once (the bird count re-spawns the flock).
// Header-only and GL-free.
#pragma once

#include <string_view>
#include <vector>

#include "sandbox/param_table.hpp"

namespace lahaut::sandbox {

using AnimTunableRef = float& (*)(Tunables&);

struct AnimParamRow {
  std::string_view panel;  // "Flock" or "Exhaust"
  const char* label;
  AnimTunableRef ref;
  float min, max;
  const char* format;
  bool logarithmic;
  const char* tooltip;
};

#define LAHAUT_ANIM_PARAM(panel, label, member, lo, hi, fmt, log, tip)                             \
  AnimParamRow {                                                                                   \
    panel, label, [](Tunables& t) -> float& { return t.anim.member; }, lo, hi, fmt, log, tip \
  }

inline const std::vector<std::string_view>& anim_param_panels() {
  static const std::vector<std::string_view> panels{"Flock", "Exhaust"};
  return panels;
}

inline const std::vector<AnimParamRow>& anim_param_rows() {
  static const std::vector<AnimParamRow> rows{
      // Flock: every weight and radius of the boids, the wing beat, speeds.
      LAHAUT_ANIM_PARAM("Flock", "cohesion", flock.cohesion, 0.0f, 2.0f, "%.3g", false,
                        "Pull toward the flock's centre (lambda * (centre - p)).\nMore: a tighter flock."),
      LAHAUT_ANIM_PARAM("Flock", "separation", flock.separation, 0.0f, 10.0f, "%.3g", false,
                        "Push away from neighbours closer than the separation radius."),
      LAHAUT_ANIM_PARAM("Flock", "separation radius", flock.separation_radius, 0.2f, 8.0f, "%.2f", false,
                        "delta: neighbours closer than this push each other away (the original's 2 to 5)."),
      LAHAUT_ANIM_PARAM("Flock", "alignment", flock.alignment, 0.0f, 3.0f, "%.3g", false,
                        "Steer toward the neighbours' mean velocity: the flock flies as one."),
      LAHAUT_ANIM_PARAM("Flock", "far weight", flock.far_weight, 0.0f, 1.0f, "%.2f", false,
                        "Weight of neighbours beyond delta in the alignment (the original's 0.25)."),
      LAHAUT_ANIM_PARAM("Flock", "neighbour radius", flock.neighbour_radius, 1.0f, 20.0f, "%.2f", false,
                        "Birds farther than this are not neighbours (alignment fades to 0 here)."),
      LAHAUT_ANIM_PARAM("Flock", "house attraction", flock.house_attraction, 0.0f, 5.0f, "%.3g", false,
                        "(log(d/dc) + (d/dc)^2) toward the house: pulls from afar, pushes closer than dc."),
      LAHAUT_ANIM_PARAM("Flock", "house distance", flock.house_distance, 1.0f, 30.0f, "%.2f", false,
                        "dc: the distance to the house the birds settle around."),
      LAHAUT_ANIM_PARAM("Flock", "house alignment", flock.house_alignment, 0.0f, 3.0f, "%.3g", false,
                        "Steer toward the house's velocity: the flock keeps up with it."),
      LAHAUT_ANIM_PARAM("Flock", "ground repulsion", flock.ground_repulsion, 0.0f, 10.0f, "%.3g", false,
                        "lambda / height, upward: keeps the birds off the lawn."),
      LAHAUT_ANIM_PARAM("Flock", "avoid weight", flock.avoid_weight, 0.0f, 40.0f, "%.3g", false,
                        "Steer-to-avoid: sideways steering around the house, the canopy and the ground."),
      LAHAUT_ANIM_PARAM("Flock", "avoid distance", flock.avoid_distance, 0.5f, 20.0f, "%.2f", false,
                        "How far ahead along its velocity a bird looks for obstacles."),
      LAHAUT_ANIM_PARAM("Flock", "avoid margin", flock.avoid_margin, 0.0f, 3.0f, "%.2f", false,
                        "Obstacles are inflated by this for steer-to-avoid."),
      LAHAUT_ANIM_PARAM("Flock", "max speed", flock.max_speed, 0.5f, 20.0f, "%.2f", false,
                        "Speed limit of the birds (the original's 5)."),
      LAHAUT_ANIM_PARAM("Flock", "min speed", flock.min_speed, 0.0f, 10.0f, "%.2f", false,
                        "Birds keep flying at least this fast (no hovering)."),
      LAHAUT_ANIM_PARAM("Flock", "flap speed", flock.flap_speed, 0.0f, 10.0f, "%.2f /s", false,
                        "Wing beats per second (the original's t = 2 time)."),
      LAHAUT_ANIM_PARAM("Flock", "extrapolation", flock.flap_extrapolation, 0.0f, 1.5f, "%.2f", false,
                        "e: the blend weight runs from -e to 1 + e, past both wing shapes\n(a wider beat; "
                        "the original's 0.5)."),
      LAHAUT_ANIM_PARAM("Flock", "bird size", flock.draw_scale, 0.05f, 3.0f, "%.2f", false,
                        "Drawn size of a bird (the mesh's wingspan is about 1)."),
      LAHAUT_ANIM_PARAM("Flock", "bank", flock.max_bank, 0.0f, 1.5f, "%.2f rad", false,
                        "Largest bank angle into turns."),

      // Exhaust: the puff schedule and its bulge, the bell and the flames.
      LAHAUT_ANIM_PARAM("Exhaust", "smoke period", exhaust.smoke_period, 0.1f, 5.0f, "%.2f s", false,
                        "Idle: one smoke puff per pipe every this many seconds (the original's 1 s)."),
      LAHAUT_ANIM_PARAM("Exhaust", "smoke lifetime", exhaust.smoke_lifetime, 0.2f, 10.0f, "%.2f s", false,
                        "How long a smoke puff lives, growing and fading."),
      LAHAUT_ANIM_PARAM("Exhaust", "smoke size", exhaust.smoke_size1, 0.05f, 3.0f, "%.2f", false,
                        "Side of a smoke billboard when it dies (it is born small)."),
      LAHAUT_ANIM_PARAM("Exhaust", "smoke alpha", exhaust.smoke_alpha, 0.0f, 1.0f, "%.2f", false,
                        "Opacity of a fresh smoke billboard (the original's 0.5)."),
      LAHAUT_ANIM_PARAM("Exhaust", "smoke rise", exhaust.smoke_rise, 0.0f, 3.0f, "%.2f", false,
                        "The smoke relaxes toward rising at this speed."),
      LAHAUT_ANIM_PARAM("Exhaust", "bulge amplitude", exhaust.bulge_amplitude, 0.0f, 2.0f, "%.2f", false,
                        "A: the radius swells by 1 + A at the travelling bulge's peak."),
      LAHAUT_ANIM_PARAM("Exhaust", "bulge width", exhaust.bulge_width, 0.02f, 0.5f, "%.2f", false,
                        "w: the Gaussian bulge's width, in pipe lengths."),
      LAHAUT_ANIM_PARAM("Exhaust", "bulge speed", exhaust.bulge_speed, 0.2f, 10.0f, "%.2f", false,
                        "c: pipe lengths per second the bulge travels."),
      LAHAUT_ANIM_PARAM("Exhaust", "bell flare", exhaust.bell_flare, 0.0f, 5.0f, "%.2f", false,
                        "Boost: the mouth's radius grows to r0 (1 + flare) when the bell is open."),
      LAHAUT_ANIM_PARAM("Exhaust", "bell time", exhaust.bell_time, 0.05f, 2.0f, "%.2f s", false,
                        "Seconds the bell takes to open (and to close)."),
      LAHAUT_ANIM_PARAM("Exhaust", "flame cone", exhaust.flame_cone, 0.0f, 1.2f, "%.2f rad", false,
                        "Half-angle of the random cone the flames shoot in."),
      LAHAUT_ANIM_PARAM("Exhaust", "flame rate", exhaust.flame_rate, 0.0f, 300.0f, "%.0f /s", false,
                        "Flames per pipe per second with the bell open."),
      LAHAUT_ANIM_PARAM("Exhaust", "flame speed", exhaust.flame_speed, 0.0f, 15.0f, "%.2f", false,
                        "Speed of the flames out of the mouth."),
      LAHAUT_ANIM_PARAM("Exhaust", "flame lifetime", exhaust.flame_lifetime, 0.05f, 2.0f, "%.2f s", false,
                        "How long a flame lives (shorter than smoke)."),
      LAHAUT_ANIM_PARAM("Exhaust", "flame size", exhaust.flame_size1, 0.02f, 1.5f, "%.2f", false,
                        "Side of a flame billboard when it dies."),
  };
  return rows;
}

#undef LAHAUT_ANIM_PARAM

inline void reset_anim_panel(std::string_view panel, Tunables& t, const Tunables& defaults) {
  Tunables& d = const_cast<Tunables&>(defaults);  // accessors take non-const; only read here
  for (const AnimParamRow& r : anim_param_rows())
    if (r.panel == panel) r.ref(t) = r.ref(d);
  if (panel == "Flock") t.anim.flock.count = defaults.anim.flock.count;
}

inline bool anim_panel_changed(std::string_view panel, const Tunables& t, const Tunables& defaults) {
  Tunables& a = const_cast<Tunables&>(t);
  Tunables& d = const_cast<Tunables&>(defaults);
  for (const AnimParamRow& r : anim_param_rows())
    if (r.panel == panel && r.ref(a) != r.ref(d)) return true;
  return panel == "Flock" && t.anim.flock.count != defaults.anim.flock.count;
}

}  // namespace lahaut::sandbox
