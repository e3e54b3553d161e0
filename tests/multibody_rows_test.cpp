// The arm's contact rows from a cache (engine/src/physics/multibody_rows.cpp): for contacts of a
// multibody's links with a moving and a static body, in either order, rigid, compliant and
// speculative, the rows equal Bullet's own (btMultiBodyConstraintSolver::convertMultiBodyContact)
// up to rounding: Jacobians, responses, right-hand sides, limits and every other field the
// solver reads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "physics/multibody_rows.hpp"

namespace feedsim::physics {
namespace {

// The solver's setup of one manifold, both ways, for comparison.
struct Probe : CachedRowSolver {
  struct Rows {
    std::vector<btMultiBodySolverConstraint> normal, friction, torsional, spinning;
    std::vector<btScalar> jacobians, deltas;
    int solver_bodies = 0;
  };
  Rows rows(btPersistentManifold* m, const btContactSolverInfo& info, bool cached,
            const std::vector<btCollisionObject*>& bodies, btMultiBody* mb) {
    m_tmpSolverBodyPool.resizeNoInitialize(0);
    m_fixedBodyId = -1;
    for (btCollisionObject* b : bodies) b->setCompanionId(-1);
    mb->setCompanionId(-1);
    m_multiBodyNormalContactConstraints.resizeNoInitialize(0);
    m_multiBodyFrictionContactConstraints.resizeNoInitialize(0);
    m_multiBodyTorsionalFrictionContactConstraints.resizeNoInitialize(0);
    m_multiBodySpinningFrictionContactConstraints.resizeNoInitialize(0);
    m_multiBodyNonContactConstraints.resizeNoInitialize(0);
    m_data.m_jacobians.resize(0);
    m_data.m_deltaVelocitiesUnitImpulse.resize(0);
    m_data.m_deltaVelocities.resize(0);
    m_tmpMultiBodyConstraints = nullptr;
    m_tmpNumMultiBodyConstraints = 0;
    setCached(cached);
    convertContacts(&m, 1, info);
    Rows r;
    auto copy = [](const btMultiBodyConstraintArray& a, std::vector<btMultiBodySolverConstraint>& out) {
      for (int i = 0; i < a.size(); ++i) out.push_back(a[i]);
    };
    copy(m_multiBodyNormalContactConstraints, r.normal);
    copy(m_multiBodyFrictionContactConstraints, r.friction);
    copy(m_multiBodyTorsionalFrictionContactConstraints, r.torsional);
    copy(m_multiBodySpinningFrictionContactConstraints, r.spinning);
    for (int i = 0; i < m_data.m_jacobians.size(); ++i) r.jacobians.push_back(m_data.m_jacobians[i]);
    for (int i = 0; i < m_data.m_deltaVelocitiesUnitImpulse.size(); ++i)
      r.deltas.push_back(m_data.m_deltaVelocitiesUnitImpulse[i]);
    r.solver_bodies = m_tmpSolverBodyPool.size();
    return r;
  }
};

// A three-joint arm on a fixed base (two revolute joints about different axes, then a
// prismatic one), moving, beside a ball and a static block.
struct Rig {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btBoxShape link_shape{btVector3(0.02, 0.02, 0.1)};
  btSphereShape ball_shape{0.003};
  btBoxShape block_shape{btVector3(0.05, 0.05, 0.05)};
  std::unique_ptr<btMultiBody> mb;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::unique_ptr<btRigidBody> ball, block;

