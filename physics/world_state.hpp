// WorldState: a world's state in plain, backend-neutral numbers, what a hot swap carries from one
// backend to the other (Backend::export_state, Backend::build_from). It holds what the eye sees
// and what the next steps read: the house's pose and velocity, every balloon's pose, velocities,
// its own parameters (sizes, string length, anchor, colour), attached or free and for how long,
// every string's particles, the curtains' particles, the time and step count, and the balloon
// factory's random stream (so an added balloon is the one the other backend would have added).
// What a backend keeps beyond these (Bullet's contact caches, the custom solver's slot order and
// sleeping strings) is not in it: a backend built from a state starts those afresh, so it
// continues from the same positions and velocities, not bit for bit as the exporter would have.
#pragma once

#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <vector>

#include "scene_spec.hpp"
#include "state_io.hpp"

namespace lahaut {

struct BalloonState {
  Vec3 position{0.0};  // big sphere centre, world
  Vec3 velocity{0.0};
  Vec3 angular_velocity{0.0};          // the custom solver turns balloons without one: 0 from it
  glm::dquat orientation{1, 0, 0, 0};  // rotates +y onto the balloon's axis (knot below)
  bool attached = true;
  double free_age = 0.0;  // seconds since release, when free
  // The balloon's own draw from the factory (BalloonInit).
  Vec3 anchor{0.0};  // house frame
  Vec3 color{1.0};
  double radius = 0.0, small_radius = 0.0, offset = 0.0, string_length = 0.0;
  Vec3 axis() const { return orientation * Vec3{0.0, 1.0, 0.0}; }
};

struct WorldState {
  double time = 0.0;
  int64_t steps = 0;
  Vec3 house_position{0.0};  // centre of the base
  Vec3 house_velocity{0.0};
  Vec3 thrust{0.0};  // of the last step, as capped
  std::vector<BalloonState> balloons;  // in the order they were attached
  // Strings: string_points particles per balloon, string i at [i * string_points ..), the first
  // at the anchor, the last at the knot.
  int string_points = 0;
  std::vector<Vec3> string_x, string_v;
  // Curtains: curtain_rows x curtain_cols particles each, curtain c's (r, k) at
  // [(c * rows + r) * cols + k], row 0 on the rod.
  int curtain_count = 0, curtain_rows = 0, curtain_cols = 0;
  std::vector<Vec3> curtain_x, curtain_v;
  uint64_t spawn_rng = 0;  // BalloonFactory::rng_state

  // Balloon i's string with `n` particles: its own when it has n, else resampled along its arc
  // length (positions and velocities alike), so a backend with another particle count takes it.
  void string_of(size_t i, int n, std::vector<Vec3>& x, std::vector<Vec3>& v) const;
  // Whether the arrays agree with the counts (balloons, particles, curtains).
  bool consistent() const;
};

// The state inside a saved backend state (Bullet's replay log starts from one after a swap).
void put_world_state(StateWriter& w, const WorldState& s);
// Throws StateError on bytes that are not one, or whose arrays disagree with their counts.
WorldState get_world_state(StateReader& r);

// The largest distance between corresponding positions of two states of one world: the house,
// every balloon's centre and knot, every string particle (each string compared at the first's
// particle count), every curtain particle. What a hot swap moves things by.
struct StateJump {
  double house = 0.0, balloons = 0.0, knots = 0.0, strings = 0.0, curtains = 0.0;
  double max() const;
};
StateJump state_jump(const WorldState& a, const WorldState& b);

}  // namespace lahaut
