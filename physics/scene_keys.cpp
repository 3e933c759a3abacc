// The scene key table (see scene_keys.hpp) and the comparison built on it.
#include "scene_keys.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "scene_toml.hpp"

namespace lahaut::scene_keys {

namespace {

// Units are the scene's own (the seed's "scene units"): L length, M mass, s time, F force = M
// L/s^2.
constexpr double kMaxCurtainSide = 1000.0;

#define LAHAUT_KEY(TABLE, NAME, MEMBER, ...)                                                 \
  Key {                                                                                      \
    TABLE, NAME, +[](SceneSpec& s) -> decltype((s.MEMBER)) { return s.MEMBER; }, __VA_ARGS__ \
  }

const std::vector<Key> kTable = {
    LAHAUT_KEY("", "name", name, "-"),
    LAHAUT_KEY("", "description", description, "-"),
    LAHAUT_KEY("", "units", units, "-"),
    LAHAUT_KEY("", "gravity", gravity, "L/s^2").make_live(),
    LAHAUT_KEY("", "dt", dt, "s", kUnitOpenLow),
    LAHAUT_KEY("", "substeps", substeps, "-", closed(1, 1000)),
    LAHAUT_KEY("", "seed", seed, "-"),

    LAHAUT_KEY("house", "mass", house.mass, "M", kPositive),
    LAHAUT_KEY("house", "size", house.size, "L", kPositive),
    LAHAUT_KEY("house", "position", house.position, "L"),
    LAHAUT_KEY("house", "chimney", house.chimney, "L"),
    LAHAUT_KEY("house", "drag", house.drag, "M/s", kNonNegative)
        .in_panel({"House", "drag", 0.0, 10.0, "%.3g", false,
                   "Air drag on the house, F = -drag (v - wind).\nMore: it climbs and drifts "
                   "slower and settles sooner."}),
    LAHAUT_KEY("house", "fixed", house.fixed, "-"),
    LAHAUT_KEY("house", "lift_model", house.lift_model, "-"),

    LAHAUT_KEY("balloons", "count", balloons.count, "-", kNonNegative),
    LAHAUT_KEY("balloons", "capacity", balloons.capacity, "-", kNonNegative),
    LAHAUT_KEY("balloons", "radius", balloons.radius, "L", kPositive),
    LAHAUT_KEY("balloons", "scale_min", balloons.scale_min, "-", kPositive),
    LAHAUT_KEY("balloons", "scale_max", balloons.scale_max, "-", kPositive),
    LAHAUT_KEY("balloons", "small_ratio", balloons.small_ratio, "-", kUnitOpenLow),
    LAHAUT_KEY("balloons", "sphere_offset", balloons.sphere_offset, "L", kNonNegative),
    LAHAUT_KEY("balloons", "mass", balloons.mass, "M", kPositive),
    LAHAUT_KEY("balloons", "buoyancy", balloons.buoyancy, "F")
        .in_panel({"Balloons", "buoyancy", 0.0, 20.0, "%.3g", false,
                   "Upward push of the air on each balloon at ground density:\nhow hard the "
                   "balloons pull their strings taut."}),
    LAHAUT_KEY("balloons", "lift", balloons.lift, "F")
        .in_panel({"Balloons", "lift", 0.001, 10.0, "%.4g", true,
                   "Net lift each tethered balloon gives the house at ground density.\n"
                   "The house settles where n * lift * rho(y)/rho0 = its weight."}),
    LAHAUT_KEY("balloons", "drag", balloons.drag, "M/s", kNonNegative)
        .in_panel({"Balloons", "drag", 0.0, 5.0, "%.3g", false,
                   "Air drag on each balloon, F = -drag (v - wind).\nMore: the canopy sways less "
                   "and follows the wind more."}),
    LAHAUT_KEY("balloons", "restitution", balloons.restitution, "-", kUnit)
        .in_panel({"Balloons", "restitution", 0.0, 1.0, "%.2f", false,
                   "Bounce of balloon-balloon contacts: 0 dead, 1 elastic."}),
    LAHAUT_KEY("balloons", "spawn_height", balloons.spawn_height, "L")
        .in_panel({"Balloons", "spawn height", 0.0, 3.0, "%.2f", false,
                   "Added balloons (the add key) appear this far above the chimney."}),
    LAHAUT_KEY("balloons", "spawn_speed", balloons.spawn_speed, "L/s", kNonNegative)
        .in_panel({"Balloons", "spawn speed", 0.0, 5.0, "%.2f", false,
                   "Added balloons leave the chimney at this speed, up and to a random side."}),
    LAHAUT_KEY("balloons", "free_lifetime", balloons.free_lifetime, "s", kNonNegative)
        .in_panel({"Balloons", "free lifetime", 0.0, 30.0, "%.1f s", false,
                   "Seconds a released balloon flies before it leaves the simulation."}),
    LAHAUT_KEY("balloons", "palette", balloons.palette, "linear RGB", kUnit, true).make_live(),

    LAHAUT_KEY("strings", "length", strings.length, "L", kPositive),
    LAHAUT_KEY("strings", "length_jitter", strings.length_jitter, "L", kNonNegative),
    LAHAUT_KEY("strings", "length_profile", strings.length_profile, "-"),
    LAHAUT_KEY("strings", "particles", strings.particles, "-", at_least(2)),
    LAHAUT_KEY("strings", "stiffness", strings.stiffness, "F/L", kNonNegative)
        .in_panel({"Strings", "stiffness", 1.0, 5000.0, "%.4g", true,
                   "Spring constant between neighbouring string particles (zero rest length).\n"
                   "More: tauter strings, less stretch; very high values need a smaller dt."}),
    LAHAUT_KEY("strings", "damping", strings.damping, "1/s", kNonNegative)
        .in_panel({"Strings", "damping", 0.0, 50.0, "%.3g", false,
                   "Damping of the string particles per unit mass, F = -damping m v.\nMore: "
                   "strings stop swinging sooner."}),
    LAHAUT_KEY("strings", "particle_mass", strings.particle_mass, "M", kPositive),
    LAHAUT_KEY("strings", "anchor_spread", strings.anchor_spread, "L", kNonNegative),
    LAHAUT_KEY("strings", "sleep_speed", strings.sleep_speed, "L/s", kNonNegative)
        .in_panel({"Strings", "sleep speed", 0.0, 0.1, "%.4f", false,
                   "Custom backend: a string whose particles all move slower than this (and older\n"
                   "than the sleep age) collapses to its two ends until something wakes it."}),
    LAHAUT_KEY("strings", "sleep_age", strings.sleep_age, "s", kNonNegative)
        .in_panel({"Strings", "sleep age", 0.0, 20.0, "%.1f s", false,
                   "Custom backend: a string sleeps only once awake this long."}),
    LAHAUT_KEY("strings", "mass", strings.mass, "M", kNonNegative)
        .in_panel({"Strings", "mass", 0.0, 1.0, "%.3g", false,
                   "What a whole string weighs on its balloon (and through the tether on the\n"
                   "house). More: a lower canopy and a lower flight."}),
    LAHAUT_KEY("strings", "drag", strings.drag, "M/s", kNonNegative)
        .in_panel({"Strings", "drag", 0.0, 2.0, "%.3g", false,
                   "Air drag on a whole string, F = -drag (v - wind), taken at its balloon."}),
    LAHAUT_KEY("strings", "radius", strings.radius, "L", kPositive),
    LAHAUT_KEY("strings", "collide", strings.collide, "-"),

    // Not live, no slider: neither backend reads rho0 (lift and buoyancy are given at ground
    // density and only rho(y)/rho0 enters), so a slider of it moved nothing (live_keys_test).
    LAHAUT_KEY("air", "density", air.density, "M/L^3", kPositive),
    LAHAUT_KEY("air", "scale_height", air.scale_height, "L", kNonNegative)
        .in_panel({"Air", "scale height", 0.0, 100.0, "%.3g", false,
                   "Height over which the air thins by e: rho(y) = rho0 exp(-y / H).\n"
                   "Higher: the house climbs higher. 0: uniform air (no ceiling)."}),
    LAHAUT_KEY("air", "wind", air.wind, "L/s")
        .in_panel({"Air", "wind", -10.0, 10.0, "%.2f", false,
                   "Wind velocity: x east, y up (an updraft or a downdraft), z towards the default\n"
                   "camera. Drags the house, the balloons and the curtains."}),
    // Gusts (physics/air_gusts.hpp): the amplitude is live; the scales act at the next build.
    LAHAUT_KEY("air", "gusts", air.gusts, "L/s", kNonNegative)
        .in_panel({"Air", "gusts", 0.0, 3.0, "%.2f", false,
                   "Rms speed of the gusts: smooth, divergence-free curl noise drawn from the\n"
                   "scene's seed, added to the wind on the balloons and the curtains. 0: none."}),
    LAHAUT_KEY("air", "gust_length", air.gust_length, "L", kPositive),
    LAHAUT_KEY("air", "gust_time", air.gust_time, "s", kPositive),

    LAHAUT_KEY("curtains", "count", curtains.count, "-", kNonNegative),
    // rows and cols must be >= 2 only when there are curtains: checked in validate_scene.
    LAHAUT_KEY("curtains", "rows", curtains.rows, "-"),
    LAHAUT_KEY("curtains", "cols", curtains.cols, "-"),
    LAHAUT_KEY("curtains", "width", curtains.width, "L", kPositive),
    LAHAUT_KEY("curtains", "height", curtains.height, "L", kPositive),
    LAHAUT_KEY("curtains", "particle_mass", curtains.particle_mass, "M", kPositive),
    LAHAUT_KEY("curtains", "stiffness", curtains.stiffness, "F/L", kNonNegative)
        .in_panel({"Curtains", "stiffness", 1.0, 5000.0, "%.4g", true,
                   "Structural springs of the cloth (neighbours along rows and columns).\nMore: "
                   "the cloth stretches less."}),
    LAHAUT_KEY("curtains", "shear_stiffness", curtains.shear_stiffness, "F/L", kNonNegative)
        .in_panel({"Curtains", "shear", 0.0, 5000.0, "%.4g", false,
                   "Diagonal springs: how much the cloth resists shearing."}),
    LAHAUT_KEY("curtains", "bend_stiffness", curtains.bend_stiffness, "F/L", kNonNegative)
        .in_panel({"Curtains", "bend", 0.0, 5000.0, "%.4g", false,
                   "Springs to neighbours two away: how much the cloth resists folding."}),
    LAHAUT_KEY("curtains", "damping", curtains.damping, "M/s", kNonNegative)
        .in_panel({"Curtains", "damping", 0.0, 3.0, "%.3g", false,
                   "Air friction on each cloth particle, F = -mu v.\nMore: the curtains settle "
                   "sooner and flutter less."}),
    LAHAUT_KEY("curtains", "wind_scale", curtains.wind_scale, "-")
        .in_panel({"Curtains", "wind scale", 0.0, 5.0, "%.2f", false,
                   "Scales the wind pressure S (w.n) n on the cloth, w = wind - house velocity."}),
    LAHAUT_KEY("curtains", "gravity", curtains.gravity, "L/s^2")
        .in_panel({"Curtains", "gravity", 0.0, 20.0, "%.2f", false,
                   "The curtains' own gravity (the original's 9.81): more, they hang straighter."}),
    LAHAUT_KEY("curtains", "max_substep", curtains.max_substep, "s", kPositive),
    LAHAUT_KEY("curtains", "rods", curtains.rods, "L"),
    // One [width, height] per rod; [] = all width x height. No panel: a list of a scene's own
    // length has no fixed rows of sliders, and the curtains are sized at the build (not live).
    // Past kMaxCurtainSide a value is a typo, not a curtain.
    LAHAUT_KEY("curtains", "sizes", curtains.sizes, "L", Range{0.0, kMaxCurtainSide, true, false}),

    LAHAUT_KEY("thrust", "per_event", thrust.per_event, "F", kNonNegative)
        .in_panel({"Thrust", "per event", 0.0, 2.0, "%.2f", false,
                   "Force each arrow key press (or key repeat) adds along its axis."}),
    LAHAUT_KEY("thrust", "max", thrust.max, "F", kNonNegative)
        .in_panel({"Thrust", "cap", 0.0, 10.0, "%.2f", false, "Largest motor force per axis (x and z)."}),

    LAHAUT_KEY("ground", "height", ground.height, "L"),
    LAHAUT_KEY("ground", "friction", ground.friction, "-", kNonNegative)
        .in_panel({"House", "ground friction", 0.0, 2.0, "%.2f", false,
                   "Coulomb friction of the house on the ground: more, it slides less when the\n"
                   "motor or the wind pushes it along the lawn."}),
    LAHAUT_KEY("ground", "size", ground.size, "L", kPositive),

    LAHAUT_KEY("birds", "count", birds.count, "-", closed(0, 100000))
        .in_panel({"Flock", "birds", 0.0, 2000.0, "%d", true,
                   "Birds in the flock (--birds N on the command line). Changing it re-spawns "
                   "the flock."}),

    // The flock ([flock]): FlockSpec, flock_exhaust_spec.hpp, where each is explained. Live keys
    // go to the running flock (anim::Flock::set_params); the spawn keys (centre, radius, speed,
    // flap jitter, scale_with_count) and the abrupt-turn metric's act when the flock is spawned.
    LAHAUT_KEY("flock", "centre", flock.centre, "L"),
    LAHAUT_KEY("flock", "spawn_radius", flock.spawn_radius, "L", kNonNegative),
    LAHAUT_KEY("flock", "scale_with_count", flock.scale_with_count, "-"),
    LAHAUT_KEY("flock", "initial_speed", flock.initial_speed, "L/s", kNonNegative),
    LAHAUT_KEY("flock", "max_speed", flock.max_speed, "L/s", kPositive)
        .in_panel({"Flock", "max speed", 0.5, 20.0, "%.2f", false,
                   "Speed limit of the birds (the original's 5)."}),
    LAHAUT_KEY("flock", "min_speed", flock.min_speed, "L/s", kNonNegative)
        .in_panel({"Flock", "min speed", 0.0, 10.0, "%.2f", false,
                   "Birds keep flying at least this fast (no hovering)."}),
    LAHAUT_KEY("flock", "cohesion", flock.cohesion, "1/s^2", kNonNegative)
        .in_panel({"Flock", "cohesion", 0.0, 2.0, "%.3g", false,
                   "Pull toward the flock's centre (lambda * (centre - p)).\nMore: a tighter flock."}),
    LAHAUT_KEY("flock", "separation", flock.separation, "1/s^2", kNonNegative)
        .in_panel({"Flock", "separation", 0.0, 10.0, "%.3g", false,
                   "Push away from neighbours closer than the separation radius."}),
    LAHAUT_KEY("flock", "separation_radius", flock.separation_radius, "L", kPositive)
        .in_panel({"Flock", "separation radius", 0.2, 8.0, "%.2f", false,
                   "delta: neighbours closer than this push each other away (the original's 2 to 5)."}),
    LAHAUT_KEY("flock", "far_weight", flock.far_weight, "-", kUnit)
        .in_panel({"Flock", "far weight", 0.0, 1.0, "%.2f", false,
                   "Weight of neighbours beyond delta in the alignment (the original's 0.25)."}),
    LAHAUT_KEY("flock", "neighbour_radius", flock.neighbour_radius, "L", kPositive)
        .in_panel({"Flock", "neighbour radius", 1.0, 20.0, "%.2f", false,
                   "Birds farther than this are not neighbours (alignment fades to 0 here)."}),
    LAHAUT_KEY("flock", "max_neighbours", flock.max_neighbours, "-", at_least(1)).make_live(),
    LAHAUT_KEY("flock", "alignment", flock.alignment, "1/s", kNonNegative)
        .in_panel({"Flock", "alignment", 0.0, 3.0, "%.3g", false,
                   "Steer toward the neighbours' mean velocity: the flock flies as one."}),
    LAHAUT_KEY("flock", "house_attraction", flock.house_attraction, "L/s^2", kNonNegative)
        .in_panel({"Flock", "house attraction", 0.0, 5.0, "%.3g", false,
                   "(log(d/dc) + (d/dc)^2) toward the house: pulls from afar, pushes closer than dc."}),
    LAHAUT_KEY("flock", "house_distance", flock.house_distance, "L", kPositive)
        .in_panel({"Flock", "house distance", 1.0, 30.0, "%.2f", false,
                   "dc: the distance to the house the birds settle around."}),
    LAHAUT_KEY("flock", "house_min_distance", flock.house_min_distance, "L", kPositive).make_live(),
    LAHAUT_KEY("flock", "house_alignment", flock.house_alignment, "1/s", kNonNegative)
        .in_panel({"Flock", "house alignment", 0.0, 3.0, "%.3g", false,
                   "Steer toward the house's velocity: the flock keeps up with it."}),
    LAHAUT_KEY("flock", "ground_repulsion", flock.ground_repulsion, "L^2/s^2", kNonNegative)
        .in_panel({"Flock", "ground repulsion", 0.0, 10.0, "%.3g", false,
                   "lambda / height, upward: keeps the birds off the lawn."}),
    LAHAUT_KEY("flock", "ground_min_height", flock.ground_min_height, "L", kPositive).make_live(),
    LAHAUT_KEY("flock", "flap_speed", flock.flap_speed, "1/s", kNonNegative)
        .in_panel({"Flock", "flap speed", 0.0, 10.0, "%.2f /s", false,
                   "Wing beats per second (the original's t = 2 time)."}),
    LAHAUT_KEY("flock", "flap_speed_jitter", flock.flap_speed_jitter, "-", kUnit),
    LAHAUT_KEY("flock", "flap_extrapolation", flock.flap_extrapolation, "-", kNonNegative)
        .in_panel({"Flock", "extrapolation", 0.0, 1.5, "%.2f", false,
                   "e: the blend weight runs from -e to 1 + e, past both wing shapes\n(a wider beat; "
                   "the original's 0.5)."}),
    LAHAUT_KEY("flock", "draw_scale", flock.draw_scale, "L", kPositive)
        .in_panel({"Flock", "bird size", 0.05, 3.0, "%.2f", false,
                   "Drawn size of a bird (the mesh's wingspan is about 1)."}),
    LAHAUT_KEY("flock", "steer_to_avoid", flock.steer_to_avoid, "-")
        .in_panel({"Flock", "steer to avoid", 0.0, 1.0, "", false,
                   "Look ahead along the velocity and steer sideways around the house, the canopy\n"
                   "and the ground. Off: the birds only feel the repulsive pushes."}),
    LAHAUT_KEY("flock", "avoid_distance", flock.avoid_distance, "L", kPositive)
        .in_panel({"Flock", "avoid distance", 0.5, 20.0, "%.2f", false,
                   "How far ahead along its velocity a bird looks for obstacles."}),
    LAHAUT_KEY("flock", "avoid_weight", flock.avoid_weight, "L/s^2", kNonNegative)
        .in_panel({"Flock", "avoid weight", 0.0, 40.0, "%.3g", false,
                   "Steer-to-avoid: sideways steering around the house, the canopy and the ground."}),
    LAHAUT_KEY("flock", "avoid_margin", flock.avoid_margin, "L", kNonNegative)
        .in_panel({"Flock", "avoid margin", 0.0, 3.0, "%.2f", false,
                   "Obstacles are inflated by this for steer-to-avoid."}),
    LAHAUT_KEY("flock", "ground_avoid_height", flock.ground_avoid_height, "L", kNonNegative).make_live(),
    LAHAUT_KEY("flock", "canopy_cell", flock.canopy_cell, "L", kPositive).make_live(),
    LAHAUT_KEY("flock", "bird_radius", flock.bird_radius, "L", kNonNegative).make_live(),
    LAHAUT_KEY("flock", "ground_clearance", flock.ground_clearance, "L", kNonNegative).make_live(),
    LAHAUT_KEY("flock", "bank_gravity", flock.bank_gravity, "L/s^2", kPositive).make_live(),
    LAHAUT_KEY("flock", "bank_smoothing", flock.bank_smoothing, "s", kNonNegative).make_live(),
    LAHAUT_KEY("flock", "max_bank", flock.max_bank, "rad", closed(0.0, 1.5707964))
        .in_panel({"Flock", "bank", 0.0, 1.5, "%.2f rad", false, "Largest bank angle into turns."}),
    LAHAUT_KEY("flock", "abrupt_angle", flock.abrupt_angle, "rad", closed(0.0, 3.1415927)),
    LAHAUT_KEY("flock", "abrupt_window", flock.abrupt_window, "s", kPositive),
    LAHAUT_KEY("flock", "heading_sample", flock.heading_sample, "s", kPositive),

    // The exhaust ([exhaust]): ExhaustSpec (flock_exhaust_spec.hpp) and the pipes' layout
    // (PipeLayout, scene_spec.hpp). The layout acts when the exhaust is built.
    LAHAUT_KEY("exhaust", "pipes", exhaust_pipes.at, "L"),
    LAHAUT_KEY("exhaust", "pipe_radius", exhaust_pipes.radius, "L", kPositive),
    LAHAUT_KEY("exhaust", "pipe_length", exhaust_pipes.length, "L", kPositive),
    LAHAUT_KEY("exhaust", "smoke_period", exhaust.smoke_period, "s", kPositive)
        .in_panel({"Exhaust", "smoke period", 0.1, 5.0, "%.2f s", false,
                   "Idle: one smoke puff per pipe every this many seconds (the original's 1 s)."}),
    LAHAUT_KEY("exhaust", "smoke_per_puff", exhaust.smoke_per_puff, "-", closed(0, 10000)).make_live(),
    LAHAUT_KEY("exhaust", "smoke_lifetime", exhaust.smoke_lifetime, "s", kPositive)
        .in_panel({"Exhaust", "smoke lifetime", 0.2, 10.0, "%.2f s", false,
                   "How long a smoke puff lives, growing and fading."}),
    LAHAUT_KEY("exhaust", "smoke_speed", exhaust.smoke_speed, "L/s", kNonNegative).make_live(),
    LAHAUT_KEY("exhaust", "smoke_rise", exhaust.smoke_rise, "L/s")
        .in_panel({"Exhaust", "smoke rise", 0.0, 3.0, "%.2f", false,
                   "The smoke relaxes toward rising at this speed."}),
    LAHAUT_KEY("exhaust", "smoke_drag", exhaust.smoke_drag, "1/s", kNonNegative).make_live(),
    LAHAUT_KEY("exhaust", "smoke_spread", exhaust.smoke_spread, "L/s", kNonNegative).make_live(),
    LAHAUT_KEY("exhaust", "smoke_size0", exhaust.smoke_size0, "L", kNonNegative).make_live(),
    LAHAUT_KEY("exhaust", "smoke_size1", exhaust.smoke_size1, "L", kNonNegative)
        .in_panel({"Exhaust", "smoke size", 0.05, 3.0, "%.2f", false,
                   "Side of a smoke billboard when it dies (it is born small)."}),
    LAHAUT_KEY("exhaust", "smoke_alpha", exhaust.smoke_alpha, "-", kUnit)
        .in_panel({"Exhaust", "smoke alpha", 0.0, 1.0, "%.2f", false,
                   "Opacity of a fresh smoke billboard (the original's 0.5)."}),
    LAHAUT_KEY("exhaust", "smoke_color", exhaust.smoke_color, "linear RGB", kUnit, true).make_live(),
    LAHAUT_KEY("exhaust", "bulge_speed", exhaust.bulge_speed, "1/s", kPositive)
        .in_panel({"Exhaust", "bulge speed", 0.2, 10.0, "%.2f", false,
                   "c: pipe lengths per second the bulge travels."}),
    LAHAUT_KEY("exhaust", "bulge_width", exhaust.bulge_width, "-", kPositive)
        .in_panel({"Exhaust", "bulge width", 0.02, 0.5, "%.2f", false,
                   "w: the Gaussian bulge's width, in pipe lengths."}),
    LAHAUT_KEY("exhaust", "bulge_amplitude", exhaust.bulge_amplitude, "-", kNonNegative)
        .in_panel({"Exhaust", "bulge amplitude", 0.0, 2.0, "%.2f", false,
                   "A: the radius swells by 1 + A at the travelling bulge's peak."}),
    LAHAUT_KEY("exhaust", "bell_time", exhaust.bell_time, "s", kPositive)
        .in_panel({"Exhaust", "bell time", 0.05, 2.0, "%.2f s", false,
                   "Seconds the bell takes to open (and to close)."}),
    LAHAUT_KEY("exhaust", "bell_flare", exhaust.bell_flare, "-", kNonNegative)
        .in_panel({"Exhaust", "bell flare", 0.0, 5.0, "%.2f", false,
                   "Boost: the mouth's radius grows to r0 (1 + flare) when the bell is open."}),
    LAHAUT_KEY("exhaust", "bell_start", exhaust.bell_start, "-", Range{0.0, 1.0, false, true}).make_live(),
    LAHAUT_KEY("exhaust", "bell_power", exhaust.bell_power, "-", kPositive).make_live(),
    LAHAUT_KEY("exhaust", "flame_rate", exhaust.flame_rate, "1/s", kNonNegative)
        .in_panel({"Exhaust", "flame rate", 0.0, 300.0, "%.0f /s", false,
                   "Flames per pipe per second with the bell open."}),
    LAHAUT_KEY("exhaust", "flame_cone", exhaust.flame_cone, "rad", closed(0.0, 3.1415927))
        .in_panel({"Exhaust", "flame cone", 0.0, 1.2, "%.2f rad", false,
                   "Half-angle of the random cone the flames shoot in."}),
    LAHAUT_KEY("exhaust", "flame_speed", exhaust.flame_speed, "L/s", kNonNegative)
        .in_panel({"Exhaust", "flame speed", 0.0, 15.0, "%.2f", false,
                   "Speed of the flames out of the mouth."}),
    LAHAUT_KEY("exhaust", "flame_drag", exhaust.flame_drag, "1/s", kNonNegative).make_live(),
    LAHAUT_KEY("exhaust", "flame_lifetime", exhaust.flame_lifetime, "s", kPositive)
        .in_panel({"Exhaust", "flame lifetime", 0.05, 2.0, "%.2f s", false,
                   "How long a flame lives (shorter than smoke)."}),
    LAHAUT_KEY("exhaust", "flame_size0", exhaust.flame_size0, "L", kNonNegative).make_live(),
    LAHAUT_KEY("exhaust", "flame_size1", exhaust.flame_size1, "L", kNonNegative)
        .in_panel({"Exhaust", "flame size", 0.02, 1.5, "%.2f", false,
                   "Side of a flame billboard when it dies."}),
    LAHAUT_KEY("exhaust", "flame_alpha", exhaust.flame_alpha, "-", kUnit).make_live(),
    LAHAUT_KEY("exhaust", "flame_core", exhaust.flame_core, "linear RGB", kUnit, true).make_live(),
    LAHAUT_KEY("exhaust", "flame_edge", exhaust.flame_edge, "linear RGB", kUnit, true).make_live(),
    LAHAUT_KEY("exhaust", "lifetime_jitter", exhaust.lifetime_jitter, "-", kUnit).make_live(),
    LAHAUT_KEY("exhaust", "inherit_velocity", exhaust.inherit_velocity, "-", kNonNegative).make_live(),
    LAHAUT_KEY("exhaust", "max_particles", exhaust.max_particles, "-", closed(0, 1000000)).make_live(),

    LAHAUT_KEY("meshes", "house", meshes.house, "-"),
    LAHAUT_KEY("meshes", "balloon", meshes.balloon, "-"),
    LAHAUT_KEY("meshes", "bird_up", meshes.bird_up, "-"),
    LAHAUT_KEY("meshes", "bird_down", meshes.bird_down, "-"),

    // A house mesh's shape in the physics (app/sim/house_mesh_fit.cpp, docs/assets.md).
    LAHAUT_KEY("house", "hull", house.hull, "L"),
    LAHAUT_KEY("house", "chimney_in_mesh", house.chimney_in_mesh, "-"),
    LAHAUT_KEY("house", "chimney_node", house.chimney_node, "-"),
    LAHAUT_KEY("curtains", "rods_in_mesh", curtains.rods_in_mesh, "-"),

    // The art-directed canopy ([canopy], CanopySpec; docs/canopy.md). Not live: the shape is laid
    // out at the build, and hold acts only with a shape (a live slider of it would move nothing
    // on the scenes without one).
    LAHAUT_KEY("canopy", "shape", canopy.shape, "-"),
    LAHAUT_KEY("canopy", "size", canopy.size, "L", kPositive),
    LAHAUT_KEY("canopy", "offset", canopy.offset, "L"),
    LAHAUT_KEY("canopy", "hold", canopy.hold, "F/L", kNonNegative),
    LAHAUT_KEY("canopy", "size_by_height", canopy.size_by_height, "-", closed(0.0, 4.0)),
};

#undef LAHAUT_KEY

std::string range_number(double v) { return format_double(v); }

template <class T>
bool same(const T& a, const T& b) {
  return a == b;
}
// NaN == NaN here, so that a spec always equals itself.
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
bool same(float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }
bool same(const glm::vec3& a, const glm::vec3& b) {
  return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}
bool same(const Vec3& a, const Vec3& b) {
  return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}
bool same(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}
bool same(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!same(a[i].x, b[i].x) || !same(a[i].y, b[i].y)) return false;
  return true;
}

}  // namespace

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && !has_hi) return std::string(lo_open ? "> " : ">= ") + range_number(lo);
  if (!has_lo && has_hi) return std::string(hi_open ? "< " : "<= ") + range_number(hi);
  if (!has_lo && !has_hi) return "finite";
  return std::string("in ") + (lo_open ? "(" : "[") + range_number(lo) + ", " + range_number(hi) +
         (hi_open ? ")" : "]");
}

