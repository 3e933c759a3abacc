// The flock over long runs: hard constraints, steer-to-avoid against the pure force model on
// the abrupt-turn metric, facing and banking, figures, determinism and cost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "anim/flock.hpp"
#include "rng.hpp"

namespace lahaut::anim {
namespace {

constexpr float kDt = 1.0f / 60.0f;

// A house of the default size on a scripted path, with a cluster of balloons above its chimney.
struct MovingHouse {
  enum Path { kDrift, kLoop };
  Path path = kDrift;
  std::vector<Sphere> offsets, world;

  explicit MovingHouse(Path p, int balloons = 20, uint64_t seed = 3) : path(p) {
    Rng rng(seed);
    for (int i = 0; i < balloons; ++i) {
      const double a = rng.uniform(0, 6.2832), r = 1.5 * std::sqrt(rng.uniform());
      offsets.push_back({{-0.4f + static_cast<float>(r * std::cos(a)),
                          7.0f + static_cast<float>(rng.uniform(-0.6, 0.6)),
                          0.8f + static_cast<float>(r * std::sin(a))},
                         0.34f});
    }
  }
  FlockInputs at(double t) {
    FlockInputs in;
    in.house_size = {4.4f, 2.4f, 3.0f};
    if (path == kDrift) {
      // The seed scene's hover: 5 balloons hold the house at 2.2; the motor drifts it back and
      // forth.
      const double w = 1.0 / 15.0;
      in.house_position = {static_cast<float>(15 * std::sin(w * t)), 2.2f, 0};
      in.house_velocity = {static_cast<float>(std::cos(w * t)), 0, 0};
    } else {
      // A loop at 3 units/s that also dips to the ground and climbs to 6.
      const double w = 3.0 / 12.0;
      const float y = static_cast<float>(3 - 3 * std::cos(0.3 * t));
      in.house_position = {static_cast<float>(12 * std::cos(w * t)), y,
                           static_cast<float>(12 * std::sin(w * t))};
      in.house_velocity = {static_cast<float>(-3 * std::sin(w * t)),
                           static_cast<float>(0.9 * std::sin(0.3 * t)),
                           static_cast<float>(3 * std::cos(w * t))};
    }
    world.clear();
    for (const Sphere& s : offsets) world.push_back({s.centre + in.house_position, s.radius});
    in.balloons = world;
    return in;
  }
};

struct RunResult {
  long long abrupt = 0, house_contacts = 0;
  int worst_below = 0, worst_inside = 0;
  double min_height = 1e9;
};

RunResult run(FlockSpec spec, MovingHouse::Path path, double seconds, bool check_every_step) {
  MovingHouse house(path);
  Flock flock(spec);
  RunResult r;
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int s = 0; s < steps; ++s) {
    const FlockInputs in = house.at((s + 1) * kDt);
    flock.step(kDt, in);
    if (check_every_step) {
      const FlockFigures f = flock.figures(in);
      r.worst_below = std::max(r.worst_below, f.birds_below_ground);
      r.worst_inside = std::max(r.worst_inside, f.birds_inside_house);
      for (const glm::vec3& p : flock.positions())
        r.min_height = std::min<double>(r.min_height, p.y - in.ground_height);
    }
  }
  r.abrupt = flock.abrupt_turns();
  r.house_contacts = flock.house_contacts();
  return r;
}

TEST(Flock, NeverBelowTheGroundNorInsideTheHouseOverAMinute) {
  for (int count : {20, 200}) {
    for (bool steer : {true, false}) {
      FlockSpec spec;
      spec.count = count;
      spec.steer_to_avoid = steer;
      const RunResult r = run(spec, MovingHouse::kLoop, 60.0, true);
      EXPECT_EQ(r.worst_below, 0) << count << " birds, steer " << steer;
      EXPECT_EQ(r.worst_inside, 0) << count << " birds, steer " << steer;
      EXPECT_GE(r.min_height, 0.0) << count << " birds, steer " << steer;
    }
  }
}

TEST(Flock, SteerToAvoidReducesAbruptTurnsAgainstThePureForceModel) {
  // The house hovers low (the seed scene's 2.2) and drifts at 1 unit/s under its balloons: the
  // pure force model's birds run into it and are pushed back.
  long long pure = 0, steered = 0, pure_contacts = 0, steered_contacts = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    FlockSpec spec;  // 20 birds, the original's count
    spec.seed = seed;
    spec.steer_to_avoid = false;
    const RunResult a = run(spec, MovingHouse::kDrift, 60.0, false);
    spec.steer_to_avoid = true;
    const RunResult b = run(spec, MovingHouse::kDrift, 60.0, false);
    std::printf(
        "seed %llu: abrupt turns pure %lld, steer %lld; house contacts pure %lld, steer %lld\n",
        static_cast<unsigned long long>(seed), a.abrupt, b.abrupt, a.house_contacts,
        b.house_contacts);
    pure += a.abrupt, steered += b.abrupt;
    pure_contacts += a.house_contacts, steered_contacts += b.house_contacts;
  }
  std::printf(
      "20 birds, 4 x 60 s: abrupt turns (> 90 deg within 0.5 s) pure force model %lld, "
      "steer-to-avoid %lld\n",
      pure, steered);
  EXPECT_GE(pure, 10);           // the scenario shows the original's problem
  EXPECT_LE(4 * steered, pure);  // and steering removes most of it
  EXPECT_LT(10 * steered_contacts, pure_contacts);
}

