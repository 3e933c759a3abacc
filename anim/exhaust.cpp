#include "anim/exhaust.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "state_hash.hpp"

namespace lahaut::anim {

namespace {
constexpr double kPi = 3.14159265358979323846;

float smoothstep01(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x * x * (3.0f - 2.0f * x);
}

glm::vec3 unit_or(const glm::vec3& v, const glm::vec3& fallback) {
  const float l = glm::length(v);
  return l > 1e-6f ? v / l : fallback;
}

void across(const glm::vec3& axis, glm::vec3& e1, glm::vec3& e2) {
  const glm::vec3 a = std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  e1 = glm::normalize(a - glm::dot(a, axis) * axis);
  e2 = glm::cross(axis, e1);
}
}  // namespace

void Exhaust::reset(const ExhaustSpec& spec) {
  spec_ = spec;
  rng_ = Rng(spec.seed);
  time_ = 0.0;
  motor_on_ = false;
  bell_progress_ = 0.0f;
  house_position_ = glm::vec3(0.0f);
  pipes_.assign(spec.pipes.size(), Pipe{});
  // A pipe with phase 0 starts a puff on the first step; phase 0.5 half a period later.
  for (size_t i = 0; i < pipes_.size(); ++i) {
    const double phase = spec.pipes[i].phase - std::floor(spec.pipes[i].phase);
    pipes_[i].idle_timer = (1.0 - phase) * spec.smoke_period;
  }
  particles_.clear();
  particles_.reserve(std::max(0, spec.max_particles));
  billboards_.clear();
  billboards_.reserve(std::max(0, spec.max_particles));
}

void Exhaust::set_params(const ExhaustSpec& spec) {
  const auto pipes = spec_.pipes;
  spec_ = spec;
  if (spec_.pipes.size() != pipes.size()) spec_.pipes = pipes;
  particles_.reserve(std::max(0, spec.max_particles));
  billboards_.reserve(std::max(0, spec.max_particles));
}

float Exhaust::lead_time() const {
  // The bulge enters with its peak 3 widths before the base, so it grows in smoothly.
  return 3.0f * spec_.bulge_width / std::max(spec_.bulge_speed, 1e-6f);
}

glm::vec3 Exhaust::pipe_axis(int pipe) const {
  return unit_or(spec_.pipes[pipe].direction, glm::vec3(0, 0, -1));
}
glm::vec3 Exhaust::pipe_base(int pipe) const { return house_position_ + spec_.pipes[pipe].base; }
glm::vec3 Exhaust::pipe_mouth(int pipe) const {
  return pipe_base(pipe) + spec_.pipes[pipe].length * pipe_axis(pipe);
}

float Exhaust::bell() const { return smoothstep01(bell_progress_); }

float Exhaust::bulge_at(int pipe, float s) const {
  const Pipe& p = pipes_[pipe];
  const double c = spec_.bulge_speed, w = spec_.bulge_width;
  double sum = 0.0;
  for (int b = 0; b < p.bulge_count; ++b) {
    const double x = s - c * (time_ - p.bulges[b].t_puff);
    sum += std::exp(-(x * x) / (2.0 * w * w));
  }
  return static_cast<float>(1.0 + spec_.bulge_amplitude * sum);
}

float Exhaust::bell_at(int /*pipe*/, float s) const {
  const float s0 = std::clamp(spec_.bell_start, 0.0f, 0.999f);
  if (s <= s0) return 1.0f;
  const float x = std::min((s - s0) / (1.0f - s0), 1.0f);
  return 1.0f + spec_.bell_flare * bell() * std::pow(x, spec_.bell_power);
}

float Exhaust::radius_at(int pipe, float s) const {
  return spec_.pipes[pipe].radius * bulge_at(pipe, s) * bell_at(pipe, s);
}

void Exhaust::radius_profile(int pipe, std::span<float> out) const {
  const size_t n = out.size();
  for (size_t k = 0; k < n; ++k)
    out[k] = radius_at(pipe, n > 1 ? static_cast<float>(k) / static_cast<float>(n - 1) : 1.0f);
}

void Exhaust::update_particles(float dt) {
  const float k_smoke = 1.0f - std::exp(-spec_.smoke_drag * dt);
  const float k_flame = std::exp(-spec_.flame_drag * dt);
  const glm::vec3 rise(0.0f, spec_.smoke_rise, 0.0f);
  size_t live = 0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    Particle q = particles_[i];
    q.age += dt;
    if (q.age >= q.lifetime) continue;
    if (q.kind == ParticleKind::kSmoke)
      q.velocity += (rise - q.velocity) * k_smoke;
    else
      q.velocity *= k_flame;
    q.position += dt * q.velocity;
    particles_[live++] = q;
  }
  particles_.resize(live);
}

