#include "dem/particle_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "BulletCollision/BroadphaseCollision/btDbvtBroadphase.h"
#include "BulletCollision/CollisionDispatch/btManifoldResult.h"

namespace sampleline::dem {
namespace {

constexpr double kS = kBulletUnitsPerMetre;
// Bullet grows a convex hull by its margin; 10 um keeps GJK well-conditioned and the
// planes below include it, so the adhesion gap and the penetration check see the surface
// Bullet collides with.
constexpr double kWallMarginM = 1e-5;
constexpr double kLeafMarginM = 5e-4;

btScalar ToB(double si) { return static_cast<btScalar>(si * kS); }
btVector3 ToB(const btVector3& si) { return si * static_cast<btScalar>(kS); }
btVector3 ToSi(const btVector3& b) { return b / static_cast<btScalar>(kS); }
btTransform ToB(const btTransform& si) { return btTransform(si.getBasis(), ToB(si.getOrigin())); }
btTransform ToSi(const btTransform& b) { return btTransform(b.getBasis(), ToSi(b.getOrigin())); }

// Bullet calls this for every contact point it adds or refreshes on a pair where one body
// asked for it (CF_CUSTOM_MATERIAL_CALLBACK): it replaces Bullet's own combination rules
// (product of frictions, etc.) by the study's per-pair values. Pure function of the two
// tags: safe from any thread, no exception can escape.
bool OnContactAdded(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                    const btCollisionObjectWrapper* w1, int, int) {
  const auto* t0 = static_cast<const BodyTag*>(w0->getCollisionObject()->getUserPointer());
  const auto* t1 = static_cast<const BodyTag*>(w1->getCollisionObject()->getUserPointer());
  if (t0 == nullptr || t1 == nullptr || t0->table == nullptr) return false;
  const BulletContactParams p = t0->table->Params(t0->table_index, t1->table_index,
                                                  static_cast<double>(cp.getDistance()) / kS);
  cp.m_combinedFriction = static_cast<btScalar>(p.friction);
  cp.m_combinedRollingFriction = ToB(p.rolling_friction_m);  // a lever arm: a length
  cp.m_combinedSpinningFriction = 0;
  cp.m_combinedRestitution = static_cast<btScalar>(p.restitution);
  if (p.soft) {
    // N/m = kg/s^2 and N s/m = kg/s: the same numbers in mm units.
    cp.m_combinedContactStiffness1 = static_cast<btScalar>(p.stiffness_n_per_m);
    cp.m_combinedContactDamping1 = static_cast<btScalar>(p.damping_n_s_per_m);
    cp.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
  }
  return true;
}

// Bullet keeps a contact point while the surfaces are closer than the manifold's breaking
// threshold, and solves a point with a positive gap as a speculative contact, which in its
// sequential-impulse solver eats the restitution (the bounce is spent closing the gap:
// a drop test gave e = 0.0002 instead of 0.3). The bounding boxes still grow by the
// adhesive distance (gContactBreakingThreshold, for the adhesion loop); the manifolds only
// keep points that touch.
class ShallowContactDispatcher : public btCollisionDispatcher {
 public:
  using btCollisionDispatcher::btCollisionDispatcher;
  btPersistentManifold* getNewManifold(const btCollisionObject* b0,
                                       const btCollisionObject* b1) override {
    btPersistentManifold* m = btCollisionDispatcher::getNewManifold(b0, b1);
    m->setContactBreakingThreshold(ToB(kManifoldThresholdM));
    return m;
  }
  static constexpr double kManifoldThresholdM = 1e-6;
};

}  // namespace

BulletGlobalSettings StageBulletGlobals(const ContactLaw& law, DemTaskScheduler* scheduler) {
  BulletGlobalSettings s;
  // Bounding boxes grow by this much: pairs whose gap is under the adhesive distance must
  // reach the pair loop, and nothing much farther should.
  s.contact_breaking_threshold = ToB(law.adhesion_range_m());
  s.dbvt_margin = ToB(kLeafMarginM);
  s.contact_added = &OnContactAdded;
  s.task_scheduler = scheduler;
  return s;
}

ParticleWorld::ParticleWorld(const DemConfig& config, const ContactTable& table,
                             DemTaskScheduler& scheduler, const BulletGlobals& globals)
    : config_(config), table_(table), scheduler_(scheduler) {
  if (!(config.time_step_s > 0.0) || config.solver_iterations < 1) {
    throw std::invalid_argument("ParticleWorld: time step must be > 0 s and iterations >= 1");
  }
  if (config.time_step_s > table.max_time_step_s()) {
    throw std::invalid_argument("ParticleWorld: time step " + std::to_string(config.time_step_s) +
                                " s does not resolve the " + table.law().name() +
                                " contacts (at most " + std::to_string(table.max_time_step_s()) +
                                " s)");
  }
  if (!(globals.settings() == StageBulletGlobals(table.law(), &scheduler)) ||
      !(BulletGlobalSettings::Current() == globals.settings())) {
    throw std::logic_error(
        "ParticleWorld: Bullet's globals do not hold this stage's values (contact law range, "
        "leaf margin, contact callback, task scheduler)");
  }
  for (int i = 0; i < table.size() - 2; ++i) {
    spheres_.push_back(std::make_unique<btSphereShape>(ToB(table.side(i).radius_m)));
  }
  collision_config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<ShallowContactDispatcher>(collision_config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                     solver_.get(), collision_config_.get());
  world_->setGravity(btVector3(0, 0, ToB(-kGravityMPerS2)));
  world_->setInternalTickCallback(&ParticleWorld::PreTick, this, true);
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = config.solver_iterations;
  // Bullet corrects overlaps shallower than this threshold through the velocity (Baumgarte),
  // which adds a rebound of erp * overlap / dt: at dt = 0.16 ms a 0.1 mm overlap gives
  // 0.1 m/s, a third of a 1 m/s impact's true rebound. Every overlap goes through the split
  // impulse instead (position only), so the rebound is the restitution's alone.
  // A soft law's springs act through the velocity: no split impulse for them.
  info.m_splitImpulse = table.law().soft() ? 0 : 1;
  info.m_splitImpulsePenetrationThreshold = static_cast<btScalar>(1e30);
  info.m_linearSlop = 0;
  // Bullet's 0.2 (m/s at metre scale) would be 0.2 mm/s here: keep 0.05 m/s, below which an
  // impact does not bounce (resting contacts stay quiet).
  info.m_restitutionVelocityThreshold = ToB(0.05);
  chunk_penetration_.assign(static_cast<std::size_t>(scheduler.getNumThreads()), 0.0);
}

ParticleWorld::~ParticleWorld() {
  for (int slot : active_) world_->removeRigidBody(particle(slot).body.get());
  for (auto& w : walls_) world_->removeRigidBody(w->body.get());
}

int ParticleWorld::AddParticle(int class_index, std::int64_t id, const btVector3& position,
                               const btVector3& velocity) {
  if (class_index < 0 || class_index >= static_cast<int>(spheres_.size())) {
    throw std::invalid_argument("AddParticle: class index " + std::to_string(class_index) +
                                " out of range");
  }
  auto p = std::make_unique<Particle>();
  const ContactSide& side = table_.side(class_index);
  p->id = id;
  p->class_index = class_index;
  p->radius_m = side.radius_m;
  p->mass_kg = side.mass_kg;
  btSphereShape* shape = spheres_[static_cast<std::size_t>(class_index)].get();
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(static_cast<btScalar>(side.mass_kg), inertia);
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(side.mass_kg), nullptr, shape,
                                                inertia);
  info.m_startWorldTransform.setIdentity();
  info.m_startWorldTransform.setOrigin(ToB(position));
  p->body = std::make_unique<btRigidBody>(info);
  p->body->setLinearVelocity(ToB(velocity));
  p->body->setActivationState(DISABLE_DEACTIVATION);
  p->body->setCollisionFlags(p->body->getCollisionFlags() |
                             btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  const int slot = static_cast<int>(particles_.size());
  p->tag = BodyTag{&table_, class_index, slot, -1};
  p->body->setUserPointer(&p->tag);
  world_->addRigidBody(p->body.get());
  particles_.push_back(std::move(p));
  active_.push_back(slot);  // slots only grow: active_ stays ascending
  return slot;
}

void ParticleWorld::RemoveParticle(int slot) {
  auto it = std::lower_bound(active_.begin(), active_.end(), slot);
  if (it == active_.end() || *it != slot) {
    throw std::logic_error("RemoveParticle: slot " + std::to_string(slot) + " is not active");
  }
  active_.erase(it);
  ForgetCarried(particle(slot));
  world_->removeRigidBody(particle(slot).body.get());
  particles_[static_cast<std::size_t>(slot)]->body.reset();
}

int ParticleWorld::AddWall(const std::vector<btVector3>& local_points, SurfaceKind kind,
                           const btTransform& pose, bool kinematic) {
  if (kind == SurfaceKind::kParticle || local_points.size() < 4) {
    throw std::invalid_argument("AddWall: a wall is a sampler or belt hull of >= 4 points");
  }
  auto w = std::make_unique<Wall>();
  w->kind = kind;
  w->kinematic = kinematic;
  w->local_points = local_points;
  w->shape = std::make_unique<btConvexHullShape>();
  for (const auto& pt : local_points) w->shape->addPoint(ToB(pt), false);
  // The margin first: the cached bounding box is computed with the margin of the moment.
  w->shape->setMargin(ToB(kWallMarginM));
  w->shape->recalcLocalAabb();
  // Face planes: every plane through three corners with all corners on its inner side
  // (a handful of corners: the cubic search is cheap and needs no hull library).
  const std::size_t np = local_points.size();
  for (std::size_t i = 0; i < np; ++i) {
    for (std::size_t j = i + 1; j < np; ++j) {
      for (std::size_t k = j + 1; k < np; ++k) {
        btVector3 n = (local_points[j] - local_points[i]).cross(local_points[k] - local_points[i]);
        if (n.length() < static_cast<btScalar>(1e-10)) continue;
        n.normalize();
        btScalar d = -n.dot(local_points[i]);
        int above = 0;
        int below = 0;
        for (const auto& p : local_points) {
          const btScalar sd = n.dot(p) + d;
          above += sd > static_cast<btScalar>(1e-7) ? 1 : 0;
          below += sd < static_cast<btScalar>(-1e-7) ? 1 : 0;
        }
        if (above > 0 && below > 0) continue;
        if (above > 0) {  // make the normal point outward
          n = -n;
          d = -d;
        }
        bool duplicate = false;
        for (const auto& q : w->planes) {
          duplicate = duplicate ||
                      (btVector3(q.x(), q.y(), q.z()).dot(n) > static_cast<btScalar>(1 - 1e-6) &&
                       std::fabs(q.w() - d) < static_cast<btScalar>(1e-7));
        }
        if (!duplicate) {
          w->planes.emplace_back(n.x(), n.y(), n.z(), d - static_cast<btScalar>(kWallMarginM));
        }
      }
    }
  }
  if (w->planes.size() < 4) throw std::invalid_argument("AddWall: the corners span no solid");
  w->motion = std::make_unique<btDefaultMotionState>(ToB(pose));
  btRigidBody::btRigidBodyConstructionInfo info(0, w->motion.get(), w->shape.get());
  w->body = std::make_unique<btRigidBody>(info);
  if (kinematic) {
    w->body->setCollisionFlags(w->body->getCollisionFlags() |
                               btCollisionObject::CF_KINEMATIC_OBJECT);
    w->body->setActivationState(DISABLE_DEACTIVATION);
  }
  const int index = static_cast<int>(walls_.size());
  w->tag =
      BodyTag{&table_, kind == SurfaceKind::kSampler ? table_.sampler_index() : table_.belt_index(),
              -1, index};
  w->body->setUserPointer(&w->tag);
  world_->addRigidBody(w->body.get());
  walls_.push_back(std::move(w));
  return index;
}

void ParticleWorld::SetWallTarget(int wall, const btTransform& pose,
                                  const btVector3& linear_m_per_s,
                                  const btVector3& angular_rad_per_s) {
  Wall& w = *walls_.at(static_cast<std::size_t>(wall));
  if (!w.kinematic) throw std::logic_error("SetWallTarget: wall is static");
  w.motion->m_graphicsWorldTrans = ToB(pose);
  w.linear_velocity = ToB(linear_m_per_s);
  w.angular_velocity = angular_rad_per_s;
}

// Runs inside Bullet's substep after it has derived the kinematic velocities from the
// pose change (saveKinematicState) and before the solver reads them: put the exact ones.
void ParticleWorld::PreTick(btDynamicsWorld* world, btScalar /*time_step*/) {
  auto* self = static_cast<ParticleWorld*>(world->getWorldUserInfo());
  for (auto& w : self->walls_) {
    if (!w->kinematic) continue;
    w->body->setLinearVelocity(w->linear_velocity);
    w->body->setAngularVelocity(w->angular_velocity);
  }
  for (int slot : self->carried_) {
    Particle& p = self->particle(slot);
    p.body->setLinearVelocity(p.carry_velocity);
    p.body->setAngularVelocity(btVector3(0, 0, 0));
  }
}

void ParticleWorld::Translate(int slot, const btVector3& delta_m) {
  Particle& p = particle(slot);
  btRigidBody& body = *p.body;
  btTransform t = body.getWorldTransform();
  t.setOrigin(t.getOrigin() + ToB(delta_m));
  body.setWorldTransform(t);
  body.setInterpolationWorldTransform(t);
  world_->updateSingleAabb(&body);
  if (p.carried) {
    for (int i = 0; i < 3; ++i) p.carry_anchor[i] += static_cast<double>(delta_m[i]) * kS;
  }
}

void ParticleWorld::ForgetCarried(Particle& p) {
  if (!p.carried) return;
  const int last = carried_.back();
  carried_[static_cast<std::size_t>(p.carried_index)] = last;
  particle(last).carried_index = p.carried_index;
  carried_.pop_back();
  p.carried = false;
  p.carried_index = -1;
}

// A carried particle is a kinematic body of zero mass (a kinematic body with mass would
// yield to the solver's impulses), in the broadphase's static group: Bullet makes no pairs
// between two static-group bodies, so carried particles have no pairs with each other or
// with the walls (all walls are static or kinematic), only with dynamic particles. Bullet
// reads a body's group when it is added: hence out and in again.
void ParticleWorld::Carry(int slot, const btVector3& velocity_m_per_s) {
  Particle& p = particle(slot);
  if (p.carried) return;
  btRigidBody& body = *p.body;
  world_->removeRigidBody(&body);
  body.setMassProps(0, btVector3(0, 0, 0));  // sets CF_STATIC_OBJECT: kinematic instead
  // setMassProps zeroes the local inverse inertia only; the solver reads the world one.
  // Left as it was, a dynamic sphere's contact saw a carried one that could still turn
  // (its friction and rolling impulses half spent on turning it, never applied): a sphere
  // resting on a carried one rolled off at any tilt (tests/dem/incline_test.cc).
  body.updateInertiaTensor();
  body.setCollisionFlags((body.getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
                         btCollisionObject::CF_KINEMATIC_OBJECT);
  body.setActivationState(DISABLE_DEACTIVATION);
  p.carry_velocity = ToB(velocity_m_per_s);
  body.setLinearVelocity(p.carry_velocity);
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.clearForces();
  const btVector3 x = body.getWorldTransform().getOrigin();
  for (int i = 0; i < 3; ++i) p.carry_anchor[i] = static_cast<double>(x[i]);
  p.carry_step = stats_.steps;
  p.carried = true;
  p.carried_index = static_cast<int>(carried_.size());
  carried_.push_back(slot);
  world_->addRigidBody(&body, btBroadphaseProxy::StaticFilter,
                       btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
}

void ParticleWorld::Release(int slot) {
  Particle& p = particle(slot);
  if (!p.carried) return;
  btRigidBody& body = *p.body;
  world_->removeRigidBody(&body);
  ForgetCarried(p);
  btVector3 inertia(0, 0, 0);
  body.getCollisionShape()->calculateLocalInertia(static_cast<btScalar>(p.mass_kg), inertia);
  body.setCollisionFlags(body.getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
  body.setMassProps(static_cast<btScalar>(p.mass_kg), inertia);
  body.updateInertiaTensor();
  body.setLinearVelocity(p.carry_velocity);
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.clearForces();
  body.setInterpolationWorldTransform(body.getWorldTransform());
  body.setInterpolationLinearVelocity(p.carry_velocity);
  body.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  body.setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(&body);  // dynamic again: default group, gravity set by the world
}

void ParticleWorld::MoveCarried() {
  const double dt = config_.time_step_s;
  for (int slot : carried_) {
    Particle& p = particle(slot);
    const double t = static_cast<double>(stats_.steps - p.carry_step) * dt;
    btTransform pose = p.body->getWorldTransform();
    pose.setOrigin(btVector3(
        static_cast<btScalar>(p.carry_anchor[0] + static_cast<double>(p.carry_velocity.x()) * t),
        static_cast<btScalar>(p.carry_anchor[1] + static_cast<double>(p.carry_velocity.y()) * t),
        static_cast<btScalar>(p.carry_anchor[2] + static_cast<double>(p.carry_velocity.z()) * t)));
    p.body->setWorldTransform(pose);
  }
}

btVector3 ParticleWorld::Position(int slot) const {
  return ToSi(particle(slot).body->getWorldTransform().getOrigin());
}

btVector3 ParticleWorld::Velocity(int slot) const {
  return ToSi(particle(slot).body->getLinearVelocity());
}

btTransform ParticleWorld::Transform(int slot) const {
  return ToSi(particle(slot).body->getWorldTransform());
}

btTransform ParticleWorld::WallPose(int wall) const {
  return ToSi(walls_.at(static_cast<std::size_t>(wall))->body->getWorldTransform());
}

double ParticleWorld::WallDistance(int wall, const btVector3& point) const {
  const Wall& w = *walls_.at(static_cast<std::size_t>(wall));
  const btVector3 local = WallPose(wall).invXform(point);
  double best = -1e30;
  for (const auto& pl : w.planes) {
    best = std::max(best, static_cast<double>(pl.x() * local.x() + pl.y() * local.y() +
                                              pl.z() * local.z() + pl.w()));
  }
  return best;
}

void ParticleWorld::ApplyPairForces() {
  btBroadphasePairArray& pairs = world_->getPairCache()->getOverlappingPairArray();
  const int n = pairs.size();
  stats_.max_broadphase_pairs = std::max<std::int64_t>(stats_.max_broadphase_pairs, n);
  pair_forces_.assign(static_cast<std::size_t>(n), PairForce{});
  std::fill(chunk_penetration_.begin(), chunk_penetration_.end(), 0.0);
  // Each pair's force depends on that pair alone and the penetration is a maximum, so the
  // result is the same however the range is cut: small ranges (a vezin pass has a few
  // hundred pairs) run on the calling thread, where waking a worker would cost more than
  // the loop (measured: 2 threads slower than 1 on the reference pass).
  const auto body = [&](int b, int e, int chunk) {
    double& penetration = chunk_penetration_[static_cast<std::size_t>(chunk)];
    for (int i = b; i < e; ++i) {
      auto* o0 = static_cast<btCollisionObject*>(pairs[i].m_pProxy0->m_clientObject);
      auto* o1 = static_cast<btCollisionObject*>(pairs[i].m_pProxy1->m_clientObject);
      const auto* t0 = static_cast<const BodyTag*>(o0->getUserPointer());
      const auto* t1 = static_cast<const BodyTag*>(o1->getUserPointer());
      if (t0 == nullptr || t1 == nullptr) continue;
      if (t0->particle < 0 && t1->particle < 0) continue;
      if (t0->particle < 0) {  // the particle first
        std::swap(o0, o1);
        std::swap(t0, t1);
      }
      const Particle& pa = *particles_[static_cast<std::size_t>(t0->particle)];
      const btVector3 xa = ToSi(o0->getWorldTransform().getOrigin());
      PairForce& out = pair_forces_[static_cast<std::size_t>(i)];
      if (t1->particle >= 0) {
        const Particle& pb = *particles_[static_cast<std::size_t>(t1->particle)];
        const btVector3 ab = ToSi(o1->getWorldTransform().getOrigin()) - xa;
        const auto dist = static_cast<double>(ab.length());
        const double gap = dist - pa.radius_m - pb.radius_m;
        const double f =
            dist > 1e-12 ? table_.AdhesionForce(t0->table_index, t1->table_index, gap) : 0.0;
        if (f != 0.0) {
          out.a = pa.body.get();
          out.b = pb.body.get();
          out.force_on_a = ab * static_cast<btScalar>(f * kS / dist);  // kg mm / s^2
        }
      } else {
        const Wall& w = *walls_[static_cast<std::size_t>(t1->wall)];
        const btTransform pose = ToSi(o1->getWorldTransform());
        const btVector3 local = pose.invXform(xa);
        double best = -1e30;
        int best_plane = 0;
        for (std::size_t k = 0; k < w.planes.size(); ++k) {
          const btVector4& pl = w.planes[k];
          const auto sd = static_cast<double>(pl.x() * local.x() + pl.y() * local.y() +
                                              pl.z() * local.z() + pl.w());
          if (sd > best) {
            best = sd;
            best_plane = static_cast<int>(k);
          }
        }
        penetration = std::max(penetration, (pa.radius_m - best) / pa.radius_m);
        const double gap = best - pa.radius_m;
        const double f = table_.AdhesionForce(t0->table_index, t1->table_index, gap);
        if (f != 0.0) {
          const btVector4& pl = w.planes[static_cast<std::size_t>(best_plane)];
          const btVector3 normal_world = pose.getBasis() * btVector3(pl.x(), pl.y(), pl.z());
          out.a = pa.body.get();
          out.force_on_a = normal_world * static_cast<btScalar>(-f * kS);
        }
      }
    }
  };
  if (n < config_.parallel_min_pairs_per_thread * scheduler_.getNumThreads()) {
    body(0, n, 0);
  } else {
    scheduler_.ForChunks(0, n, body);
  }
  for (double p : chunk_penetration_) {
    stats_.max_wall_penetration_fraction = std::max(stats_.max_wall_penetration_fraction, p);
  }
  for (const PairForce& pf : pair_forces_) {  // serial, in pair order: deterministic sums
    if (pf.a == nullptr) continue;
    pf.a->applyCentralForce(pf.force_on_a);
    if (pf.b != nullptr) pf.b->applyCentralForce(-pf.force_on_a);
  }
}

void ParticleWorld::Step() {
  ApplyPairForces();
  const auto dt = static_cast<btScalar>(config_.time_step_s);
  const int substeps = world_->stepSimulation(dt, 1, dt);
  if (substeps != 1) {
    throw std::logic_error("ParticleWorld::Step: Bullet took " + std::to_string(substeps) +
                           " substeps instead of 1");
  }
  ++stats_.steps;
  const auto carried = static_cast<std::int64_t>(carried_.size());
  stats_.particle_steps += static_cast<std::int64_t>(active_.size()) - carried;
  stats_.carried_particle_steps += carried;
  // The carried particles' poses at the end of this step, where the next step's collision
  // detection finds them beside the dynamic particles' integrated poses.
  MoveCarried();
}

int ParticleWorld::BroadphasePairCount() const {
  return world_->getPairCache()->getNumOverlappingPairs();
}

int ParticleWorld::ContactPointCount() const {
  int total = 0;
  for (int i = 0; i < dispatcher_->getNumManifolds(); ++i) {
    total += dispatcher_->getManifoldByIndexInternal(i)->getNumContacts();
  }
  return total;
}

}  // namespace sampleline::dem
