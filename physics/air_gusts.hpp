// AirGusts: the gust field of air.gusts, a smooth, seeded, divergence-free wind added to the
// scene's steady air.wind. It is a sum of kModes random Fourier modes,
//   u(x, t) = sum_k a_k sin(k . x + w_k t + phi_k),   a_k . k = 0,
// which is curl noise: each mode is the curl of the vector potential (k x a_k) / |k|^2
// cos(k . x + w_k t + phi_k), so div u = sum_k (a_k . k) cos(...) = 0 exactly, at every point and
// time, and the air neither piles up nor thins anywhere (a gust pushes balloons along; it never
// squeezes the canopy together or tears it apart as a sink or a source would). The wave numbers
// have lengths about 2 pi / air.gust_length in random directions, the frequencies about
// 2 pi / air.gust_time, and the amplitudes are chosen so that the root-mean-square gust speed
// is air.gusts. Everything is drawn from the scene's seed (its own stream: the balloons' draws
// are untouched), so a scene and seed give one field, and another seed another.
//
// Amplitude 0 (the default) is off: at() returns zero and the backends add nothing, so every
// scene without gusts flies bit for bit as before. Both backends own one, rebuilt from the spec
// on build and on a live update; sampling it is a few sines per point, cheap enough for every
// balloon every substep.
#pragma once

#include <array>
#include <cstdint>

#include "scene_spec.hpp"

namespace lahaut {

class AirGusts {
 public:
  static constexpr int kModes = 8;

  AirGusts() = default;  // off
  AirGusts(const AirSpec& air, uint64_t seed);

  // Keeps the field that of (air, seed): redrawn only when its keys or the seed changed (a live
  // update of air.gusts, a restored state). The backends call it before each step.
  void follow(const AirSpec& air, uint64_t seed);

  bool on() const { return on_; }
  // The gust velocity at world point x and time t (seconds since the build); zero when off.
  Vec3 at(const Vec3& x, double t) const;
  // The steady wind plus the gust at (x, t); the steady wind itself, bit for bit, when off.
  Vec3 wind(const Vec3& steady, const Vec3& x, double t) const { return on_ ? steady + at(x, t) : steady; }
  // The fastest the gusts can blow anywhere (the sum of the mode amplitudes): sqrt(2 kModes)
  // times the rms speed. For bounds (the soundness watch's kinetic energy).
  static double max_speed(const AirSpec& air);

 private:
  struct Mode {
    Vec3 k;       // wave vector, 1/L
    Vec3 a;       // amplitude, L/s, perpendicular to k
    double w;     // angular frequency, 1/s
    double phi;   // phase
  };
  bool on_ = false;
  double amplitude_ = 0.0, length_ = 0.0, time_ = 0.0;  // what it was drawn from
  uint64_t seed_ = 0;
  std::array<Mode, kModes> modes_{};
  // The same in turns (k / 2 pi, w / 2 pi, phi / 2 pi), one array per component: what at() reads.
  alignas(32) double kx_[kModes] = {}, ky_[kModes] = {}, kz_[kModes] = {}, w_[kModes] = {}, phi_[kModes] = {};
  alignas(32) double ax_[kModes] = {}, ay_[kModes] = {}, az_[kModes] = {};
};

}  // namespace lahaut
