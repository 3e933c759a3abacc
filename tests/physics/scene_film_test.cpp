// The film-scale scenes: film.toml and liftoff.toml are exactly their registered builders, their
// numbers fly the house as the files say, and the shared layout (BalloonFactory) starts a
// film-sized canopy overlap-free, within every string's reach, the same on every run: in the
// registered scenes the built-in cloud (canopy.shape = "cloud"), and without a shape the ball
// the strings' "ball" length profile makes (as `stress` flies it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "balloon_factory.hpp"
#include "custom/custom_backend.hpp"
#include "custom/spatial_hash.hpp"
#include "forces.hpp"
#include "scene_keys.hpp"
#include "scene_test_support.hpp"
#include "scenes/scene_registry.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

using test::scene_asset;

// The same scene without its canopy shape: the canopy is then where the strings' length profile
// puts it (film's "ball", as `stress` has it).
SceneSpec without_shape(SceneSpec s) {
  s.canopy = CanopySpec{};
  return s;
}

::testing::AssertionResult same_scene(const SceneSpec& a, const SceneSpec& b) {
  std::string diff;
  if (scene_equal(a, b, &diff)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "scenes differ at '" << diff << "'";
}

TEST(FilmScenes, EachShippedFileIsItsRegisteredScene) {
  for (const char* name : {"film", "liftoff"}) {
    SCOPED_TRACE(name);
    const SceneEntry* e = find_scene(name);
    ASSERT_NE(e, nullptr);
    const auto file = scene_asset(std::string(name) + ".toml");
    EXPECT_TRUE(same_scene(load_scene_file(file), e->build()));
    EXPECT_NO_THROW(validate_scene(e->build(), name));
  }
}

TEST(FilmScenes, TheFilmsCountsAndTheirLift) {
  const SceneSpec film = film_scene(), liftoff = liftoff_scene();
  EXPECT_EQ(film.balloons.count, 10297);
  EXPECT_EQ(liftoff.balloons.count, 20622);
  EXPECT_EQ(film.birds.count, 200);
  EXPECT_EQ(film.curtains.count, 2);
  // 10,297 balloons in the cloud hold the house where it starts, through their tethers: the
  // closed form of the tethers model over their heights once the canopy has settled (after 2 s;
  // over the layout's own heights, before the canopy settles in its first second, it is 10.26)
  // is within 2% of its start, and so is the house itself (house.mass was chosen from the
  // heights after 20 s: docs/canopy.md).
  EXPECT_EQ(film.house.lift_model, "tethers");
  EXPECT_EQ(film.canopy.shape, "cloud");
  EXPECT_EQ(liftoff.canopy.shape, "cloud");
  const auto hover = [](const SceneSpec& s, int steps, double* house_y) {
    CustomBackend b;
    b.build(s);
    for (int i = 0; i < steps; ++i) b.step(s.dt, {});
    WorldSnapshot snap;
    b.snapshot(snap);
    std::vector<double> heights;
    for (const BalloonView& v : snap.balloons) heights.push_back(v.position.y - snap.house_position.y);
    const double y = forces::tethers_equilibrium_altitude(s, heights);
    std::printf("%s after %d steps: house at %.3f, the tethers' closed form y* = %.3f\n", s.name.c_str(),
                steps, snap.house_position.y, y);
    if (house_y) *house_y = snap.house_position.y;
    return y;
  };
  double film_y = 0.0;
  EXPECT_NEAR(hover(film, 120, &film_y), film.house.position.y, 0.02 * film.house.position.y);
  EXPECT_NEAR(film_y, film.house.position.y, 0.02 * film.house.position.y);
  EXPECT_GT(film.house.position.y, film.ground.height);
  // The lift-off's 20,622 lift it off the ground (at the ground each pulls its net lift, twice
  // the film's count more than three times the house's weight) and carry it above the film's
  // height.
  EXPECT_DOUBLE_EQ(liftoff.house.position.y, liftoff.ground.height);
  EXPECT_GT(liftoff.balloons.count * forces::tether_lift(liftoff, liftoff.ground.height),
            liftoff.house.mass * 0.4 * 3.0);
  EXPECT_GT(hover(liftoff, 0, nullptr), film.house.position.y);
  // Every balloon stays buoyant up to well above the lift-off's canopy (house 24 + 24).
  EXPECT_GT(forces::balloon_buoyancy(film, 48.0).y, film.balloons.mass * 0.4);
}

struct LayoutFigures {
  double worst_overlap = 0.0;  // of the smaller radius
  double worst_excess = 0.0;   // |centre - anchor| - reach, > 0: beyond the string
  double lowest_above_house = 1e9;
  double min_y = 1e9, max_y = -1e9, width = 0.0;
};

LayoutFigures figures(const SceneSpec& s, const std::vector<BalloonInit>& b) {
  LayoutFigures f;
  std::vector<Vec3> c;
  std::vector<double> r;
  double xmin = 1e9, xmax = -1e9;
  for (const BalloonInit& x : b) {
    const Vec3 anchor = s.house.position + x.anchor;
    const Vec3 d = x.position - anchor;
    const Vec3 u = d / glm::length(d);
    c.push_back(x.position);
    c.push_back(x.position - u * x.offset);
    r.push_back(x.radius);
    r.push_back(x.small_radius);
    f.worst_excess = std::max(f.worst_excess, glm::length(d) - x.reach());
    f.min_y = std::min(f.min_y, x.position.y - s.house.position.y);
    f.max_y = std::max(f.max_y, x.position.y - s.house.position.y);
    xmin = std::min(xmin, x.position.x), xmax = std::max(xmax, x.position.x);
    f.lowest_above_house = std::min(f.lowest_above_house, c.back().y - x.small_radius -
                                                              (s.house.position.y + s.house.size.y));
  }
  f.width = xmax - xmin;
  custom::SpatialHash grid;
  std::vector<custom::SpherePair> pairs;
  grid.find_pairs(c, r, 0.0, pairs);
  for (const auto& q : pairs) {
    if ((q.a >> 1) == (q.b >> 1)) continue;
    const double overlap = r[q.a] + r[q.b] - glm::length(c[q.a] - c[q.b]);
    f.worst_overlap = std::max(f.worst_overlap, overlap / std::min(r[q.a], r[q.b]));
  }
  return f;
}

TEST(FilmLayout, TheCanopyStartsOverlapFreeWithinReachAboveTheHouse) {
  for (const SceneSpec& s : {film_scene(), liftoff_scene()}) {
    SCOPED_TRACE(s.name);
    BalloonFactory factory(s);
    const std::vector<BalloonInit> b = factory.initial();
    ASSERT_EQ(static_cast<int>(b.size()), s.balloons.count);
    const LayoutFigures f = figures(s, b);
    EXPECT_LE(f.worst_overlap, 0.0) << "no two balloons overlap";
    EXPECT_LE(f.worst_excess, 1e-9) << "every string reaches its balloon";
    EXPECT_GT(f.lowest_above_house, 0.0) << "the canopy clears the house";
    // The film's canopy: a rounded mass well above the roof, a few house widths across, in the
    // cloud: at least 90% of the centres inside it (the layout puts them all there), within its
    // bounds' heights.
    const CanopyShape* cloud = factory.canopy();
    ASSERT_NE(cloud, nullptr);
    int inside = 0;
    for (const BalloonInit& x : b) inside += cloud->contains(x.position - s.house.position);
    const double share = static_cast<double>(inside) / b.size();
    EXPECT_GE(share, 0.90) << "balloon centres inside the cloud";
    EXPECT_GT(f.min_y, 6.0);
    EXPECT_GE(f.min_y, cloud->lo().y);
    EXPECT_LE(f.max_y, cloud->hi().y);
    EXPECT_GT(f.width, 3.0 * s.house.size.x);
    EXPECT_LT(f.width, 8.0 * s.house.size.x);
    std::printf("%s layout: %.1f units wide, %.1f to %.1f above the house, %.1f%% inside the cloud\n",
                s.name.c_str(), f.width, f.min_y, f.max_y, 100.0 * share);
  }
}

// The cloud reads as the film's canopy, not a ball: wider than it is tall, and deeper than tall
// too, its widest part above its middle (flatter underneath). Measured on the balloons as laid
// out: the spread of their centres along each axis.
TEST(FilmLayout, TheCloudIsWiderThanItIsTall) {
  const SceneSpec s = film_scene();
  const std::vector<BalloonInit> b = BalloonFactory(s).initial();
  Vec3 lo(1e9), hi(-1e9);
  for (const BalloonInit& x : b) lo = glm::min(lo, x.position), hi = glm::max(hi, x.position);
  const Vec3 extent = hi - lo;
  std::printf("film's cloud: %.1f wide, %.1f tall, %.1f deep\n", extent.x, extent.y, extent.z);
  EXPECT_GT(extent.x, 1.4 * extent.y) << "wider than it is tall";
  EXPECT_GT(extent.z, 1.1 * extent.y) << "deeper than it is tall";
}

// The canopy's outline: at heights y (above the centre of the strings' ball, in its radii R)
// the horizontal distance from the canopy's axis within which 98% of the balloons of the band
// |y' - y| < 0.05 R lie, in R.
struct Outline {
  Vec3 centroid;
  std::vector<double> half_width;
};
Outline outline(const SceneSpec& s, const std::vector<BalloonInit>& b, const std::vector<double>& ys) {
  const double R = 0.5 * s.strings.length_jitter;
  const Vec3 chimney = s.house.position + s.house.chimney;
  const double centre_y = chimney.y + s.strings.length + R;
  Outline o{};
  for (const BalloonInit& x : b) o.centroid += x.position / static_cast<double>(b.size());
  for (double y : ys) {
    std::vector<double> d;
    for (const BalloonInit& x : b)
      if (std::abs((x.position.y - centre_y) / R - y) < 0.05)
        d.push_back(std::hypot(x.position.x - o.centroid.x, x.position.z - o.centroid.z) / R);
    std::sort(d.begin(), d.end());
    o.half_width.push_back(d.empty() ? 0.0 : d[static_cast<size_t>(0.98 * (d.size() - 1))]);
  }
  return o;
}

// Tethered buoyant balloons on taut strings of length L rest on the sphere of radius L around
// the chimney, pressed up it into a cap; n(L) dL balloons fill a cap of 2 pi L^2 (1 - cos t) dL
// at the packing's density. When L is drawn as the distance of a point uniform in a ball (the
// "ball" profile), those caps are the ball's slices, filled when the balloons fill the ball at
// the packing's density (the scenes' diameters are chosen so: liftoff's, for twice the
// balloons, is film's times 2^(1/3)). The canopy is then that ball, its outline a circle,
// sqrt(1 - y^2) wide at height y (balloons of a tenth of R blur it by a few hundredths).
TEST(FilmLayout, TheCanopyIsTheBallItsStringsDescribe) {
  const std::vector<double> ys{-0.7, -0.4, 0.0, 0.4, 0.7};
  for (const SceneSpec& s : {without_shape(film_scene()), without_shape(liftoff_scene())}) {
    SCOPED_TRACE(s.name);
    ASSERT_EQ(s.strings.length_profile, "ball");
    const Outline o = outline(s, BalloonFactory(s).initial(), ys);
    const double R = 0.5 * s.strings.length_jitter;
    const Vec3 chimney = s.house.position + s.house.chimney;
    EXPECT_NEAR(o.centroid.x, chimney.x, 0.05 * R);
    EXPECT_NEAR(o.centroid.z, chimney.z, 0.05 * R);
    // A balloon's centre is its knot's string plus about half a balloon further out.
    EXPECT_NEAR(o.centroid.y, chimney.y + s.strings.length + R, 0.1 * R);
    for (size_t i = 0; i < ys.size(); ++i) {
      std::printf("%s: at y = %+.1f R the canopy is %.2f R wide (a ball: %.2f R)\n", s.name.c_str(),
                  ys[i], o.half_width[i], std::sqrt(1.0 - ys[i] * ys[i]));
      EXPECT_NEAR(o.half_width[i], std::sqrt(1.0 - ys[i] * ys[i]), 0.08) << "at y = " << ys[i] << " R";
    }
  }
}

// With lengths uniform in [L0, L0 + J] each shell holds the same number of balloons, so its cap
// has 1 - cos t ~ 1 / L^2 and a radius L sin t that is nearly the same at every height: an
// upright cylinder, flat on top (the old `film`'s boxy canopy, and why it had a ball before
// its cloud).
TEST(FilmLayout, UniformLengthsGiveAnUprightCylinder) {
  SceneSpec s = without_shape(film_scene());
  s.strings.length_profile = "uniform";
  const std::vector<double> ys{-0.5, 0.0, 0.5};
  const Outline o = outline(s, BalloonFactory(s).initial(), ys);
  for (size_t i = 0; i < ys.size(); ++i)
    std::printf("uniform: at y = %+.1f R the canopy is %.2f R wide\n", ys[i], o.half_width[i]);
  EXPECT_NEAR(o.half_width[0] / o.half_width[1], 1.0, 0.1);
  EXPECT_NEAR(o.half_width[2] / o.half_width[1], 1.0, 0.1);
}

TEST(FilmLayout, SmallCountsStartOverlapFreeToo) {
  for (int n : {1, 5, 50, 400}) {
    SCOPED_TRACE(n);
    SceneSpec s = seed_scene();
    s.balloons.count = n;
    const LayoutFigures f = figures(s, BalloonFactory(s).initial());
    EXPECT_LE(f.worst_overlap, 0.0);
    EXPECT_LE(f.worst_excess, 1e-9);
    EXPECT_GT(f.lowest_above_house, 0.0);
  }
}

TEST(FilmLayout, IsDeterministicAndSpawnsAfterItTheSameBalloons) {
  SceneSpec s = film_scene();
  s.balloons.count = 2000;
  BalloonFactory a(s), b(s);
  const auto la = a.initial(), lb = b.initial();
  ASSERT_EQ(la.size(), lb.size());
  for (size_t i = 0; i < la.size(); ++i) {
    EXPECT_EQ(la[i].position, lb[i].position) << i;
    EXPECT_EQ(la[i].string_length, lb[i].string_length) << i;
  }
  const BalloonInit sa = a.spawn(s.house.position), sb = b.spawn(s.house.position);
  EXPECT_EQ(sa.position, sb.position);
  EXPECT_EQ(sa.velocity, sb.velocity);
}

}  // namespace
}  // namespace lahaut
