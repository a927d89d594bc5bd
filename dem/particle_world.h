#pragma once

// A Bullet world set up for mm-scale ore: spheres per size class, convex-hull walls
// (static or kinematic), the contact mapping of contact_law.h applied per contact point,
// and the constant adhesion force applied every step.
//
// Scale (docs/platform-notes.md): Bullet is tuned for metre-sized bodies. Its margins and
// thresholds (gContactBreakingThreshold 0.02, gDbvtMargin 0.05, convex margin 0.04) and the
// absolute tolerances inside its GJK/EPA narrowphase (1e-4) are in world units. In metres
// the first turn nearly every pair of mm particles into a broadphase pair, and the second
// let a lip sweep a 2.5 mm sphere's centre inside it before any contact was reported
// (measured: 1.4 mm deep, docs/dem.md). So Bullet works in scaled units, 1 unit = 1 mm
// (kBulletUnitsPerMetre); this class's interface stays in SI and converts. In those units
// the contact breaking threshold is the adhesive distance (absolute, not relative to the
// shape: pairs closer than that must reach the adhesion loop, and it doubles as the
// speculative-contact distance), the leaf margin 0.5 mm and the wall margin 0.01 mm. These
// are process-wide Bullet globals, installed by a BulletGlobals object (bullet_globals.h)
// that must be alive, with StageBulletGlobals' values, for as long as the world is.

#include <cstdint>
#include <memory>
#include <vector>

#include "btBulletDynamicsCommon.h"
#include "dem/bullet_globals.h"
#include "dem/contact_law.h"
#include "dem/contact_table.h"
#include "dem/dem_config.h"
#include "dem/task_scheduler.h"

namespace sampleline::dem {

/// Bullet length unit: 1 mm (mass stays in kg, time in s).
constexpr double kBulletUnitsPerMetre = 1000.0;

/// What the contact callback and the adhesion loop know about a body.
struct BodyTag {
  const ContactTable* table = nullptr;
  int table_index = 0;  // class index, or the table's sampler / belt index
  int particle = -1;    // particle slot, -1 for a wall
  int wall = -1;        // wall index, -1 for a particle
};

struct Particle {
  std::int64_t id = 0;  // stable id, independent of the slot
  int class_index = 0;
  double radius_m = 0.0;
  double mass_kg = 0.0;
  int slow_steps = 0;     // consecutive steps slower than the rest speed relative to the cutter
  bool in_chute = false;  // has passed below the lips inside the throat
  /// Carried kinematically (ParticleWorld::Carry): at carry_velocity (Bullet units) from
  /// carry_anchor (Bullet units, double: no rounding accumulates) at step carry_step.
  bool carried = false;
  int carried_index = -1;  // its place in ParticleWorld's list of carried slots
  btVector3 carry_velocity{0, 0, 0};
  double carry_anchor[3] = {0.0, 0.0, 0.0};
  std::int64_t carry_step = 0;
  BodyTag tag;
  std::unique_ptr<btRigidBody> body;
};

struct Wall {
  SurfaceKind kind = SurfaceKind::kSampler;
  bool kinematic = false;
  std::vector<btVector3> local_points;  // m
  /// Face planes in the wall frame (m): (nx, ny, nz, d), n outward, n.x + d = signed distance.
  std::vector<btVector4> planes;
  BodyTag tag;
  std::unique_ptr<btConvexHullShape> shape;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> body;
  btVector3 linear_velocity{0, 0, 0};   // Bullet units
  btVector3 angular_velocity{0, 0, 0};  // rad/s
};

/// Counters the tests and the benchmark read.
struct WorldStats {
  std::int64_t steps = 0;
  /// Particle-steps the solver integrated (carried particles are not counted).
  std::int64_t particle_steps = 0;
  /// Particle-steps of carried particles (moved rigidly, not integrated).
  std::int64_t carried_particle_steps = 0;
  /// Largest overlap of a particle into a wall, as a fraction of its radius (1 or more
  /// means the centre was inside the wall: the particle tunnelled).
  double max_wall_penetration_fraction = 0.0;
  std::int64_t max_broadphase_pairs = 0;
};

class ParticleWorld {
 public:
  /// `globals` must hold StageBulletGlobals(table.law(), &scheduler) and outlive the world.
  /// @throws std::invalid_argument on a non-positive time step or iteration count.
  /// @throws std::logic_error when `globals` holds other values.
  ParticleWorld(const DemConfig& config, const ContactTable& table, DemTaskScheduler& scheduler,
                const BulletGlobals& globals);
  ~ParticleWorld();
  ParticleWorld(const ParticleWorld&) = delete;
  ParticleWorld& operator=(const ParticleWorld&) = delete;