Kind Key::kind() const {
  switch (ref.index()) {
    case 0:
      return Kind::Float;
    case 1:
      return Kind::Int;
    case 2:
      return Kind::Seed;
    case 3:
      return Kind::Bool;
    case 4:
      return Kind::String;
    case 5:
      return Kind::Vec3;
    case 7:
      return Kind::Float;
    case 8:
      return palette ? Kind::Colour : Kind::Vec3;
    case 9:
      return Kind::SizeList;
    default:
      return palette ? Kind::Palette : Kind::Vec3List;
  }
}

std::string Key::default_text() const { return value_text(*this, SceneSpec{}); }

void copy_live(const SceneSpec& from, SceneSpec& to) {
  for (const auto& k : kTable) {
    if (!k.live) continue;
    std::visit([&](auto get) { get(to) = get(const_cast<SceneSpec&>(from)); }, k.ref);
  }
}

std::string Key::full_name() const {
  return table.empty() ? std::string(name) : std::string(table) + "." + std::string(name);
}

std::string_view Key::type_name() const {
  switch (kind()) {
    case Kind::Float:
      return "float";
    case Kind::Int:
      return "integer";
    case Kind::Seed:
      return "integer";
    case Kind::Bool:
      return "boolean";
    case Kind::String:
      return "string";
    case Kind::Vec3:
      return "[x, y, z]";
    case Kind::Vec3List:
      return "array of [x, y, z]";
    case Kind::Palette:
      return "array of colours";
    case Kind::Colour:
      return "colour";
    case Kind::SizeList:
      return "array of [w, h]";
  }
  return "?";
}

const std::vector<Key>& table() { return kTable; }

const std::vector<std::string_view>& table_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const auto& k : kTable)
      if (!k.table.empty() && std::find(out.begin(), out.end(), k.table) == out.end()) out.push_back(k.table);
    return out;
  }();
  return names;
}

const Key* find(std::string_view table_name, std::string_view name) {
  for (const auto& k : kTable)
    if (k.table == table_name && k.name == name) return &k;
  return nullptr;
}

std::string format_float(float v) {
  if (!std::isfinite(v)) return format_double(v);
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  return std::string(buf, end);
}

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  return std::string(buf, end);
}

}  // namespace lahaut::scene_keys

namespace lahaut {

bool scene_equal(const SceneSpec& a, const SceneSpec& b, std::string* first_difference) {
  for (const auto& key : scene_keys::table()) {
    const bool eq = key.visit_pair(
        a, b, [](const auto& va, const auto& vb) { return scene_keys::same(va, vb); });
    if (!eq) {
      if (first_difference) *first_difference = key.full_name();
      return false;
    }
  }
  return true;
}

}  // namespace lahaut