  Rig() {
    world.setGravity(btVector3(0, 0, -9.81));
    mb = std::make_unique<btMultiBody>(3, 0.0, btVector3(0, 0, 0), true, false);
    mb->setBasePos(btVector3(0.1, -0.2, 0.3));
    const btVector3 inertia(0.004, 0.004, 0.001);
    const btQuaternion tilt(btVector3(1, 0, 0), 0.3);
    mb->setupRevolute(0, 1.0, inertia, -1, tilt, btVector3(0, 0, 1), btVector3(0, 0, 0.1), btVector3(0, 0, 0.1), true);
    mb->setupRevolute(1, 0.8, inertia, 0, btQuaternion::getIdentity(), btVector3(0, 1, 0), btVector3(0, 0, 0.1),
                      btVector3(0, 0, 0.1), true);
    mb->setupPrismatic(2, 0.5, inertia, 1, btQuaternion::getIdentity(), btVector3(1, 0, 0), btVector3(0, 0, 0.1),
                       btVector3(0, 0, 0.1), true);
    mb->finalizeMultiDof();
    world.addMultiBody(mb.get());
    for (int i = 0; i < 3; ++i) {
      auto c = std::make_unique<btMultiBodyLinkCollider>(mb.get(), i);
      c->setCollisionShape(&link_shape);
      world.addCollisionObject(c.get(), btBroadphaseProxy::DefaultFilter, 0);
      mb->getLink(i).m_collider = c.get();
      colliders.push_back(std::move(c));
    }
    mb->setJointPos(0, 0.4);
    mb->setJointPos(1, -0.7);
    mb->setJointPos(2, 0.02);
    mb->setJointVel(0, 0.3);
    mb->setJointVel(1, -0.5);
    mb->setJointVel(2, 0.05);
    btVector3 ball_inertia;
    ball_shape.calculateLocalInertia(2e-4, ball_inertia);
    ball = std::make_unique<btRigidBody>(2e-4, nullptr, &ball_shape, ball_inertia);
    ball->setWorldTransform(btTransform(btQuaternion(btVector3(0, 1, 1), 0.5), btVector3(0.2, -0.1, 0.45)));
    ball->setLinearVelocity(btVector3(0.01, -0.02, 0.03));
    ball->setAngularVelocity(btVector3(1, 2, -3));
    world.addRigidBody(ball.get(), btBroadphaseProxy::DefaultFilter, 0);
    block = std::make_unique<btRigidBody>(0.0, nullptr, &block_shape);
    block->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0.3, 0, 0.2)));
    world.addRigidBody(block.get(), btBroadphaseProxy::DefaultFilter, 0);
    world.stepSimulation(0.0025, 0);  // the articulation's forward dynamics, as before a solve
    ball->applyCentralForce(btVector3(0, 0, -2e-3));
    ball->applyTorque(btVector3(1e-6, 0, 0));
  }
  ~Rig() {
    world.removeRigidBody(block.get());
    world.removeRigidBody(ball.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    world.removeMultiBody(mb.get());
  }
};

// Three points of link `link` against `other`, the link as body 0 or 1: touching at rest, pressed
// 0.4 mm in (compliant when `soft`), and 0.3 mm apart (speculative).
std::unique_ptr<btPersistentManifold> manifold(Rig& rig, int link, btCollisionObject* other, bool link_first, bool soft) {
  btCollisionObject* l = rig.colliders[link].get();
  btCollisionObject* a = link_first ? l : other;
  btCollisionObject* b = link_first ? other : l;
  auto m = std::make_unique<btPersistentManifold>(a, b, 0, 0.001, 0.001);
  const btVector3 centre = rig.mb->getLink(link).m_cachedWorldTransform.getOrigin();
  const btVector3 normals[3] = {btVector3(0, 0, 1), btVector3(0.6, 0, 0.8), btVector3(0, -0.28, 0.96)};
  const double depths[3] = {0.0, -0.0004, 0.0003};
  for (int k = 0; k < 3; ++k) {
    const btVector3 n = normals[k].normalized();
    const btVector3 on_b = centre + btVector3(0.01 * k, -0.005, 0.02);
    const btVector3 on_a = on_b + n * depths[k];
    btManifoldPoint p(a->getWorldTransform().invXform(on_a), b->getWorldTransform().invXform(on_b), n, depths[k]);
    p.m_positionWorldOnA = on_a;
    p.m_positionWorldOnB = on_b;
    p.m_combinedFriction = 0.9;
    p.m_combinedRollingFriction = 0.002;
    p.m_combinedSpinningFriction = k == 2 ? 0.001 : 0.0;
    p.m_combinedRestitution = 0.0;
    if (soft && k == 1) {
      p.m_combinedContactStiffness1 = 5000;
      p.m_combinedContactDamping1 = 100;
      p.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
    }
    m->addManifoldPoint(p);
  }
  return m;
}

