// The flock: boids that follow the house, steer around it, the balloon canopy and the ground,
// face their velocity and bank into turns. Birds are stored as parallel arrays (one per
// attribute) the renderer can upload as they are: position, orientation, flap weight.
#pragma once

#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "anim/anim_spec.hpp"
#include "anim/canopy_bound.hpp"
#include "anim/geometry.hpp"
#include "anim/neighbour_grid.hpp"

namespace lahaut::anim {

// What the flock sees of the world in one step.
struct FlockInputs {
  glm::vec3 house_position{0.0f};  // centre of the base
  glm::vec3 house_velocity{0.0f};
  glm::vec3 house_size{0.0f};        // all zero: a bodiless target (attraction to the point only)
  std::span<const Sphere> balloons;  // obstacles for steer-to-avoid (a coarse bound is built)
  float ground_height = 0.0f;

  bool has_house_body() const {
    return house_size.x > 0.0f && house_size.y > 0.0f && house_size.z > 0.0f;
  }
  // The point the attraction pulls toward: the centre of the house box.
  glm::vec3 house_anchor() const {
    return house_position + glm::vec3(0.0f, 0.5f * house_size.y, 0.0f);
  }
  Box house_box() const {
    const glm::vec3 h(0.5f * house_size.x, 0.0f, 0.5f * house_size.z);
    return {house_position - h, house_position + h + glm::vec3(0.0f, house_size.y, 0.0f)};
  }
};

// Every force on one bird, as the step computes it (tests compare each to its formula).
struct ForceBreakdown {
  glm::vec3 cohesion{0.0f}, separation{0.0f}, alignment{0.0f};
  glm::vec3 house{0.0f}, house_alignment{0.0f}, ground{0.0f}, avoid{0.0f};
  int neighbours = 0;  // neighbours with a non-zero weight
  glm::vec3 total() const {
    return cohesion + separation + alignment + house + house_alignment + ground + avoid;
  }
};

// Figures for `lahaut step --json`.
struct FlockFigures {
  int birds = 0;
  double min_bird_distance = 0.0;       // closest pair (0 with fewer than 2 birds)
  double mean_distance_to_house = 0.0;  // to the centre of the house box
  int birds_below_ground = 0;
  long long abrupt_turns = 0;  // heading change > 90 degrees within 0.5 s, since reset
  int birds_inside_house = 0;  // inside the house box (should stay 0)
};

class Flock {
 public:
  Flock() = default;
  explicit Flock(const FlockSpec& spec, float ground_height = 0.0f) { reset(spec, ground_height); }

  // Spawn spec.count birds (seeded) in a ball around spec.centre, above the ground.
  void reset(const FlockSpec& spec, float ground_height = 0.0f);
  // Change weights, radii and options live; count, centre and seed are ignored.
  void set_params(const FlockSpec& spec);

  void step(float dt, const FlockInputs& in);

  int size() const { return static_cast<int>(pos_.size()); }
  double time() const { return time_; }
  const FlockSpec& spec() const { return spec_; }

  // For the renderer: one instance per bird. The orientation rotates the bird's model frame
  // (+z forward/beak, +y up/back, +x = up x forward, the bird's left) into the world.
  std::span<const glm::vec3> positions() const { return pos_; }
  std::span<const glm::vec3> velocities() const { return vel_; }
  std::span<const glm::quat> orientations() const { return orient_; }
  std::span<const float> flap_weights() const { return flap_; }  // alpha, in [-e, 1 + e]
  glm::mat3 basis(int i) const {
    return glm::mat3_cast(orient_[i]);
  }  // columns x, y (up), z (forward)

  long long abrupt_turns() const { return abrupt_total_; }
  // The last step's neighbour radius (spec's unless the flock was dense, see max_neighbours).
  float neighbour_radius() const { return neighbour_radius_; }
  // dc in use (spec's, grown with the count when scale_with_count).
  float house_distance() const { return house_distance_; }
  std::span<const uint32_t> abrupt_turns_per_bird() const { return abrupt_bird_; }
  // How often the last-resort constraints had to act (a bird reached the house or the ground).
  long long house_contacts() const { return house_contacts_; }
  long long ground_contacts() const { return ground_contacts_; }
  FlockFigures figures(const FlockInputs& in) const;
  uint64_t state_hash() const;

  // Test hooks: place a bird, and evaluate the forces the next step would apply to bird i.
  void set_bird(int i, const glm::vec3& p, const glm::vec3& v);
  ForceBreakdown forces_on(int i, const FlockInputs& in);

 private:
  void prepare(const FlockInputs& in);  // centre, grid and obstacle bounds for this step
  ForceBreakdown compute(int i, const FlockInputs& in) const;
  glm::vec3 avoid(int i, const glm::vec3& p, const glm::vec3& fwd, float speed,
                  const FlockInputs& in) const;
  void constrain(glm::vec3& p, glm::vec3& v, const FlockInputs& in);
  void orient(int i, const glm::vec3& v_old, float dt);
  void sample_headings();
  glm::vec3 forward(int i) const;

  FlockSpec spec_;
  double time_ = 0.0;
  std::vector<glm::vec3> pos_, vel_, up_, lateral_;  // lateral_: smoothed lateral acceleration
  std::vector<glm::quat> orient_;
  std::vector<float> flap_, flap_phase_, flap_rate_;
  std::vector<glm::vec3> acc_;  // scratch

  // Abrupt-turn metric: a ring of heading samples per bird.
  int history_ = 1;                  // samples per bird in the ring
  int64_t samples_ = 0;              // samples taken so far (all birds sample together)
  std::vector<glm::vec3> headings_;  // bird i's ring at [i * history_, (i + 1) * history_)
  std::vector<int64_t> valid_from_;  // bird i's samples before this one are forgotten
  std::vector<uint32_t> abrupt_bird_;
  long long abrupt_total_ = 0;
  long long house_contacts_ = 0, ground_contacts_ = 0;

  // Per-step caches.
  glm::vec3 centre_{0.0f};
  float house_distance_ = 6.0f;    // dc, grown with the count (see scale_with_count)
  float neighbour_radius_ = 6.0f;  // this step's: below spec's when the flock is dense
  NeighbourGrid grid_;
  CanopyBound canopy_;
  mutable NeighbourGrid figure_grid_;
};

}  // namespace lahaut::anim
