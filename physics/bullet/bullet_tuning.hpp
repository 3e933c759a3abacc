// How BulletBackend uses Bullet: the choices that make a canopy of thousands of balloons cheap
// without changing what is simulated. The tuned defaults are what `bullet` runs; plain() is a
// straightforward use of Bullet (every default kept) that `bullet-plain` runs as the reference
// the tuned backend is measured against.
#pragma once

namespace lahaut::bullet {

enum class BroadphaseKind { kDbvt, kAxisSweep };

struct Tuning {
  // Objects that collide with nothing (strings, curtains: an empty filter mask) are kept out of the
  // broadphase's tree. Bullet would otherwise test every moving string's long box against the
  // whole tree each tick, only to have the filter reject every pair it finds.
  bool park_unfiltered = true;
  // Balloon-balloon pairs go to a dedicated two-sphere algorithm (4 sphere-sphere tests, one
  // manifold, contacts kept from tick to tick for warm starting) instead of Bullet's general
  // compound-compound algorithm (a tree per compound, one child algorithm and manifold per child
  // pair, all of them allocated when the pair appears).
  bool balloon_pair_algorithm = true;
  // Contacts between balloon spheres are created this far apart (fraction of the smaller radius)
  // so the solver stops an approach before it becomes an overlap (speculative contacts).
  double speculative_margin = 0.1;
  // The strings are constraints of Bullet's solver (bullet_tether.hpp), solved with the contacts;
  // the projection of the tethers after each tick stays as a safety net.
  //
  // What is still rewritten after each tick, and why it is not (yet) a constraint Bullet solves:
  // - enforce_tethers' hold_centre: with the tether rows in the solver it only acts where ten
  //   sequential-impulse iterations left a string longer than its length (a canopy of thousands
  //   pressing outward on its outer balloons), and in the plain reference it is the only
  //   tether; whether the rows alone keep the 2% stretch bound on `film` is not measured yet
  //   (left for the Bullet speed work of issue 16, which needs that answer too). It hands the
  //   house the momentum it takes from the balloon (house.lift_model "tethers"), so momentum
  //   balances; a position projection, it does not conserve energy, which the soundness watch's
  //   energy bound allows for (docs/robustness.md).
  // - hold_knot: turns a balloon only on a gross miss (its knot beyond kKnotTolerance of the
  //   string's length), which a solver row at the knot already prevents in all but a crowd.
  // - clamp_house_to_ground: Bullet's ground contact leaves the house a sliver (its contact slop)
  //   below the ground, which a split impulse or a higher ERP shrinks but does not remove, and
  //   the house must never be below the ground. Its velocity change is only the downward speed
  //   it removes, the ground's reaction, which a contact would give too.
  bool tether_constraints = true;
  double tether_erp = 0.5;
  // Sequential-impulse iterations per tick (Bullet's default: 10).
  int solver_iterations = 10;
  double erp = 0.2;               // Baumgarte factor of shallow contacts (Bullet's default)
  double erp2 = 0.2;              // split-impulse factor of deep contacts (Bullet's default)
  double split_threshold = -0.04; // contacts deeper than this use the split impulse (default)
  // Sweep and prune (btAxisSweep3, 32-bit) rather than the dbvt: the canopy moves coherently, so
  // its sorted axes change little from tick to tick, and with the strings parked every object
  // in it is a balloon-sized box (10% fewer instructions per step than the dbvt at 2,000
  // balloons, 7% at 10,297).
  BroadphaseKind broadphase = BroadphaseKind::kAxisSweep;
  // Bullet sorts every tick's manifolds by island so as to solve islands apart and skip sleeping
  // ones; a canopy in contact is one island, so while nothing sleeps the sort (a tenth of the
  // step at 2,000 balloons) buys nothing and everything goes to the solver as one group.
  bool one_group_while_awake = true;
  // Balloons may fall asleep (Bullet's islands) while the house hovers; the house moving, a
  // control or an added or released balloon wakes them, and the ropes of sleeping balloons are
  // not stepped.
  bool sleeping = true;
  double sleep_linear = 0.12;   // below these speeds for Bullet's 2 s a balloon may sleep
  double sleep_angular = 0.2;
  double wake_house_speed = 0.02;  // the house faster than this wakes every balloon...
  double wake_house_drift = 0.01;  // ... as does its drifting this far from where they fell asleep
  // Balloon removals (released balloons leaving) are batched: the pair cache is swept once for
  // the whole batch instead of twice per removed object.
  bool batch_removal = true;
  // Soft bodies that are only links (the strings) are solved by Bullet's link solver directly,
  // without btSoftBody::solveConstraints's empty cluster passes (see bullet_soft_solver.hpp).
  bool lean_soft_solver = true;
  // Strings: ropes pinned at both ends, links solved by position iterations. The links' stiffness
  // is mapped per tick (bullet_materials.hpp), so that the iteration count barely changes the
  // strings (bullet_rope_test: lengths within 0.01% from 1 to 8 iterations); 2 instead of the
  // previous 4 halves the link solver's work.
  int rope_iterations = 2;
  // The plain reference adds every object with Bullet's default filter (everything collides
  // with everything): the strings are paired with every balloon their boxes overlap, and Bullet
  // runs a soft-rigid algorithm per pair that finds nothing (the strings' own contacts are off in
  // both: see make_rope).
  bool default_filter = false;

  static Tuning plain() {
    Tuning t;
    t.park_unfiltered = false;
    t.balloon_pair_algorithm = false;
    t.speculative_margin = 0.0;
    t.tether_constraints = false;
    t.solver_iterations = 10;
    t.broadphase = BroadphaseKind::kDbvt;
    t.one_group_while_awake = false;
    t.sleeping = false;
    t.batch_removal = false;
    t.lean_soft_solver = false;
    t.default_filter = true;
    t.rope_iterations = 4;  // what the backend used before it was tuned
    return t;
  }
};

}  // namespace lahaut::bullet
