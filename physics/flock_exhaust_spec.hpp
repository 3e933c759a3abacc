// FlockSpec and ExhaustSpec: the plain parameters of the animation layer (the flock of birds
// and the exhaust pipes), kept here beside the scene spec so that a scene holds them
// (SceneSpec::flock, SceneSpec::exhaust: the [flock] and [exhaust] tables of a scene file) while
// physics still knows nothing of anim/. The anim library takes these very structs
// (anim/anim_spec.hpp names them anim::FlockSpec and anim::ExhaustSpec).
//
// Why the structs moved down rather than SceneSpec getting its own copies for anim to map from:
// each parameter is then declared once, with its default and its comment, and the scene key
// table points straight at it; a mirror in physics would declare every field twice and need a
// mapping to keep in step. The few fields a scene does not set from its file (count, seed,
// threads, pipes: derived from birds.count, the scene's seed and exhaust_pipes by
// anim_spec_for_scene, app/sim) stay here as the anim library's inputs.
//
// Defaults are the original project's values where it had them (docs/SEED_NOTES.md); the
// others are ours and say so. Units are the scene's (the original's scene units, y up). The
// scene's own defaults for the exhaust are at house scale (scene_spec.hpp, house_exhaust()).
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace lahaut {

struct FlockSpec {
  int count = 20;                       // the original's 20 birds (a scene: birds.count)
  // Where they start (the original's centre). In a SceneSpec (the key flock.centre) it is
  // relative to the house's start position; anim_spec_for_scene makes it world.
  glm::vec3 centre{0.0f, 10.0f, 0.0f};
  float spawn_radius = 4.0f;            // start in a ball this big
  // Ours: beyond the original's 20 birds, spawn_radius and house_distance grow as
  // cbrt(count / 20), so the shell the birds settle on has room for all of them at the same
  // spacing (without it 10,000 birds crush into a ball around the house).
  bool scale_with_count = true;
  float initial_speed = 2.0f;
  float max_speed = 5.0f;  // the original's speed limit
  float min_speed = 2.5f;  // ours: birds keep flying (the original had none and its
                           // birds sometimes hovered and flipped around)

  // Boids (Reynolds 1987) with the original's weights.
  float cohesion = 0.2f;           // lambda * (flock centre - p), the real centre
  float separation = 2.0f;         // lambda * sum over d < delta of (delta - d) * unit(p - p_j)
  float separation_radius = 3.0f;  // delta, the original's "close" (2 to 5 there)
  // Alignment weights: 1 closer than delta, far_weight (the original's 0.25) beyond, fading
  // smoothly to 0 at neighbour_radius (ours, so the search stays local).
  float far_weight = 0.25f;
  float neighbour_radius = 6.0f;
  float max_neighbours = 48.0f;     // ours: where more birds than this would be expected within
                                    // neighbour_radius, it shrinks (not below 1.1 delta) to keep
                                    // about this many (flocking birds heed a number of neighbours,
                                    // not a distance; it keeps 10,000 birds affordable)
  float alignment = 0.5f;           // lambda * sum w (v_j - v) / max(1, sum w)
  float house_attraction = 1.0f;    // lambda * (log(d/dc) + (d/dc)^2) * u, u toward the house
  float house_distance = 6.0f;      // dc
  float house_min_distance = 0.3f;  // d is clamped here so log() stays finite
  float house_alignment = 0.5f;     // lambda * (v_house - v)
  float ground_repulsion = 1.0f;    // lambda / height, upward
  float ground_min_height = 0.1f;   // height is clamped here

  // Wing beat: alpha(t) = -e + (1 + 2e) |2 (frac(speed t + phase)^3 - 0.5)|.
  float flap_speed = 2.0f;          // the original's t = 2 * time
  float flap_speed_jitter = 0.1f;   // ours: each bird flaps at speed * U(1 - j, 1 + j)
  float flap_extrapolation = 0.5f;  // e
  float draw_scale = 0.55f;         // ours: the drawn bird's size (the mesh's wingspan is about 1)

  // Steer-to-avoid (the original's own next step): look ahead along the velocity and steer
  // sideways around the house, the balloon canopy and the ground. With it on, the repulsive
  // pushes (house closer than its zero, ground) keep only their part across the velocity.
  bool steer_to_avoid = true;
  float avoid_distance = 6.0f;       // look-ahead along the velocity
  float avoid_weight = 12.0f;        // lateral acceleration at full urgency and full speed
  float avoid_margin = 0.6f;         // obstacles are inflated by this
  float ground_avoid_height = 1.0f;  // the ground is seen this far above itself
  float canopy_cell = 1.5f;          // balloons are bounded by cells of this size

  // Hard constraints, applied last.
  float bird_radius = 0.15f;       // the house box is inflated by this
  float ground_clearance = 0.05f;  // lowest height above the ground

  // Facing and banking: the bird's up leans into the lateral acceleration.
  float bank_gravity = 6.0f;    // bank = atan(a_lateral / bank_gravity)
  float bank_smoothing = 0.2f;  // seconds, low-pass on the lateral acceleration
  float max_bank = 1.2f;        // radians

  // Abrupt-turn metric: a heading change above abrupt_angle within abrupt_window counts once.
  float abrupt_angle = 1.5707964f;  // 90 degrees
  float abrupt_window = 0.5f;
  float heading_sample = 0.05f;  // headings are sampled this often (once a step at most, so
                                 // the window holds window / sample samples: keep dt <= this)

  int threads = 0;  // force pass of flocks of 2048+ birds: 0 all cores, 1 serial
  uint64_t seed = 1;
};

// One exhaust pipe, in the house frame (the house translates and does not rotate).
struct PipeSpec {
  glm::vec3 base{0.0f};                    // where the pipe leaves the wall (s = 0)
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit, from the base to the mouth (s = 1)
  float radius = 0.04f;                    // the original's 0.4 scaled by 0.1
  float length = 0.15f;                    // the original's 1.5 scaled by 0.1
  float phase = 0.0f;                      // offset of its puff schedule, fraction of a period
};

struct ExhaustSpec {
  // Two pipes low on the back wall (z = -1.5 for the default 4.4 x 2.4 x 3.0 house), pointing back.
  std::vector<PipeSpec> pipes{{{-1.2f, 0.35f, -1.5f}, {0.0f, 0.0f, -1.0f}, 0.04f, 0.15f, 0.0f},
                              {{1.2f, 0.35f, -1.5f}, {0.0f, 0.0f, -1.0f}, 0.04f, 0.15f, 0.5f}};

  // Idle: one puff per pipe every period (the original's 1 s). A bulge enters the pipe, travels
  // to the mouth and the puff leaves when the bulge's peak reaches it.
  float smoke_period = 1.0f;
  int smoke_per_puff = 4;  // billboards per puff
  float smoke_lifetime = 2.5f;
  float smoke_speed = 0.6f;    // out of the mouth, relative to the house
  float smoke_rise = 0.45f;    // the smoke relaxes toward rising at this speed ...
  float smoke_drag = 1.5f;     // ... at this rate (1/s)
  float smoke_spread = 0.12f;  // random velocity jitter
  float smoke_size0 = 0.05f;   // billboard side at birth ...
  float smoke_size1 = 0.45f;   // ... and at death
  float smoke_alpha = 0.5f;    // the original's billboard alpha
  glm::vec3 smoke_color{0.58f, 0.58f, 0.60f};

  // Bulge: r(s, t) = r0 (1 + A exp(-(s - c (t - t_puff))^2 / (2 w^2))), s in [0, 1] along the pipe.
  float bulge_speed = 2.5f;      // c, pipe lengths per second
  float bulge_width = 0.12f;     // w, in pipe lengths
  float bulge_amplitude = 0.4f;  // A

  // Boost: the mouth opens into a bell over bell_time (closes as fast) and flames shoot out.
  float bell_time = 0.4f;
  float bell_flare = 2.0f;   // mouth radius grows to r0 (1 + flare) when fully open
  float bell_start = 0.4f;   // the flare begins at this s ...
  float bell_power = 2.5f;   // ... and grows as ((s - start) / (1 - start))^power
  float flame_rate = 60.0f;  // per pipe per second, fully open (a third when closed)
  float flame_cone = 0.35f;  // half-angle around the pipe axis, radians (20 degrees)
  float flame_speed = 3.0f;
  float flame_drag = 2.0f;       // 1/s
  float flame_lifetime = 0.35f;  // shorter than smoke
  float flame_size0 = 0.04f;
  float flame_size1 = 0.16f;
  float flame_alpha = 0.7f;
  glm::vec3 flame_core{1.0f, 0.92f, 0.35f};  // on the axis: hot yellow
  glm::vec3 flame_edge{1.0f, 0.42f, 0.06f};  // at the cone's edge: orange

  float lifetime_jitter = 0.2f;   // each particle lives lifetime * U(1 - j, 1)
  float inherit_velocity = 1.0f;  // particles take this share of the house's velocity
  int max_particles = 4096;       // emission stops at this many live particles
  uint64_t seed = 7;
};

}  // namespace lahaut
