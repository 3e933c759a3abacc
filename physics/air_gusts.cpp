// AirGusts: drawing the modes from the seed, and sampling their sum (see air_gusts.hpp).
#include "air_gusts.hpp"

#include <cmath>
#include <numbers>

#include "rng.hpp"

namespace lahaut {

namespace {

// Its own stream of the scene's seed, so that the balloon factory's draws stay as they were.
constexpr uint64_t kGustStream = 0x6A09E667F3BCC909ull;

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 unit(const Vec3& a) { return a / std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

// sin(2 pi x) for any x, to about 1e-7: x reduced to [-1/2, 1/2] (rounding by the 1.5 * 2^52
// trick, exact in double arithmetic), folded to [-1/4, 1/4] by sin(pi - a) = sin(a), then the
// Taylor series to degree 11. Plain arithmetic and selects, so the loop over the modes vectorises,
// where std::sin (a libm call, about 40 ns) made gusts cost film's 10,297 balloons 3.4 ms a
// substep. It need not be exact: any smooth g in sum a_k g(k . x + ...) is divergence free.
inline double sin_turns(double x) {
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52
  double y = x - ((x + kRound) - kRound);
  y = y > 0.25 ? 0.5 - y : y;
  y = y < -0.25 ? -0.5 - y : y;
  const double a = 2.0 * std::numbers::pi * y, a2 = a * a;
  return a * (1.0 + a2 * (-1.0 / 6 + a2 * (1.0 / 120 + a2 * (-1.0 / 5040 + a2 * (1.0 / 362880 + a2 * (-1.0 / 39916800))))));
}

// A direction uniform on the sphere.
Vec3 direction(Rng& rng) {
  const double z = rng.uniform(-1.0, 1.0), t = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(t), r * std::sin(t), z};
}

}  // namespace

AirGusts::AirGusts(const AirSpec& air, uint64_t seed)
    : amplitude_(air.gusts), length_(air.gust_length), time_(air.gust_time), seed_(seed) {
  on_ = air.gusts > 0.0 && air.gust_length > 0.0 && air.gust_time > 0.0;
  if (!on_) return;
  Rng rng(seed ^ kGustStream);
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Each mode's mean square is |a|^2 / 2 (sin^2 averages 1/2): kModes of them at this size sum
  // to the rms speed air.gusts.
  const double size = air.gusts * std::sqrt(2.0 / kModes);
  for (Mode& m : modes_) {
    const Vec3 d = direction(rng);
    // Lengths and periods spread within a factor of about 2 around the scale given, so that
    // the sum has no single wavelength or beat to pick out.
    m.k = d * (kTwoPi / air.gust_length * rng.uniform(0.7, 1.4));
    m.w = kTwoPi / air.gust_time * rng.uniform(0.7, 1.4) * (rng.uniform() < 0.5 ? -1.0 : 1.0);
    m.phi = rng.uniform(0.0, kTwoPi);
    // a in the plane perpendicular to k: that is what makes the field divergence free.
    const Vec3 helper = std::abs(d.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    const Vec3 e1 = unit(cross(d, helper)), e2 = cross(d, e1);
    const double psi = rng.uniform(0.0, kTwoPi);
    m.a = size * (std::cos(psi) * e1 + std::sin(psi) * e2);
  }
  // In turns (phase / 2 pi) and one array per component, for at()'s vectorised loop.
  for (int i = 0; i < kModes; ++i) {
    const Mode& m = modes_[i];
    kx_[i] = m.k.x / kTwoPi, ky_[i] = m.k.y / kTwoPi, kz_[i] = m.k.z / kTwoPi;
    w_[i] = m.w / kTwoPi, phi_[i] = m.phi / kTwoPi;
    ax_[i] = m.a.x, ay_[i] = m.a.y, az_[i] = m.a.z;
  }
}

void AirGusts::follow(const AirSpec& air, uint64_t seed) {
  if (air.gusts == amplitude_ && air.gust_length == length_ && air.gust_time == time_ && seed == seed_)
    return;
  *this = AirGusts(air, seed);
}

Vec3 AirGusts::at(const Vec3& x, double t) const {
  if (!on_) return Vec3{0.0};
  // Phases, then sines, then the sums, each its own loop: the first two vectorise (the sums keep
  // their order, so the result is the same to the bit as one loop's).
  alignas(32) double s[kModes];
  for (int i = 0; i < kModes; ++i) s[i] = kx_[i] * x.x + ky_[i] * x.y + kz_[i] * x.z + w_[i] * t + phi_[i];
  for (int i = 0; i < kModes; ++i) s[i] = sin_turns(s[i]);
  double ux = 0.0, uy = 0.0, uz = 0.0;
  for (int i = 0; i < kModes; ++i) ux += s[i] * ax_[i];
  for (int i = 0; i < kModes; ++i) uy += s[i] * ay_[i];
  for (int i = 0; i < kModes; ++i) uz += s[i] * az_[i];
  return {ux, uy, uz};
}

double AirGusts::max_speed(const AirSpec& air) {
  return air.gusts > 0.0 ? air.gusts * std::sqrt(2.0 * kModes) : 0.0;
}

}  // namespace lahaut