void expectNear(double a, double b, const char* what, int i) {
  EXPECT_NEAR(a, b, 1e-9 * (1.0 + std::fabs(b))) << what << " of row " << i;
}

void expectNear(const btVector3& a, const btVector3& b, const char* what, int i) {
  for (int k = 0; k < 3; ++k) expectNear(a[k], b[k], what, i);
}

void expectSameRows(const std::vector<btMultiBodySolverConstraint>& ours, const std::vector<btMultiBodySolverConstraint>& bullet,
                    const Probe::Rows& r_ours, const Probe::Rows& r_bullet, int ndof) {
  ASSERT_EQ(ours.size(), bullet.size());
  for (size_t i = 0; i < ours.size(); ++i) {
    const auto& o = ours[i];
    const auto& b = bullet[i];
    const int n = static_cast<int>(i);
    EXPECT_EQ(o.m_solverBodyIdA, b.m_solverBodyIdA) << i;
    EXPECT_EQ(o.m_solverBodyIdB, b.m_solverBodyIdB) << i;
    EXPECT_EQ(o.m_multiBodyA, b.m_multiBodyA) << i;
    EXPECT_EQ(o.m_multiBodyB, b.m_multiBodyB) << i;
    if (o.m_multiBodyA) {
      EXPECT_EQ(o.m_linkA, b.m_linkA) << i;
    }
    if (o.m_multiBodyB) {
      EXPECT_EQ(o.m_linkB, b.m_linkB) << i;
    }
    EXPECT_EQ(o.m_frictionIndex, b.m_frictionIndex) << i;
    EXPECT_EQ(o.m_originalContactPoint, b.m_originalContactPoint) << i;
    EXPECT_EQ(o.m_orgDofIndex, b.m_orgDofIndex) << i;
    expectNear(o.m_jacDiagABInv, b.m_jacDiagABInv, "jacDiagABInv", n);
    expectNear(o.m_rhs, b.m_rhs, "rhs", n);
    expectNear(o.m_rhsPenetration, b.m_rhsPenetration, "rhsPenetration", n);
    expectNear(o.m_cfm, b.m_cfm, "cfm", n);
    expectNear(o.m_lowerLimit, b.m_lowerLimit, "lowerLimit", n);
    expectNear(o.m_upperLimit, b.m_upperLimit, "upperLimit", n);
    expectNear(o.m_friction, b.m_friction, "friction", n);
    expectNear(o.m_appliedImpulse, b.m_appliedImpulse, "appliedImpulse", n);
    expectNear(o.m_relpos1CrossNormal, b.m_relpos1CrossNormal, "relpos1CrossNormal", n);
    expectNear(o.m_relpos2CrossNormal, b.m_relpos2CrossNormal, "relpos2CrossNormal", n);
    expectNear(o.m_contactNormal1, b.m_contactNormal1, "contactNormal1", n);
    expectNear(o.m_contactNormal2, b.m_contactNormal2, "contactNormal2", n);
    if (!o.m_multiBodyA) expectNear(o.m_angularComponentA, b.m_angularComponentA, "angularComponentA", n);
    if (!o.m_multiBodyB) expectNear(o.m_angularComponentB, b.m_angularComponentB, "angularComponentB", n);
    const bool a_side = o.m_multiBodyA != nullptr;
    const int jo = a_side ? o.m_jacAindex : o.m_jacBindex, jb = a_side ? b.m_jacAindex : b.m_jacBindex;
    EXPECT_EQ(a_side ? o.m_deltaVelAindex : o.m_deltaVelBindex, a_side ? b.m_deltaVelAindex : b.m_deltaVelBindex) << i;
    for (int k = 0; k < ndof + 6; ++k) {
      expectNear(r_ours.jacobians[jo + k], r_bullet.jacobians[jb + k], "jacobian entry", n);
      expectNear(r_ours.deltas[jo + k], r_bullet.deltas[jb + k], "response entry", n);
    }
  }
}

