// The two exhaust pipes behind the house and their particles. Motor off: each pipe puffs smoke
// every period, a Gaussian bulge running along the pipe ahead of each puff. Boost (motor on):
// the mouth opens into a trumpet bell over bell_time and flames shoot out in a random cone,
// yellow on the axis, orange at the edge. Particles live in world space, are emitted at the
// house's current pose, grow and fade, and are exposed as billboards for one instanced draw.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "anim/anim_spec.hpp"
#include "anim/particles.hpp"
#include "rng.hpp"

namespace lahaut::anim {

struct ExhaustInputs {
  glm::vec3 house_position{0.0f};  // centre of the base; the pipes are given relative to it
  glm::vec3 house_velocity{0.0f};
  bool motor_on = false;  // boost while the motor fires (thrust != 0)
};

enum class ParticleKind : uint8_t { kSmoke = 0, kFlame = 1 };

struct Particle {
  glm::vec3 position{0.0f}, velocity{0.0f};
  float age = 0.0f, lifetime = 1.0f;
  float size = 0.0f, alpha = 0.0f;  // grow and fade with age / lifetime
  glm::vec3 color{1.0f};
  ParticleKind kind = ParticleKind::kSmoke;
  uint8_t pipe = 0;
};

struct PipeState {
  int puffs = 0;                 // smoke puffs that have left the mouth
  double last_puff_time = -1.0;  // when the last one left (exactly, between steps)
  long long flames = 0;          // flame particles emitted
};

class Exhaust {
 public:
  Exhaust() = default;
  explicit Exhaust(const ExhaustSpec& spec) { reset(spec); }
  void reset(const ExhaustSpec& spec);
  // Live parameters; the pipe count is kept (reset to change it).
  void set_params(const ExhaustSpec& spec);

  void step(float dt, const ExhaustInputs& in);

  double time() const { return time_; }
  bool motor_on() const { return motor_on_; }
  const ExhaustSpec& spec() const { return spec_; }

  // Pipes, for the renderer: world positions follow the house pose of the last step.
  int pipe_count() const { return static_cast<int>(pipes_.size()); }
  glm::vec3 pipe_base(int pipe) const;   // s = 0
  glm::vec3 pipe_mouth(int pipe) const;  // s = 1
  glm::vec3 pipe_axis(int pipe) const;   // unit, base to mouth
  const PipeState& pipe_state(int pipe) const { return pipes_[pipe].state; }
  // The bell's opening, 0 closed .. 1 open (eased), shared by the pipes (one motor).
  float bell() const;
  // Radius multipliers along the pipe, s in [0, 1]: the travelling bulges and the bell.
  float bulge_at(int pipe, float s) const;
  float bell_at(int pipe, float s) const;
  // r0 * bulge_at * bell_at: what the pipe mesh's ring at s should have.
  float radius_at(int pipe, float s) const;
  // radius_at at out.size() evenly spaced s from 0 to 1.
  void radius_profile(int pipe, std::span<float> out) const;

  std::span<const Particle> particles() const { return particles_; }
  std::span<const Billboard> billboards() const { return billboards_; }
  int smoke_count() const;
  int flame_count() const;
  uint64_t state_hash() const;

 private:
  struct Bulge {
    double t_puff;  // when the peak passes s = 0
    bool emitted;   // its smoke has left the mouth
  };
  struct Pipe {
    double idle_timer = 0.0;  // time since the last puff started, while idle
    std::array<Bulge, 8> bulges{};
    int bulge_count = 0;
    double flame_accum = 0.0;
    PipeState state;
  };

  void update_particles(float dt);
  void emit_smoke(int pipe, float age, const ExhaustInputs& in);
  void emit_flame(int pipe, float age, const ExhaustInputs& in);
  void fill_billboards();
  float lead_time() const;  // from a puff's start until its bulge's peak passes s = 0

  ExhaustSpec spec_;
  Rng rng_{7};
  double time_ = 0.0;
  bool motor_on_ = false;
  float bell_progress_ = 0.0f;  // linear 0..1; bell() eases it
  glm::vec3 house_position_{0.0f};
  std::vector<Pipe> pipes_;
  std::vector<Particle> particles_;
  std::vector<Billboard> billboards_;
};

}  // namespace lahaut::anim
