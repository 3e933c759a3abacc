// SceneSpec: the plain data that describes a scene. Both backends build from it;
// named builders (physics/scenes) and TOML files (scene_toml) produce it.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "flock_exhaust_spec.hpp"

namespace lahaut {

using Vec3 = glm::dvec3;
using Vec2 = glm::dvec2;

struct GroundSpec {
  double height = 0.0;    // y of the ground plane
  double friction = 0.8;  // Coulomb friction of the house on the ground
  double size = 80.0;     // side of the (square) ground slab, for drawing and Bullet's box
};

// The house is a box that translates (no rotation, like the original). Its position is
// the centre of its base; everything attached to it is given in its frame.
struct HouseSpec {
  double mass = 10.0;
  Vec3 size{4.4, 2.4, 3.0};       // box collider: width (x), wall height (y), depth (z)
  Vec3 position{0.0, 0.0, 0.0};   // centre of the base, world
  Vec3 chimney{-0.4, 2.9, 0.8};   // where the strings gather, house frame
  double drag = 1.0;              // linear drag: F = -drag * (v - wind)
  bool fixed = false;             // a fixed house does not move (test scenes)
  bool chimney_in_mesh = false;   // see below
  // From a house mesh (app/sim/house_mesh_fit.cpp fills these from [meshes] house or
  // --house-mesh; the physics sees only numbers). hull: the collider's points, house frame, at
  // most 64, empty for the box of `size` (the mesh's bounds then). chimney_in_mesh: `chimney`
  // is in the mesh's own coordinates (turned into the house frame when the mesh is fitted).
  // chimney_node: the mesh part whose top the strings are tied to (default: one named *chimney*).
  std::vector<Vec3> hull;
  std::string chimney_node;
  // How the balloons lift the house. "tethers": each balloon's buoyancy, weight and drag (and
  // its string's) reach the house through its tether and the house's motion follows from the
  // canopy's. "seed": the original's formula, n * balloons.lift at the house's own altitude,
  // whatever the balloons do (the default, as every default here is the seed's, so that its
  // equilibria stay the original's; the named scenes built on it fly on "tethers").
  std::string lift_model = "seed";
};

struct BalloonSpec {
  int count = 5;                        // balloons attached at the start
  int capacity = 0;                     // most balloons alive at once (0: count + 64)
  double radius = 0.28;                 // radius of the big sphere before scaling
  double scale_min = 1.0;               // per-balloon scale s ~ U(scale_min, scale_max)
  double scale_max = 1.2;
  double small_ratio = 1.0 / 1.2;       // small sphere radius = big radius * small_ratio
  double sphere_offset = 0.22;          // small sphere centre below the big one (scaled by s)
  double mass = 1.0;
  double buoyancy = 5.0;                // upward force on a balloon at ground density
  double lift = 1.0;                    // net lift a tethered balloon gives the house at ground density
  double drag = 0.9;                    // linear drag: F = -drag * (v - wind)
  double restitution = 0.0;             // balloon-balloon normal restitution in [0, 1]
  double spawn_height = 0.5;            // "add" spawns this far above the chimney
  double spawn_speed = 0.8;             // ... with v0 = (s cos t, s, s sin t)
  double free_lifetime = 5.0;           // released balloons leave the simulation after this
  std::vector<Vec3> palette{{0.89, 0.12, 0.14}, {0.98, 0.55, 0.07}, {0.99, 0.86, 0.13},
                            {0.35, 0.75, 0.20}, {0.15, 0.45, 0.85}, {0.62, 0.25, 0.72}};
};

struct StringSpec {
  double length = 4.0;        // tether length from the attachment point to the knot
  double length_jitter = 0.5; // each string adds U(0, jitter)
  // How the lengths are spread over [length, length + jitter]. "uniform": U(0, jitter).
  // "ball": the distance from the anchor of a point drawn uniformly in the ball of diameter
  // jitter whose lowest point is `length` above the anchor, so a canopy packs into that ball.
  std::string length_profile = "uniform";
  int particles = 10;         // particles per string, both ends included
  double stiffness = 300.0;   // spring constant between neighbours (zero rest length)
  double damping = 8.0;       // linear damping per unit mass: F = -damping * m * v
  double particle_mass = 1.0;
  double anchor_spread = 0.0; // attachment points spread uniformly in a disc of this radius
  double sleep_speed = 0.005; // a string whose particles all move slower than this...
  double sleep_age = 2.0;     // ... and that is older than this collapses to its two ends
  // What a whole string weighs on its balloon and the house, and its air drag, F = -drag (v -
  // wind), both taken at the balloon's end (exact for a taut vertical string, whose top carries
  // its whole weight). 0: the original's weightless strings. The particles above only draw it.
  double mass = 0.0;
  double drag = 0.0;
  // The strings' thickness for collisions: each segment between neighbouring particles is a
  // capsule of this radius (a curling ribbon about 5 mm wide on a 28 cm balloon). At most the
  // smallest balloon sphere's radius.
  double radius = 0.01;
  // What the string capsules collide with: "none" (they pass through everything, the
  // original's), "balloons" (the balloons' spheres and the house's box), "all" (and each other).
  std::string collide = "none";
};

// Density falls exponentially with altitude above the ground: rho(y) = rho0 * exp(-y / H).
struct AirSpec {
  double density = 1.0;        // rho0, density at the ground (lift and buoyancy scale with rho/rho0)
  double scale_height = 10.0;  // H; 0 means uniform air
  Vec3 wind{0.0, 0.0, 0.0};    // air velocity, world
  // Gusts (air_gusts.hpp): a divergence-free curl-noise field added to the wind, drawn from the
  // scene's seed. gusts is its rms speed (0: off); gust_length and gust_time its scales.
  double gusts = 0.0;
  double gust_length = 6.0;
  double gust_time = 4.0;
};

struct CurtainSpec {
  int count = 2;
  int rows = 12;                // particles down
  int cols = 12;                // particles across
  double width = 2.0;
  double height = 2.0;
  double particle_mass = 0.1;
  double stiffness = 300.0;        // structural springs
  double shear_stiffness = 300.0;  // diagonal springs
  double bend_stiffness = 300.0;   // springs to neighbours two away
  double damping = 0.3;            // mu: F = -mu * v
  double wind_scale = 1.0;         // scales S (w . n) n, w = air wind - house velocity
  double gravity = 9.81;           // curtains use their own gravity (the original's)
  double max_substep = 0.005;      // semi-implicit Euler step bound
  std::vector<Vec3> rods{{-1.1, 2.3, 1.4}, {1.1, 2.3, 1.4}};  // rod centres, house frame; rods run along x
  bool rods_in_mesh = false;  // `rods` are in the house mesh's own coordinates (see HouseSpec::hull)
  // Per-curtain [width, height], one per rod (a house mesh's windows set them, each its own
  // window's); empty: every curtain is width x height. Every curtain has rows x cols particles.
  std::vector<Vec2> sizes;