// Size grows quickly then slowly (ease-out); alpha fades in over the first 5 % and out as (1 -
// tau)^2.
static void shade(Particle& q, const ExhaustSpec& s) {
  const float tau = std::clamp(q.age / q.lifetime, 0.0f, 1.0f);
  const bool smoke = q.kind == ParticleKind::kSmoke;
  const float s0 = smoke ? s.smoke_size0 : s.flame_size0,
              s1 = smoke ? s.smoke_size1 : s.flame_size1;
  const float a0 = smoke ? s.smoke_alpha : s.flame_alpha;
  q.size = s0 + (s1 - s0) * (1.0f - (1.0f - tau) * (1.0f - tau));
  q.alpha = a0 * smoothstep01(tau / 0.05f) * (1.0f - tau) * (1.0f - tau);
}

void Exhaust::emit_smoke(int pipe, float age, const ExhaustInputs& in) {
  const glm::vec3 axis = pipe_axis(pipe);
  glm::vec3 e1, e2;
  across(axis, e1, e2);
  const glm::vec3 mouth =
      in.house_position + spec_.pipes[pipe].base + spec_.pipes[pipe].length * axis;
  const float r = radius_at(pipe, 1.0f);
  for (int k = 0; k < spec_.smoke_per_puff; ++k) {
    if (static_cast<int>(particles_.size()) >= spec_.max_particles) return;
    Particle q;
    q.kind = ParticleKind::kSmoke;
    q.pipe = static_cast<uint8_t>(pipe);
    const float ang = static_cast<float>(2.0 * kPi * rng_.uniform());
    const float rr = r * 0.5f * static_cast<float>(std::sqrt(rng_.uniform()));
    const glm::vec3 jitter(rng_.uniform(-1, 1), rng_.uniform(-1, 1), rng_.uniform(-1, 1));
    q.velocity = spec_.inherit_velocity * in.house_velocity +
                 spec_.smoke_speed * static_cast<float>(rng_.uniform(0.7, 1.3)) * axis +
                 spec_.smoke_spread * jitter;
    q.lifetime =
        spec_.smoke_lifetime * static_cast<float>(rng_.uniform(1.0 - spec_.lifetime_jitter, 1.0));
    q.age = std::min(age, 0.999f * q.lifetime);
    q.position = mouth + rr * (std::cos(ang) * e1 + std::sin(ang) * e2) + q.age * q.velocity;
    q.color = spec_.smoke_color * static_cast<float>(rng_.uniform(0.9, 1.1));
    shade(q, spec_);
    particles_.push_back(q);
  }
}

void Exhaust::emit_flame(int pipe, float age, const ExhaustInputs& in) {
  if (static_cast<int>(particles_.size()) >= spec_.max_particles) return;
  const glm::vec3 axis = pipe_axis(pipe);
  glm::vec3 e1, e2;
  across(axis, e1, e2);
  const glm::vec3 mouth =
      in.house_position + spec_.pipes[pipe].base + spec_.pipes[pipe].length * axis;
  // Uniform over the cone's spherical cap: cos(phi) uniform in [cos(cone), 1].
  const double cone = std::clamp<double>(spec_.flame_cone, 0.0, kPi);
  const double cos_phi = 1.0 - rng_.uniform() * (1.0 - std::cos(cone));
  const double phi = std::acos(std::clamp(cos_phi, -1.0, 1.0));
  const double az = 2.0 * kPi * rng_.uniform();
  const glm::vec3 dir = static_cast<float>(cos_phi) * axis +
                        static_cast<float>(std::sin(phi)) * (static_cast<float>(std::cos(az)) * e1 +
                                                             static_cast<float>(std::sin(az)) * e2);
  Particle q;
  q.kind = ParticleKind::kFlame;
  q.pipe = static_cast<uint8_t>(pipe);
  const float r = radius_at(pipe, 1.0f) * 0.6f * static_cast<float>(std::sqrt(rng_.uniform()));
  const double ang = 2.0 * kPi * rng_.uniform();
  q.velocity = spec_.inherit_velocity * in.house_velocity +
               spec_.flame_speed * static_cast<float>(rng_.uniform(0.85, 1.15)) * dir;
  q.lifetime =
      spec_.flame_lifetime * static_cast<float>(rng_.uniform(1.0 - spec_.lifetime_jitter, 1.0));
  q.age = std::min(age, 0.999f * q.lifetime);
  q.position =
      mouth +
      r * (static_cast<float>(std::cos(ang)) * e1 + static_cast<float>(std::sin(ang)) * e2) +
      q.age * q.velocity;
  // Hotter (yellower) toward the axis.
  const float edge = cone > 0.0 ? static_cast<float>(phi / cone) : 0.0f;
  q.color = spec_.flame_core + (spec_.flame_edge - spec_.flame_core) * edge;
  shade(q, spec_);
  particles_.push_back(q);
}