TEST(MultiBodyRows, TheCachedRowsAreBulletsOwn) {
  Rig rig;
  btContactSolverInfo info = rig.world.getSolverInfo();
  info.m_timeStep = 0.0025;
  Probe probe;
  int compared = 0;
  for (btCollisionObject* other : {static_cast<btCollisionObject*>(rig.ball.get()), static_cast<btCollisionObject*>(rig.block.get())})
    for (int link = 0; link < 3; ++link)
      for (bool link_first : {true, false})
        for (bool soft : {false, true}) {
          SCOPED_TRACE(testing::Message() << "link " << link << (link_first ? ", link first" : ", link second")
                                          << (soft ? ", soft" : "") << (other == rig.ball.get() ? ", ball" : ", block"));
          std::vector<btCollisionObject*> bodies = {rig.ball.get(), rig.block.get()};
          auto m1 = manifold(rig, link, other, link_first, soft);
          auto m2 = manifold(rig, link, other, link_first, soft);
          const Probe::Rows bullet = probe.rows(m1.get(), info, false, bodies, rig.mb.get());
          Probe::Rows ours = probe.rows(m2.get(), info, true, bodies, rig.mb.get());
          ASSERT_EQ(bullet.normal.size(), 3u);
          ASSERT_EQ(ours.solver_bodies, bullet.solver_bodies);
          // the rows point at their own manifold's points: compare them as indices
          for (auto* rows : {&ours.normal, &ours.friction, &ours.torsional, &ours.spinning})
            for (auto& c : *rows)
              for (int k = 0; k < 3; ++k)
                if (c.m_originalContactPoint == &m2->getContactPoint(k)) c.m_originalContactPoint = &m1->getContactPoint(k);
          expectSameRows(ours.normal, bullet.normal, ours, bullet, rig.mb->getNumDofs());
          expectSameRows(ours.friction, bullet.friction, ours, bullet, rig.mb->getNumDofs());
          expectSameRows(ours.torsional, bullet.torsional, ours, bullet, rig.mb->getNumDofs());
          expectSameRows(ours.spinning, bullet.spinning, ours, bullet, rig.mb->getNumDofs());
          EXPECT_FALSE(bullet.torsional.empty());
          EXPECT_FALSE(bullet.spinning.empty());
          for (int k = 0; k < 3; ++k) {
            const btManifoldPoint &p1 = m1->getContactPoint(k), &p2 = m2->getContactPoint(k);
            expectNear(p2.m_lateralFrictionDir1, p1.m_lateralFrictionDir1, "friction direction 1", k);
            expectNear(p2.m_lateralFrictionDir2, p1.m_lateralFrictionDir2, "friction direction 2", k);
          }
          ++compared;
        }
  EXPECT_EQ(compared, 24);
}

// A multibody whose rows the cache cannot give is left to Bullet.
TEST(MultiBodyRows, OnlyRevolutePrismaticAndFixedJointsAreCached) {
  Rig rig;
  EXPECT_TRUE(ChainResponse::supports(*rig.mb));
  btMultiBody spherical(1, 0.0, btVector3(0, 0, 0), true, false);
  spherical.setupSpherical(0, 1.0, btVector3(0.01, 0.01, 0.01), -1, btQuaternion::getIdentity(), btVector3(0, 0, 0.1),
                           btVector3(0, 0, 0.1), true);
  spherical.finalizeMultiDof();
  EXPECT_FALSE(ChainResponse::supports(spherical));
}