  // Curtain i's [width, height] (hung from rods[i % rods.size()]).
  Vec2 size_of(int i) const {
    if (sizes.empty()) return {width, height};
    const size_t n = rods.empty() ? sizes.size() : rods.size();
    return sizes[static_cast<size_t>(i) % std::min(n, sizes.size())];
  }
  // The tallest curtain's height (the divergence watch's bound on the cloth's fall).
  double tallest() const {
    double h = height;
    if (!sizes.empty()) {
      h = 0.0;
      for (const Vec2& s : sizes) h = s.y > h ? s.y : h;
    }
    return h;
  }
};

struct ThrustSpec {
  double per_event = 0.4;  // force added per key event
  double max = 1.2;        // cap per axis (the original: 3 events)
};

// The flock that follows the house (drawn by the animation layer, anim/; no physics). Its
// weights and radii are SceneSpec::flock ([flock]), live in the sandbox.
struct BirdsSpec {
  int count = 20;  // the original's 20 birds; 0: none
};

// The renderer's meshes (any file assimp reads; see docs/assets.md). Empty: the generated asset.
// A relative path in a scene file is resolved against that file's directory when it loads. The
// physics never reads these (a house mesh's shape reaches it as HouseSpec's numbers); `--house-mesh`, `--balloon-mesh` and `--bird-meshes` override them.
struct MeshSpec {
  std::string house;
  std::string balloon;
  std::string bird_up;    // the wings-up and wings-down morph targets: same vertex count and order
  std::string bird_down;
};

// The exhaust pipes on the house's back wall ([exhaust] pipes, pipe_radius, pipe_length): each
// pipe's base is [x, y, dz] in the house frame, dz measured out from the back wall (0: on it;
// the wall follows house.size), pointing straight back; their puffs are spread evenly over the
// smoke period (pipe i of n at phase i / n).
struct PipeLayout {
  std::vector<Vec3> at{{-0.9, 0.4, 0.0}, {0.9, 0.4, 0.0}};
  double radius = 0.07;
  double length = 0.5;
};

// The exhaust at house scale, the scene's default: the anim library's defaults suit the
// original's 0.04 x 0.15 pipe, lost at the house's 4.4 x 2.4 x 3 size, so the smoke and flames
// are sized to the 0.07 x 0.5 pipes of PipeLayout. (These were anim_spec_for_scene's overrides.)
inline ExhaustSpec house_exhaust() {
  ExhaustSpec e;
  e.smoke_size0 = 0.12f;
  e.smoke_size1 = 1.1f;
  e.smoke_lifetime = 3.0f;
  e.smoke_speed = 0.8f;
  e.smoke_per_puff = 8;
  e.smoke_alpha = 0.85f;  // the original's 0.5 fades to nothing on puffs this big
  e.smoke_color = {0.42f, 0.42f, 0.44f};
  e.flame_size0 = 0.14f;
  e.flame_size1 = 0.45f;
  e.flame_rate = 120.0f;
  e.flame_alpha = 0.9f;
  e.flame_speed = 4.0f;
  e.pipes.clear();  // from PipeLayout, by anim_spec_for_scene
  return e;
}

// An art-directed canopy ([canopy], docs/canopy.md): the balloons are laid out to fill a closed
// mesh (`shape`, any file assimp reads), scaled so that its largest extent is `size` and centred
// `offset` above the strings' anchor (house.chimney); `hold` > 0 is the stiffness of a soft
// shaper force that pulls a balloon outside the shape back toward it in flight. The physics reads
// no files: the app loads `shape` into `triangles` (app/sim/canopy_mesh.cpp) before a build.
struct CanopySpec {
  std::string shape;        // empty: no shape, the strings' length profile sets the canopy
  double size = 16.0;       // the shape's largest extent
  Vec3 offset{0.0, 12.0, 0.0};  // centre of the shape's bounds from the anchor, house frame
  double hold = 0.0;        // shaper stiffness, F = hold * (nearest point inside - p); 0: none
  // Balloon scale by height in the canopy (Pixar's smaller bottom balloons): a balloon laid out
  // at height fraction t (0 at the canopy's bottom, 1 at its top) is scaled by r + (1 - r) t, r
  // this ratio, and its buoyancy (and the seed model's lift) follows its volume, (s / s_mean)^3
  // with s_mean = (scale_min + scale_max) / 2 (forces::balloon_lift_factor). 0: off.
  double size_by_height = 0.0;
  // Not a key: the shape's triangles (3 corners each) in the mesh's own coordinates.
  std::vector<Vec3> triangles;
};

struct SceneSpec {
  std::string name = "custom";
  std::string description;
  std::string units = "scene units (the original's)";
  Vec3 gravity{0.0, -0.4, 0.0};
  double dt = 1.0 / 60.0;
  int substeps = 1;
  uint64_t seed = 1;
  GroundSpec ground;
  HouseSpec house;
  BalloonSpec balloons;
  StringSpec strings;
  AirSpec air;
  CurtainSpec curtains;
  ThrustSpec thrust;
  BirdsSpec birds;
  // The animation layer's parameters ([flock], [exhaust]): what the scene file gives of them.
  // flock.count, flock.seed, flock.threads, exhaust.pipes and exhaust.seed are not keys:
  // anim_spec_for_scene (app/sim) derives them from birds.count, seed and exhaust_pipes.
  FlockSpec flock;
  ExhaustSpec exhaust = house_exhaust();
  PipeLayout exhaust_pipes;
  MeshSpec meshes;
  CanopySpec canopy;

  int balloon_capacity() const { return balloons.capacity > 0 ? balloons.capacity : balloons.count + 64; }
};

}  // namespace lahaut