void Exhaust::step(float dt, const ExhaustInputs& in) {
  if (dt <= 0.0f) return;
  motor_on_ = in.motor_on;
  house_position_ = in.house_position;
  const float bell_rate = dt / std::max(spec_.bell_time, 1e-4f);
  bell_progress_ = std::clamp(bell_progress_ + (motor_on_ ? bell_rate : -bell_rate), 0.0f, 1.0f);

  update_particles(dt);
  const double t0 = time_, t1 = time_ + dt;
  time_ = t1;  // bulge_at / radius_at now read the end of the step
  const double period = std::max(spec_.smoke_period, 1e-3f);
  const double c = std::max(spec_.bulge_speed, 1e-6f);
  const double w = spec_.bulge_width;
  for (int i = 0; i < pipe_count(); ++i) {
    Pipe& p = pipes_[i];
    if (!motor_on_) {
      // Idle: start a puff each time the timer passes the period, at the exact crossing time.
      p.idle_timer += dt;
      while (p.idle_timer >= period) {
        p.idle_timer -= period;
        if (p.bulge_count < static_cast<int>(p.bulges.size()))
          p.bulges[p.bulge_count++] = {t1 - p.idle_timer + lead_time(), false};
      }
    }
    // Puffs leave when their bulge's peak reaches the mouth (even if the motor started since).
    for (int b = 0; b < p.bulge_count; ++b) {
      Bulge& bu = p.bulges[b];
      const double t_mouth = bu.t_puff + 1.0 / c;
      if (!bu.emitted && t_mouth <= t1) {
        bu.emitted = true;
        emit_smoke(i, static_cast<float>(t1 - std::max(t_mouth, t0)), in);
        ++p.state.puffs;
        p.state.last_puff_time = t_mouth;
      }
    }
    // Drop bulges whose tail has left the pipe.
    int kept = 0;
    for (int b = 0; b < p.bulge_count; ++b)
      if (!p.bulges[b].emitted || c * (t1 - p.bulges[b].t_puff) < 1.0 + 4.0 * w)
        p.bulges[kept++] = p.bulges[b];
    p.bulge_count = kept;

    if (motor_on_) {
      p.flame_accum += spec_.flame_rate * dt * (1.0 / 3.0 + 2.0 / 3.0 * bell());
      while (p.flame_accum >= 1.0) {
        p.flame_accum -= 1.0;
        emit_flame(i, static_cast<float>(rng_.uniform() * dt), in);
        ++p.state.flames;
      }
    } else {
      p.flame_accum = 0.0;
    }
  }
  for (Particle& q : particles_) shade(q, spec_);
  fill_billboards();
}

void Exhaust::fill_billboards() {
  billboards_.resize(particles_.size());
  for (size_t i = 0; i < particles_.size(); ++i) {
    const Particle& q = particles_[i];
    billboards_[i] = {q.position, q.size, glm::vec4(q.color, q.alpha)};
  }
}

int Exhaust::smoke_count() const {
  return static_cast<int>(
      std::count_if(particles_.begin(), particles_.end(),
                    [](const Particle& q) { return q.kind == ParticleKind::kSmoke; }));
}
int Exhaust::flame_count() const { return static_cast<int>(particles_.size()) - smoke_count(); }

uint64_t Exhaust::state_hash() const {
  StateHasher h;
  h.add(time_);
  h.add(motor_on_);
  h.add(bell_progress_);
  h.add(rng_);
  for (const Pipe& p : pipes_) {
    h.add(p.idle_timer);
    h.add(p.bulge_count);
    for (int b = 0; b < p.bulge_count; ++b) {
      h.add(p.bulges[b].t_puff);
      h.add(p.bulges[b].emitted);
    }
    h.add(p.flame_accum);
    h.add(p.state.puffs);
    h.add(p.state.flames);
  }
  h.add(particles_.size());
  for (const Particle& q : particles_) {
    h.add(q.position);
    h.add(q.velocity);
    h.add(q.age);
    h.add(q.lifetime);
    h.add(q.color);
    h.add(q.kind);
  }
  return h.value();
}

}  // namespace lahaut::anim