// A world stepped with the solver's own iteration over the multibody rows, or with Bullet's:
// a fixed-base chain driven by joint motors (one against its limit) and a floating-base body,
// with balls falling on, sliding along and resting on their links and on a floor.
struct SteppedWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  CachedRowSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btBoxShape link_shape{btVector3(0.02, 0.02, 0.1)};
  btSphereShape ball_shape{0.006};
  btBoxShape floor_shape{btVector3(1, 1, 0.05)};
  std::vector<std::unique_ptr<btMultiBody>> bodies;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<std::unique_ptr<btRigidBody>> balls;
  std::unique_ptr<btRigidBody> floor;

  SteppedWorld(bool own_iterations, int solver_mode, bool own_motor_rows = true, bool exact_cone = true) {
    solver.setOwnIterations(own_iterations);
    solver.setOwnMotorRows(own_motor_rows);
    solver.setExactCone(exact_cone);
    world.setGravity(btVector3(0, 0, -9.81));
    world.getSolverInfo().m_solverMode |= solver_mode;
    const btVector3 inertia(0.004, 0.004, 0.001);
    auto chain = std::make_unique<btMultiBody>(3, 0.0, btVector3(0, 0, 0), true, false);
    chain->setBasePos(btVector3(0, 0, 0.05));
    chain->setupRevolute(0, 1.0, inertia, -1, btQuaternion(btVector3(1, 0, 0), 0.3), btVector3(0, 0, 1),
                         btVector3(0, 0, 0.1), btVector3(0, 0, 0.1), true);
    chain->setupRevolute(1, 0.8, inertia, 0, btQuaternion(btVector3(1, 0, 0), 1.2), btVector3(0, 1, 0),
                         btVector3(0, 0, 0.1), btVector3(0, 0, 0.1), true);
    chain->setupPrismatic(2, 0.5, inertia, 1, btQuaternion::getIdentity(), btVector3(1, 0, 0), btVector3(0, 0, 0.1),
                          btVector3(0, 0, 0.1), true);
    auto floating = std::make_unique<btMultiBody>(1, 0.3, btVector3(0.001, 0.001, 0.001), false, false);
    floating->setBasePos(btVector3(0.3, 0.2, 0.03));
    floating->setupRevolute(0, 0.2, inertia, -1, btQuaternion::getIdentity(), btVector3(1, 0, 0), btVector3(0, 0, 0.02),
                            btVector3(0, 0, 0.1), true);
    for (auto* mb : {chain.get(), floating.get()}) {
      mb->finalizeMultiDof();
      world.addMultiBody(mb);
      for (int i = 0; i < mb->getNumLinks(); ++i) {
        auto c = std::make_unique<btMultiBodyLinkCollider>(mb, i);
        c->setCollisionShape(&link_shape);
        c->setFriction(0.6);
        c->setRollingFriction(0.001);
        world.addCollisionObject(c.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
        mb->getLink(i).m_collider = c.get();
        colliders.push_back(std::move(c));
      }
    }
    constraints.push_back(std::make_unique<JointMotor>(chain.get(), 0, 0.4, 5.0));
    constraints.push_back(std::make_unique<JointMotor>(chain.get(), 1, -0.3, 5.0));
    constraints.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(chain.get(), 1, -0.2, 0.2));
    constraints.push_back(std::make_unique<JointMotor>(chain.get(), 2, 0.05, 2.0));  // prismatic
    constraints.push_back(std::make_unique<JointMotor>(chain.get(), 0, 0.0, 0.0));   // no impulse: no row
    auto held = std::make_unique<JointMotor>(chain.get(), 1, 0.1, 0.5);  // towards a position, clamped
    held->setPositionTarget(0.15, 0.3);
    held->setErp(0.4);
    held->setRhsClamp(0.2);
    constraints.push_back(std::move(held));
    for (auto& c : constraints) world.addMultiBodyConstraint(c.get());
    bodies.push_back(std::move(chain));
    bodies.push_back(std::move(floating));
    floor = std::make_unique<btRigidBody>(0.0, nullptr, &floor_shape);
    floor->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -0.05)));
    floor->setFriction(0.5);
    world.addRigidBody(floor.get());
    btVector3 ball_inertia;
    ball_shape.calculateLocalInertia(1e-3, ball_inertia);
    for (int i = 0; i < 40; ++i) {
      auto b = std::make_unique<btRigidBody>(1e-3, nullptr, &ball_shape, ball_inertia);
      b->setWorldTransform(btTransform(btQuaternion::getIdentity(),
                                       btVector3(-0.1 + 0.013 * (i % 8), -0.05 + 0.03 * (i / 8 % 4) + 0.001 * i, 0.35 + 0.02 * (i / 8))));
      if (i >= 32) b->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0.3 + 0.013 * (i - 32), 0.2, 0.15)));
      b->setFriction(0.7);
      b->setRollingFriction(0.002);
      b->setSpinningFriction(0.001);
      world.addRigidBody(b.get());
      balls.push_back(std::move(b));
    }
  }
  ~SteppedWorld() {
    for (auto& b : balls) world.removeRigidBody(b.get());
    world.removeRigidBody(floor.get());
    for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    for (auto& mb : bodies) world.removeMultiBody(mb.get());
  }
  // Every position and velocity, as raw numbers.
  std::vector<btScalar> state() const {
    std::vector<btScalar> s;
    auto add = [&](const btVector3& v) { s.insert(s.end(), {v.x(), v.y(), v.z()}); };
    for (auto& mb : bodies) {
      add(mb->getBasePos());
      add(mb->getBaseVel());
      add(mb->getBaseOmega());
      for (int i = 0; i < mb->getNumLinks(); ++i) s.insert(s.end(), {mb->getJointPos(i), mb->getJointVel(i)});
    }
    for (auto& b : balls) {
      add(b->getWorldTransform().getOrigin());
      add(b->getLinearVelocity());
      add(b->getAngularVelocity());
    }
    return s;
  }
};