  /// Adds a sphere of class `class_index`; returns its slot.
  int AddParticle(int class_index, std::int64_t id, const btVector3& position,
                  const btVector3& velocity);
  void RemoveParticle(int slot);
  /// Adds a convex wall from its corner points (wall frame) at `pose`.
  int AddWall(const std::vector<btVector3>& local_points, SurfaceKind kind, const btTransform& pose,
              bool kinematic);
  /// Pose a kinematic wall reaches at the end of the next Step, and its velocity over the
  /// step (m/s of the wall frame's origin, rad/s). Bullet would derive the velocity from
  /// the pose change, but in single precision a rotor's 3e-4 rad per step rounds to no
  /// rotation at all (cos of it is 1.0f): particles on the lips saw a still surface.
  void SetWallTarget(int wall, const btTransform& pose, const btVector3& linear_m_per_s,
                     const btVector3& angular_rad_per_s);

  /// One fixed step: the contact law's adhesion forces, then exactly one Bullet substep
  /// (checked: Bullet would otherwise silently drop time).
  void Step();

  /// Signed distance (m) from a world point (m) to a wall's surface (> 0 outside); exact
  /// where the nearest feature is a face, a lower bound near edges and corners.
  double WallDistance(int wall, const btVector3& point) const;

  /// Moves a particle rigidly by `delta_m` (m), its velocity and spin kept: a rigid belt
  /// carrying its pile without relative motion (the belt-transfer experiment's kinematic ride).
  /// A carried particle stays carried, from the moved anchor.
  void Translate(int slot, const btVector3& delta_m);

  /// Carries a particle kinematically at `velocity_m_per_s` from where it is (a belt
  /// carrying it without relative motion, docs/segregation.md "Shortcuts"): it leaves the
  /// solver (not integrated; infinite mass in its contacts, which see it move at that
  /// velocity; no pairs with walls or other carried particles) and every Step moves it
  /// rigidly to anchor + velocity * elapsed time. No-op when already carried.
  void Carry(int slot, const btVector3& velocity_m_per_s);
  /// Makes a carried particle dynamic again at its carry velocity, without spin. No-op when
  /// it is not carried.
  void Release(int slot);
  bool carried(int slot) const { return particle(slot).carried; }
  int carried_count() const { return static_cast<int>(carried_.size()); }

  /// State of a particle and pose of a wall, in SI units.
  btVector3 Position(int slot) const;
  btVector3 Velocity(int slot) const;
  btTransform Transform(int slot) const;
  btTransform WallPose(int wall) const;

  const std::vector<int>& active() const { return active_; }
  Particle& particle(int slot) { return *particles_.at(static_cast<std::size_t>(slot)); }
  const Particle& particle(int slot) const {
    return *particles_.at(static_cast<std::size_t>(slot));
  }
  const Wall& wall(int index) const { return *walls_.at(static_cast<std::size_t>(index)); }
  int wall_count() const { return static_cast<int>(walls_.size()); }
  int BroadphasePairCount() const;
  int ContactPointCount() const;
  const WorldStats& stats() const { return stats_; }
  double time_step_s() const { return config_.time_step_s; }
  btDiscreteDynamicsWorld& bullet() { return *world_; }

 private:
  struct PairForce {
    btRigidBody* a = nullptr;
    btRigidBody* b = nullptr;  // null: a wall (kinematic or static, takes no force)
    btVector3 force_on_a{0, 0, 0};
  };
  /// For every broadphase pair: the geometry (gap, normal) here, the force from the law.
  void ApplyPairForces();
  static void PreTick(btDynamicsWorld* world, btScalar time_step);

  DemConfig config_;
  const ContactTable& table_;
  DemTaskScheduler& scheduler_;
  // Declaration order = reverse destruction order: the world goes first, then bodies, then
  // shapes and the world's parts.
  std::vector<std::unique_ptr<btSphereShape>> spheres_;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;  // a ShallowContactDispatcher
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::vector<std::unique_ptr<Particle>> particles_;
  std::vector<std::unique_ptr<Wall>> walls_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<int> active_;   // slots of particles in the world, ascending
  std::vector<int> carried_;  // slots of carried particles, in no particular order
  /// Rigid motion of the carried particles to their pose at the end of the step just taken.
  void MoveCarried();
  /// Takes a particle off the carried list (its body is left as it is).
  void ForgetCarried(Particle& p);
  std::vector<PairForce> pair_forces_;
  std::vector<double> chunk_penetration_;
  WorldStats stats_;
};

/// The Bullet globals this stage's worlds need for `law` (bounding boxes grown by its
/// adhesion range, the mm scale's leaf margin, the per-pair contact callback) with
/// `scheduler` as Bullet's task scheduler.
BulletGlobalSettings StageBulletGlobals(const ContactLaw& law, DemTaskScheduler* scheduler);

}  // namespace sampleline::dem