TEST(Flock, BirdsFaceTheirVelocityAndBankIntoTurns) {
  FlockSpec spec;
  spec.count = 1;
  spec.steer_to_avoid = false;
  Flock flock(spec);
  FlockInputs in;  // a bodiless target at (0, 10, 0): the bird circles it
  in.house_position = {0, 10, 0};
  flock.set_bird(0, {8, 10, 0}, {0, 0, 4});
  for (int s = 0; s < 120; ++s) {
    flock.step(kDt, in);
    const glm::mat3 b = flock.basis(0);
    const glm::vec3 v = flock.velocities()[0];
    EXPECT_NEAR(glm::dot(b[2], glm::normalize(v)), 1.0f, 1e-4f);  // +z forward
    EXPECT_NEAR(glm::dot(b[1], b[2]), 0.0f, 1e-4f);
    EXPECT_NEAR(glm::determinant(b), 1.0f, 1e-4f);  // a rotation
    const glm::vec3 level = glm::normalize(glm::vec3(0, 1, 0) - b[2].y * b[2]);
    EXPECT_LE(std::acos(std::min(1.0f, glm::dot(level, b[1]))), spec.max_bank + 1e-3f);
  }
  // Pulled toward the target, the bird turns toward it and its up leans that way.
  const glm::vec3 p = flock.positions()[0];
  const glm::vec3 inward = glm::normalize(glm::vec3(-p.x, 0, -p.z));
  const glm::vec3 up = flock.basis(0)[1];
  EXPECT_GT(glm::dot(up, inward), 0.1f);
  EXPECT_GT(up.y, 0.3f);
}

TEST(Flock, AbruptTurnMetricCountsEachSharpTurnOnce) {
  // One bird whose velocity snaps to the house's each step (house alignment 60 at dt 1/60, every
  // other force off): the metric sees exactly the scripted headings.
  FlockSpec spec;
  spec.count = 1;
  spec.cohesion = spec.separation = spec.alignment = spec.house_attraction = spec.ground_repulsion =
      0;
  spec.house_alignment = 60;
  spec.steer_to_avoid = false;
  Flock flock(spec);
  FlockInputs in;
  flock.set_bird(0, {0, 10, 0}, {3, 0, 0});
  auto fly = [&](double seconds, auto heading) {
    for (int s = 0; s < static_cast<int>(std::lround(seconds / kDt)); ++s) {
      in.house_velocity = 3.0f * heading(flock.time());
      flock.step(kDt, in);
    }
  };
  fly(1.0, [](double) { return glm::vec3(1, 0, 0); });
  EXPECT_EQ(flock.abrupt_turns(), 0);
  fly(1.0, [](double) { return glm::vec3(-1, 0, 0); });  // turn back
  EXPECT_EQ(flock.abrupt_turns(), 1);
  // A steady 1 rad/s turn: 29 degrees per half second.
  fly(3.0, [](double t) { return glm::vec3(std::cos(t), 0, std::sin(t)); });
  EXPECT_EQ(flock.abrupt_turns(), 1);
  // A full circle per second: past 90 degrees every quarter second or so.
  const long long before = flock.abrupt_turns();
  fly(2.0, [](double t) { return glm::vec3(std::cos(6.2832 * t), 0, std::sin(6.2832 * t)); });
  EXPECT_GE(flock.abrupt_turns() - before, 5);
  EXPECT_LE(flock.abrupt_turns() - before, 9);
  EXPECT_EQ(flock.figures(in).abrupt_turns, flock.abrupt_turns());
}

TEST(Flock, FiguresOnHandPlacedBirds) {
  FlockSpec spec;
  spec.count = 3;
  Flock flock(spec);
  flock.set_bird(0, {0, 10, 0}, {3, 0, 0});
  flock.set_bird(1, {0, 10, 1.5f}, {3, 0, 0});
  flock.set_bird(2, {30, -1, 0}, {3, 0, 0});  // under the ground
  FlockInputs in;
  in.house_position = {0, 0, 0};
  in.house_size = {4.4f, 2.4f, 3.0f};  // anchor (0, 1.2, 0)
  const FlockFigures f = flock.figures(in);
  EXPECT_EQ(f.birds, 3);
  EXPECT_NEAR(f.min_bird_distance, 1.5, 1e-6);
  const double expected =
      (8.8 + std::sqrt(8.8 * 8.8 + 1.5 * 1.5) + std::sqrt(30.0 * 30 + 2.2 * 2.2)) / 3;
  EXPECT_NEAR(f.mean_distance_to_house, expected, 1e-4);
  EXPECT_EQ(f.birds_below_ground, 1);
  EXPECT_EQ(f.birds_inside_house, 0);
  flock.step(kDt, in);  // the constraint lifts it
  EXPECT_EQ(flock.figures(in).birds_below_ground, 0);
  // Far apart: the exact closest pair is still found.
  flock.set_bird(0, {-100, 10, 0}, {3, 0, 0});
  flock.set_bird(1, {100, 10, 0}, {3, 0, 0});
  flock.set_bird(2, {100, 10, 70}, {3, 0, 0});
  EXPECT_NEAR(flock.figures(in).min_bird_distance, 70.0, 1e-4);
}

TEST(Flock, SameSeedSameHashWhateverTheThreads) {
  MovingHouse house(MovingHouse::kLoop);
  FlockSpec spec;
  spec.count = 3000;  // large enough for the parallel force pass
  spec.threads = 1;
  Flock a(spec), c(spec);
  spec.threads = 0;
  Flock b(spec);
  FlockSpec other = spec;
  other.seed = 2;
  Flock d(other);
  for (int s = 0; s < 60; ++s) {
    const FlockInputs in = house.at((s + 1) * kDt);
    a.step(kDt, in);
    b.step(kDt, in);
    c.step(kDt, in);
    d.step(kDt, in);
  }
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_EQ(a.state_hash(), c.state_hash());
  EXPECT_NE(a.state_hash(), d.state_hash());
}

}  // namespace
}  // namespace lahaut::anim