// The solver's own iteration over the multibody rows gives Bullet's results bit for bit, through
// impacts, sliding (friction on its cone, or each direction on its own), rolling, a joint limit
// and a floating base.
TEST(MultiBodyRows, TheOwnIterationIsBulletsBitForBit) {
  for (int mode : {int(SOLVER_USE_2_FRICTION_DIRECTIONS), SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_DISABLE_IMPLICIT_CONE_FRICTION}) {
    SCOPED_TRACE(mode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION ? "friction rows one by one" : "friction cones");
    SteppedWorld ours(true, mode), bullet(false, mode);
    int touching_steps = 0;
    for (int step = 0; step < 600; ++step) {
      ours.world.stepSimulation(0.0025, 0);
      bullet.world.stepSimulation(0.0025, 0);
      int links_touched = 0;
      for (int m = 0; m < ours.dispatcher.getNumManifolds(); ++m) {
        const btPersistentManifold* pm = ours.dispatcher.getManifoldByIndexInternal(m);
        if (pm->getNumContacts() &&
            (btMultiBodyLinkCollider::upcast(pm->getBody0()) || btMultiBodyLinkCollider::upcast(pm->getBody1())))
          ++links_touched;
      }
      if (links_touched) ++touching_steps;
      const std::vector<btScalar> a = ours.state(), b = bullet.state();
      ASSERT_EQ(a.size(), b.size());
      ASSERT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(btScalar)), 0) << "differs at step " << step;
    }
    EXPECT_GT(touching_steps, 300);  // the links carried contacts for most of the run
  }
}

// The friction cone's direction from the sums over their length instead of Bullet's atan2 and
// sincos: the same motion to rounding over the first steps of impacts and sliding (afterwards
// the contacts' chaos grows the differences, as any rounding does).
constexpr int kRoundingSteps = 100;  // ~3e-10 m apart by then; ~0.2 m by step 200, where a contact went otherwise
TEST(MultiBodyRows, TheConeWithoutTrigonometryIsBulletsToRounding) {
  SteppedWorld ours(true, SOLVER_USE_2_FRICTION_DIRECTIONS, true, false), bullet(true, SOLVER_USE_2_FRICTION_DIRECTIONS, true, true);
  double largest = 0.0;
  bool differed = false;
  for (int step = 0; step < kRoundingSteps; ++step) {
    ours.world.stepSimulation(0.0025, 0);
    bullet.world.stepSimulation(0.0025, 0);
    const std::vector<btScalar> a = ours.state(), b = bullet.state();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      largest = std::max(largest, std::abs(a[i] - b[i]));
      differed = differed || a[i] != b[i];
    }
  }
  EXPECT_TRUE(differed);  // the cone rows were solved, not left to Bullet's trigonometry
  EXPECT_LT(largest, 1e-8) << "over " << kRoundingSteps << " steps";
}

