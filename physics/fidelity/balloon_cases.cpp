// The fidelity cases of one balloon and of the house it lifts: a tethered balloon's small
// oscillation about the vertical (an inverted pendulum under its net lift: its period and its
// decay under its drag), its energy with no drag at all, a freed balloon's terminal rise speed,
// and the house's climb when one balloon is added (the seed's model: H ln((n + 1) / n); the
// tethers' closed form).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

#include "fidelity/fidelity_cases.hpp"
#include "fidelity/fidelity_support.hpp"
#include "forces.hpp"

namespace lahaut::fidelity {

namespace {

bool bullet(std::string_view backend) { return backend.substr(0, 6) == "bullet"; }

// One balloon tilted by theta about the z axis at rest (its centre at its full reach).
std::unique_ptr<Backend> tilted(std::string_view backend, const SceneSpec& s, double theta,
                                Tie& tie) {
  tie = tie_in(backend, s);
  const Vec3 u{std::sin(theta), std::cos(theta), 0.0};
  return build_placed(backend, s, tie.anchor + tie.reach * u, u);
}

}  // namespace

// One tethered balloon, drag 0.1 (lightly damped: several periods before it dies out), let go
// at 0.1 rad and watched for 30 s: when it crosses the vertical (linear between steps) and how
// far it swings out between crossings.
struct Swing {
  SceneSpec spec;
  Tie tie;
  std::vector<double> crossings;
  std::vector<double> peaks, peak_times;  // the most |x| between two crossings, and when
  bool diverged = false;
};

Swing swing(std::string_view backend) {
  Swing w;
  w.spec = one_balloon();
  w.spec.balloons.drag = 0.1;
  const SceneSpec& s = w.spec;
  std::unique_ptr<Backend> b = tilted(backend, s, 0.1, w.tie);
  WorldSnapshot snap;
  double prev = std::sin(0.1), t = 0.0, peak = 0.0, peak_t = 0.0;
  for (int i = 0; i < steps_for(s, 30.0); ++i) {
    b->step(s.dt, Controls{});
    b->snapshot(snap);
    const double x = snap.balloons.at(0).position.x - w.tie.anchor.x;
    t += s.dt;
    if ((prev > 0.0) != (x > 0.0)) {
      if (!w.crossings.empty()) w.peaks.push_back(peak), w.peak_times.push_back(peak_t);
      w.crossings.push_back(t - s.dt * x / (x - prev));
      peak = 0.0;
    }
    if (std::abs(x) > peak) peak = std::abs(x), peak_t = t;
    prev = x;
  }
  w.diverged = b->stats().diverged || w.crossings.size() < 3;
  return w;
}

Result pendulum_period(std::string_view backend) {
  const Swing w = swing(backend);
  const SceneSpec& s = w.spec;
  const double m = s.balloons.mass, c = s.balloons.drag;
  const double w0sq = net_lift(s) / (m * w.tie.reach), gamma = c / (2.0 * m);
  Result r;
  r.quantity = "small-oscillation period of a tethered balloon, 0.1 rad, drag 0.1";
  r.formula = "T = 2 pi / sqrt((B - m g) / (m l) - (c / 2m)^2)";
  r.expected = 2.0 * kPi / std::sqrt(w0sq - gamma * gamma);
  r.diverged = w.diverged;
  const auto& x = w.crossings;
  r.value = x.size() >= 3 ? 2.0 * (x.back() - x.front()) / (x.size() - 1) : 0.0;
  r.error = std::abs(r.value - r.expected) / r.expected;
  r.note = "relative; l = string + knot offset, the centre's reach";
  r.bound = 0.01;
  if (bullet(backend)) {
    r.bound = 0.02;
    r.note +=
        "; Bullet's balloon is a rigid body tied at its knot, a compound pendulum whose turn about "
        "its centre lags the string";
  }
  return r;
}

Result pendulum_decay(std::string_view backend) {
  const Swing w = swing(backend);
  const SceneSpec& s = w.spec;
  Result r;
  r.quantity = "the same swing's decay rate under its drag";
  r.formula = "amplitude ~ e^(-gamma t), gamma = c / (2 m)";
  r.expected = s.balloons.drag / (2.0 * s.balloons.mass);
  const auto& a = w.peaks;
  r.diverged = w.diverged || a.size() < 3 || a.back() <= 0.0;
  if (r.diverged) return r;
  r.value = std::log(a.front() / a.back()) / (w.peak_times.back() - w.peak_times.front());
  r.error = std::abs(r.value - r.expected) / r.expected;
  r.note = "relative; from the first and last full swings' amplitudes";
  r.bound = 0.02;
  if (bullet(backend)) {
    r.bound = 0.25;
    r.note +=
        "; on Bullet the balloon's damped spin takes energy besides the drag (the energy case)";
  }
  return r;
}

Result pendulum_energy(std::string_view backend) {
  SceneSpec s = one_balloon();
  s.balloons.drag = 0.0;
  const double theta = 0.3;
  Tie tie;
  std::unique_ptr<Backend> b = tilted(backend, s, theta, tie);
  const double m = s.balloons.mass, f = net_lift(s);
  // The mechanical energy: kinetic plus the net lift's potential, -F y (uniform air).
  auto energy = [&](const WorldSnapshot& w) {
    const Vec3 v = to_d(w.balloons.at(0).velocity);
    return 0.5 * m * glm::dot(v, v) - f * (w.balloons.at(0).position.y - tie.anchor.y);
  };
  WorldSnapshot snap;
  b->snapshot(snap);
  const double e0 = energy(snap);
  const double swing = f * tie.reach * (1.0 - std::cos(theta));  // what the swing holds
  double gain = 0.0;
  for (int i = 0; i < steps_for(s, 60.0); ++i) {
    b->step(s.dt, Controls{});
    b->snapshot(snap);
    gain = std::max(gain, energy(snap) - e0);
  }
  const double drift = (energy(snap) - e0) / swing;
  Result r;
  r.quantity =
      "energy change of a tethered balloon swinging 0.3 rad with no drag over 60 s, of the swing's";
  r.formula = "E = m v^2 / 2 - (B - m g) y: no gain";
  r.expected = 0.0;
  r.value = drift;
  r.error = gain / swing;
  r.diverged = b->stats().diverged;
  std::ostringstream said;
  said << std::setprecision(3)
       << "the error is the most E(t) - E(0), the value E(60 s) - E(0), both over the "
       << "swing's energy F l (1 - cos 0.3); the most gained was " << 100.0 * gain / swing
       << "%; a loss is not bounded";
  r.note = said.str();
  r.bound = 0.01;
  if (bullet(backend))
    r.note +=
        "; on Bullet the balloon's spin is damped (kBalloonAngularDamping), which takes energy, "
        "never "
        "adds it";
  return r;
}

Result terminal_speed(std::string_view backend) {
  SceneSpec s = one_balloon();
  s.balloons.free_lifetime = 100.0;
  std::unique_ptr<Backend> b = make_backend(backend);
  b->build(s);
  Controls release;
  release.release_balloons = 1;
  b->step(s.dt, release);
  // m / c = 1.1 s: after 10 s the transient is e^-9 of the speed.
  for (int i = 1; i < steps_for(s, 10.0); ++i) b->step(s.dt, Controls{});
  WorldSnapshot snap;
  b->snapshot(snap);
  Result r;
  r.quantity = "terminal rise speed of a freed balloon, uniform air";
  r.formula = "v = (B - m g) / c";
  r.expected = net_lift(s) / s.balloons.drag;
  r.diverged = b->stats().diverged || snap.balloons.empty() || snap.balloons[0].attached;
  r.value = snap.balloons.empty() ? 0.0 : snap.balloons[0].velocity.y;
  r.error = std::abs(r.value - r.expected) / r.expected;
  r.note = "relative, after 10 s (9 time constants m / c)";
  r.bound = 0.005;
  return r;
}

Result altitude_step(std::string_view backend) {
  SceneSpec s = seed_scene();
  s.curtains.count = 0;
  s.birds.count = 0;
  s.strings.mass = 0.0;
  s.house.drag = 4.0;  // near critical damping of the bob, so that a minute settles it
  std::unique_ptr<Backend> b = make_backend(backend);
  b->build(s);
  WorldSnapshot snap;
  // The house's altitude, the mean over the last 10 of 60 s.
  auto settle = [&](Controls first) {
    double sum = 0.0;
    const int steps = steps_for(s, 60.0), mean_over = steps_for(s, 10.0);
    for (int i = 0; i < steps; ++i) {
      b->step(s.dt, i == 0 ? first : Controls{});
      if (i >= steps - mean_over) {
        b->snapshot(snap);
        sum += snap.house_position.y;
      }
    }
    return sum / mean_over;
  };
  const int n = s.balloons.count;
  const double y1 = settle(Controls{});
  Controls add;
  add.add_balloons = 1;
  const double y2 = settle(add);
  Result r;
  r.quantity = "the house's climb when a sixth balloon is added (seed model)";
  r.formula = "dy = H ln((n + 1) / n)";
  r.expected = s.air.scale_height * std::log((n + 1.0) / n);
  r.value = y2 - y1;
  r.error = std::abs(r.value - r.expected) / r.expected;
  r.diverged = b->stats().diverged || b->stats().balloons_attached != n + 1;
  r.note = "relative; each altitude the mean over the last 10 s of a minute";
  r.bound = 0.01;
  return r;
}

Result altitude_step_tethers(std::string_view backend) {
  SceneSpec s = small_up(0.0);
  s.birds.count = 0;
  s.strings.drag = 0.0;
  std::unique_ptr<Backend> b = make_backend(backend);
  b->build(s);
  WorldSnapshot snap;
  // The house's altitude (the mean over the last 10 s of the settling) and the closed form for
  // where the balloons then are, each at its own height over the house.
  auto settle = [&](Controls first, double seconds, double& closed_form) {
    double sum = 0.0;
    const int steps = steps_for(s, seconds), mean_over = steps_for(s, 10.0);
    for (int i = 0; i < steps; ++i) {
      b->step(s.dt, i == 0 ? first : Controls{});
      if (i >= steps - mean_over) {
        b->snapshot(snap);
        sum += snap.house_position.y;
      }
    }
    std::vector<double> heights;
    for (const auto& balloon : snap.balloons)
      if (balloon.attached) heights.push_back(balloon.position.y - snap.house_position.y);
    closed_form = forces::tethers_equilibrium_altitude(s, heights);
    return sum / mean_over;
  };
  double before = 0.0, after = 0.0;
  const double y1 = settle(Controls{}, 120.0, before);
  Controls add;
  add.add_balloons = 1;
  const double y2 = settle(add, 120.0, after);  // (60 s leaves it 1.8% short)
  Result r;
  r.quantity = "the house's climb when a 25th balloon is added (tethers model)";
  r.formula =
      "dy = y(n + 1) - y(n), y(n) = H ln(B sum_i e^(-h_i/H) / ((M + n m) g)); about H ln((n + 1) / "
      "n) - "
      "H ln(W(n + 1) / W(n))";
  r.expected = after - before;
  r.value = y2 - y1;
  r.error = std::abs(r.value - r.expected) / r.expected;
  r.diverged = b->stats().diverged || b->stats().balloons_attached != s.balloons.count + 1;
  r.note =
      "relative; the balloons' heights h_i over the house as they rest at the end of each settling";
  r.bound = 0.02;
  return r;
}

}  // namespace lahaut::fidelity
