// The Bullet world behind BulletBackend and the objects in it, plus the functions each part
// (world, balloons, ropes, curtains, stats, snapshot) implements in its own file.
#pragma once

#include <BulletSoftBody/btDefaultSoftBodySolver.h>
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "air_gusts.hpp"
#include "backend.hpp"
#include "balloon_factory.hpp"
#include "string_capsules.hpp"
#include "bullet_broadphase.hpp"
#include "bullet_tuning.hpp"
#include "divergence.hpp"
#include "string_capsules.hpp"

namespace lahaut::bullet {

// Collision groups: strings and curtains are in kClothGroup with an empty mask, so the
// broadphase never pairs them with anything.
enum CollisionGroup : int { kGroundGroup = 1, kHouseGroup = 2, kBalloonGroup = 4, kClothGroup = 8 };
enum BodyKind : int { kGroundKind = 1, kHouseKind = 2, kBalloonKind = 3 };

inline constexpr double kGroundThickness = 1.0;
inline constexpr double kBalloonFriction = 0.3;
// Per second, Bullet's (1 - d)^dt: 0.95 removes about 95% of a spin each second.
inline constexpr double kBalloonAngularDamping = 0.95;
// With the strings in the solver, the knot is put back within the string's length by turning
// the balloon only when the solver missed by more than this fraction of the length.
inline constexpr double kKnotTolerance = 0.01;
inline constexpr double kMaxSpeed = 1e3;     // beyond this a body or node has diverged
inline constexpr double kMaxDistance = 1e6;  // ... and beyond this distance from the origin

struct Balloon {
  BalloonInit init;
  std::unique_ptr<btSphereShape> big, small;
  std::unique_ptr<btCompoundShape> shape;
  std::unique_ptr<btRigidBody> body;
  std::unique_ptr<btSoftBody> rope;  // node 0 at the anchor, last node at the knot
  std::unique_ptr<btTypedConstraint> tether;  // while attached, when tuning.tether_constraints
  bool attached = true;
  double released_at = 0.0;
};

struct Curtain {
  std::unique_ptr<btSoftBody> cloth;  // node (col, row) is index row * cols + col; row 0 on the rod
  Vec3 rod;                           // rod centre, house frame
  Vec2 size;                          // [width, height] at rest (CurtainSpec::size_of)
  btSoftBody::Material* structural = nullptr;  // owned by cloth
  btSoftBody::Material* shear = nullptr;
  btSoftBody::Material* bend = nullptr;
};

struct Scene {
  SceneSpec spec;
  Tuning tuning;
  std::unique_ptr<BalloonFactory> factory;  // refers to spec

  std::unique_ptr<btSoftBodyRigidBodyCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btCollisionAlgorithmCreateFunc> pair_create;  // balloon-balloon, when tuned
  std::unique_ptr<PairCache> pair_cache;                         // when tuned; else the broadphase's
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDefaultSoftBodySolver> soft_solver;
  std::unique_ptr<btSoftRigidDynamicsWorld> world;
  std::unique_ptr<btSoftBodyWorldInfo> curtain_info;  // curtains fall with their own gravity

  std::unique_ptr<btBoxShape> ground_shape;
  std::unique_ptr<btCollisionShape> house_shape;  // a box, or a house mesh's hull (bullet_house_shape)
  std::unique_ptr<btRigidBody> ground, house;
  std::vector<std::unique_ptr<Balloon>> balloons;  // live ones, in the order they were attached
  std::vector<Curtain> curtains;

  Vec3 thrust{0.0};
  double time = 0.0;
  // The impulse the tethers gave the house in this step (house.lift_model "tethers"): the
  // solver's rows and the after-tick hold; stats.house_pull is it over the step.
  Vec3 pull_impulse{0.0};
  AirGusts gusts;  // follows spec.air and spec.seed, at each step; sampled at time
  // Sleeping (tuning.sleeping): whether the balloons were put to sleep, and where the house was.
  bool asleep = false;
  Vec3 asleep_at{0.0};
  bool wake_request = false;  // a control or an added / released balloon this step
  double h = 1.0 / 60.0;  // the tick length the soft-body materials were mapped for
  StepStats stats;
  // max_string_penetration over the last steps (bullet_rope_collisions.cpp); stats_steps counts
  // compute_stats calls since the build, its phase.
  string_capsules::RollingMeasure string_measure;
  int64_t stats_steps = 0;
  SoundnessWatch watch;  // finite but garbage (divergence.hpp): watch_soundness after each step

  Scene() = default;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  ~Scene();
};

// bullet_world.cpp
void create_world(Scene& s);  // world, ground, house, tick callbacks
Vec3 house_base(const Scene& s);
Vec3 house_velocity(const Scene& s);
void apply_house_forces(Scene& s);
void clamp_house_to_ground(Scene& s);

// bullet_balloons.cpp
void add_balloon(Scene& s, const BalloonInit& init);
void remove_balloon(Scene& s, size_t index);
void remove_balloons(Scene& s, const std::vector<size_t>& indices);  // one sweep of the pairs
void release_last_attached(Scene& s);
void remove_expired_balloons(Scene& s);
void apply_balloon_forces(Scene& s, double dt);  // dt: the tick's
void enforce_tethers(Scene& s);
void add_tether_pull(Scene& s);  // the last tick's rows, into pull_impulse
int attached_count(const Scene& s);
// The attached balloons' lift factors added up (forces::balloon_lift_factor; the count when
// canopy.size_by_height is off).
double attached_lift_units(const Scene& s);
btVector3 balloon_axis(const Balloon& b);
btVector3 knot_position(const Balloon& b);
void apply_balloon_materials(Scene& s);

// bullet_ropes.cpp
std::unique_ptr<btSoftBody> make_rope(Scene& s, const Balloon& b);
void free_rope_start(Scene& s, Balloon& b);
void pin_ropes(Scene& s);
void apply_rope_material(const Scene& s, btSoftBody& rope);

// bullet_rope_collisions.cpp (strings.collide, max_string_penetration)
void collide_ropes(Scene& s);             // after each tick
double rope_penetration(Scene& s);  // in string radii, over the last steps (RollingMeasure)

// bullet_curtains.cpp
void create_curtains(Scene& s);
void apply_curtain_forces(Scene& s);
void pin_curtains(Scene& s);
void apply_curtain_materials(Scene& s);

// bullet_sleep.cpp
void update_sleep(Scene& s);  // after a step: wake everything if the house moved, sync the ropes

// bullet_stats.cpp
bool check_divergence(Scene& s);  // fills stats.diverged / divergence
void compute_stats(Scene& s);
void watch_soundness(Scene& s);  // after compute_stats, once per step

// bullet_snapshot.cpp
void fill_snapshot(const Scene& s, WorldSnapshot& out);
uint64_t hash_state(const Scene& s);

}  // namespace lahaut::bullet