// The motors' rows set up from the chain's cached response give Bullet's own results bit for
// bit: revolute and prismatic joints, a velocity and a position target, the target clamped, a
// motor without impulse, warm started or not.
TEST(MultiBodyRows, TheOwnMotorRowsAreBulletsBitForBit) {
  for (int mode : {int(SOLVER_USE_2_FRICTION_DIRECTIONS), SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_USE_ARTICULATED_WARMSTARTING}) {
    SCOPED_TRACE(mode & SOLVER_USE_ARTICULATED_WARMSTARTING ? "warm started" : "cold");
    SteppedWorld ours(true, mode, true), bullet(true, mode, false);
    for (int step = 0; step < 600; ++step) {
      ours.world.stepSimulation(0.0025, 0);
      bullet.world.stepSimulation(0.0025, 0);
      const std::vector<btScalar> a = ours.state(), b = bullet.state();
      ASSERT_EQ(a.size(), b.size());
      ASSERT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(btScalar)), 0) << "differs at step " << step;
    }
  }
}

// A ball pressed into an arm's link: with Bullet's split impulse for that depth, the solver pushes
// it out by position alone (it stays at rest); without, the depth is corrected by a velocity
// (Bullet's ERP), which throws it off the link.
TEST(MultiBodyRows, TheArmsContactsPushDeepBodiesOutByPositionAlone) {
  constexpr double kDepth = 0.001;  // m into the link's top face
  for (const bool split : {false, true}) {
    SCOPED_TRACE(split ? "split impulse" : "velocity correction");
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    CachedRowSolver solver;
    btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
    world.setGravity(btVector3(0, 0, 0));
    world.getSolverInfo().m_splitImpulsePenetrationThreshold = split ? -1e-4 : -0.04;
    btBoxShape link_shape{btVector3(0.05, 0.05, 0.01)};
    link_shape.setMargin(0.001);
    btSphereShape ball_shape{0.006};
    btMultiBody arm(1, 0.0, btVector3(0, 0, 0), true, false);
    arm.setBasePos(btVector3(0, 0, 0));
    arm.setupRevolute(0, 1.0, btVector3(0.004, 0.004, 0.004), -1, btQuaternion::getIdentity(), btVector3(0, 0, 1),
                      btVector3(0, 0, 0), btVector3(0, 0, 0), true);
    arm.finalizeMultiDof();
    world.addMultiBody(&arm);
    btMultiBodyLinkCollider link(&arm, 0);
    link.setCollisionShape(&link_shape);
    link.setWorldTransform(btTransform::getIdentity());
    world.addCollisionObject(&link, btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    arm.getLink(0).m_collider = &link;
    JointMotor hold(&arm, 0, 0.0, 10.0);
    world.addMultiBodyConstraint(&hold);
    btVector3 inertia;
    ball_shape.calculateLocalInertia(2e-4, inertia);
    btRigidBody ball(2e-4, nullptr, &ball_shape, inertia);
    ball.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0.01, 0.02, 0.01 + 0.006 - kDepth)));
    world.addRigidBody(&ball);
    world.stepSimulation(0.0025, 0);
    const double z = ball.getWorldTransform().getOrigin().z() - (0.01 + 0.006 - kDepth);
    if (split) {
      EXPECT_LT(ball.getLinearVelocity().length(), 1e-3);  // m/s: at rest
      EXPECT_GT(z, 1e-5);                                   // m: pushed out
    } else {
      EXPECT_GT(ball.getLinearVelocity().z(), 0.04);  // m/s: thrown (Bullet's ERP 0.2 of the depth a step: 0.08 m/s)
    }
    world.removeRigidBody(&ball);
    world.removeMultiBodyConstraint(&hold);
    world.removeCollisionObject(&link);
    world.removeMultiBody(&arm);
  }
}

}  // namespace
}  // namespace feedsim::physics
