// Freezing bodies in place (engine/src/physics/body_freeze.cpp): a frozen body is static, asleep
// and paired only with moving bodies, exactly the pairs Bullet's own way (out of the world and
// back in as a static body) leaves; thawed, it moves and collides again.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "physics/body_freeze.hpp"
#include "physics/rider_collider.hpp"

namespace feedsim::physics {
namespace {

constexpr double kRadius = 0.003, kMass = 1e-4;

// A floor and a heap of touching spheres, 3 × 3 × 3 at 6 mm, in a world of ours.
struct Heap {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  SweepBroadphase sweep{btVector3(-5, -5, -5), btVector3(5, 5, 5), 1024};
  btMultiBodyConstraintSolver solver;
  RiderWorld world{&dispatcher, &sweep, &solver, &config};
  btBoxShape floor_shape{btVector3(0.1, 0.1, 0.01)};
  btSphereShape sphere{kRadius};
  std::unique_ptr<btRigidBody> floor;
  std::vector<std::unique_ptr<btRigidBody>> balls;

  Heap() {
    world.setGravity(btVector3(0, 0, -9.81));
    floor = std::make_unique<btRigidBody>(0.0, nullptr, &floor_shape);
    floor->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -0.01)));
    world.addRigidBody(floor.get());
    btVector3 inertia;
    sphere.calculateLocalInertia(kMass, inertia);
    for (int i = 0; i < 27; ++i) {
      auto b = std::make_unique<btRigidBody>(kMass, nullptr, &sphere, inertia);
      b->setWorldTransform(btTransform(btQuaternion::getIdentity(),
                                       btVector3(0.006 * (i % 3), 0.006 * (i / 3 % 3), kRadius + 0.006 * (i / 9))));
      world.addRigidBody(b.get());
      balls.push_back(std::move(b));
    }
    world.performDiscreteCollisionDetection();
  }
  ~Heap() {
    for (auto& b : balls) world.removeRigidBody(b.get());
    world.removeRigidBody(floor.get());
  }
  // Index of a body: -1 the floor, 0... the balls.
  int indexOf(const void* o) const {
    for (size_t i = 0; i < balls.size(); ++i)
      if (balls[i].get() == o) return static_cast<int>(i);
    return -1;
  }
  // The broadphase's pairs, as sorted index pairs.
  std::set<std::pair<int, int>> pairs() {
    std::set<std::pair<int, int>> out;
    btBroadphasePairArray& a = sweep.getOverlappingPairCache()->getOverlappingPairArray();
    for (int i = 0; i < a.size(); ++i) {
      const int x = indexOf(a[i].m_pProxy0->m_clientObject), y = indexOf(a[i].m_pProxy1->m_clientObject);
      out.emplace(std::min(x, y), std::max(x, y));
    }
    return out;
  }
  bool integrated(int i) const { return world.getNonStaticRigidBodies().findLinearSearch(balls[static_cast<size_t>(i)].get()) < world.getNonStaticRigidBodies().size(); }
};

// Bullet's own way, what PhysicsWorld did before: out of the world, and back in.
void freezeBulletsWay(Heap& h, int i) {
  btRigidBody* b = h.balls[static_cast<size_t>(i)].get();
  h.world.removeRigidBody(b);
  b->setLinearVelocity(btVector3(0, 0, 0));
  b->setAngularVelocity(btVector3(0, 0, 0));
  b->setMassProps(0.0, btVector3(0, 0, 0));
  b->updateInertiaTensor();
  h.world.addRigidBody(b, btBroadphaseProxy::StaticFilter, btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
}
void thawBulletsWay(Heap& h, int i) {
  btRigidBody* b = h.balls[static_cast<size_t>(i)].get();
  h.world.removeRigidBody(b);
  btVector3 inertia;
  h.sphere.calculateLocalInertia(kMass, inertia);
  b->setMassProps(kMass, inertia);
  b->updateInertiaTensor();
  h.world.addRigidBody(b);
  b->activate(true);
}

TEST(BodyFreeze, AFrozenBodyIsStaticAsleepAndPairedOnlyWithMovingBodies) {
  Heap h;
  for (int i = 0; i < 27; ++i)
    if (i != 13) freezeInPlace(*h.balls[static_cast<size_t>(i)], h.world, h.sweep);
  for (int i = 0; i < 27; ++i) {
    const btRigidBody& b = *h.balls[static_cast<size_t>(i)];
    if (i == 13) {
      EXPECT_FALSE(b.isStaticObject());
      EXPECT_TRUE(h.integrated(i));
      continue;
    }
    EXPECT_TRUE(b.isStaticObject()) << i;
    EXPECT_EQ(b.getInvMass(), 0.0) << i;
    EXPECT_EQ(b.getActivationState(), ISLAND_SLEEPING) << i;
    EXPECT_FALSE(h.integrated(i)) << i;
  }
  int with_middle = 0;
  for (const auto& [x, y] : h.pairs()) {
    EXPECT_TRUE(x == 13 || y == 13) << "a pair of two static bodies: " << x << ", " << y;
    with_middle += x == 13 || y == 13;
  }
  EXPECT_EQ(with_middle, 27) << "the moving middle ball pairs with the 26 balls around it and the floor (its box has Bullet's 2 cm contact margin)";
}

TEST(BodyFreeze, InPlaceLeavesTheSamePairsAsBulletsOwnWay) {
  Heap ours, bullets;
  const std::vector<std::pair<int, bool>> ops = {{0, true}, {1, true}, {13, true}, {4, true}, {13, false}, {0, false},
                                                 {26, true}, {13, true}, {4, false}, {1, false}, {26, false}, {13, false}};
  for (int i = 0; i < 27; ++i) {
    freezeInPlace(*ours.balls[static_cast<size_t>(i)], ours.world, ours.sweep);
    freezeBulletsWay(bullets, i);
  }
  ASSERT_EQ(ours.pairs(), bullets.pairs());
  EXPECT_TRUE(ours.pairs().empty()) << "everything static: nothing to pair";
  for (int i : {4, 10, 13, 22}) {  // a column through the middle moves
    thawInPlace(*ours.balls[static_cast<size_t>(i)], kMass, ours.world, ours.sweep);
    thawBulletsWay(bullets, i);
    ASSERT_EQ(ours.pairs(), bullets.pairs()) << "after thawing " << i;
  }
  for (const auto& [i, freeze] : ops) {
    if (freeze) {
      freezeInPlace(*ours.balls[static_cast<size_t>(i)], ours.world, ours.sweep);
      freezeBulletsWay(bullets, i);
    } else {
      thawInPlace(*ours.balls[static_cast<size_t>(i)], kMass, ours.world, ours.sweep);
      thawBulletsWay(bullets, i);
    }
    ASSERT_EQ(ours.pairs(), bullets.pairs()) << (freeze ? "after freezing " : "after thawing ") << i;
  }
  EXPECT_FALSE(ours.pairs().empty());
}

TEST(BodyFreeze, AThawedBodyFallsAndRestsOnTheFrozenHeap) {
  Heap h;
  for (int i = 0; i < 27; ++i) freezeInPlace(*h.balls[static_cast<size_t>(i)], h.world, h.sweep);
  btRigidBody& top = *h.balls[22];  // the top layer's middle
  const btVector3 rest = top.getWorldTransform().getOrigin();
  btTransform lifted = top.getWorldTransform();
  lifted.getOrigin() += btVector3(0, 0, 0.01);
  top.setWorldTransform(lifted);
  h.sweep.setAabb(top.getBroadphaseHandle(), lifted.getOrigin() - btVector3(kRadius, kRadius, kRadius),
                  lifted.getOrigin() + btVector3(kRadius, kRadius, kRadius), &h.dispatcher);
  thawInPlace(top, kMass, h.world, h.sweep);
  EXPECT_TRUE(h.integrated(22));
  EXPECT_EQ(top.getInvMass(), 1.0 / kMass);
  for (int k = 0; k < 400; ++k) h.world.stepSimulation(0.0025, 0, 0.0025);
  const btVector3 now = top.getWorldTransform().getOrigin();
  EXPECT_NEAR(now.z(), rest.z(), 0.0005) << "it fell 1 cm onto the ball below it and stayed there";
  EXPECT_NEAR(now.x(), rest.x(), 0.001);
  EXPECT_NEAR(now.y(), rest.y(), 0.001);
  for (int i = 0; i < 27; ++i) {
    if (i == 22) continue;
    EXPECT_TRUE(h.balls[static_cast<size_t>(i)]->isStaticObject()) << i;
  }
}

// The world's per-step walks over its objects (RiderWorld::walked) pass over the frozen bodies
// once a freeze has given them a static body's island values, visit them again when thawed, and
// keep the world's array order; a link's collider is never passed over.
TEST(BodyFreeze, TheWorldsWalksPassOverFrozenBodiesOnly) {
  Heap h;
  h.world.stepSimulation(0.0025, 0, 0.0025);
  for (int i = 0; i < 10; ++i) freezeInPlace(*h.balls[static_cast<size_t>(i)], h.world, h.sweep);
  auto walked = [&](int i) {
    const auto& w = h.world.walked();
    return std::find(w.begin(), w.end(), h.balls[static_cast<size_t>(i)].get()) != w.end();
  };
  for (int i = 0; i < 27; ++i) EXPECT_EQ(walked(i), i >= 10) << i;
  thawInPlace(*h.balls[3], kMass, h.world, h.sweep);
  EXPECT_TRUE(walked(3));
  EXPECT_FALSE(walked(4));
  for (int k = 0; k < 40; ++k) h.world.stepSimulation(0.0025, 0, 0.0025);
  const auto& w = h.world.walked();
  for (size_t k = 1; k < w.size(); ++k) EXPECT_LT(w[k - 1]->getWorldArrayIndex(), w[k]->getWorldArrayIndex());
  for (int i = 0; i < 10; ++i) {
    if (i != 3) {
      EXPECT_EQ(h.balls[static_cast<size_t>(i)]->getIslandTag(), -1) << i;  // as Bullet's walk would leave it
    }
  }

  // The same marks on a fixed base's collider, which Bullet wakes with its body: never passed over
  btMultiBody base(0, 0.0, btVector3(0, 0, 0), true, false);
  btMultiBodyLinkCollider collider(&base, -1);
  collider.setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
  collider.forceActivationState(FIXED_BASE_MULTI_BODY);
  collider.setIslandTag(-1);
  collider.setCompanionId(-2);
  EXPECT_FALSE(settledStatic(collider));
  EXPECT_TRUE(settledStatic(*h.balls[4]));
}

}  // namespace
}  // namespace feedsim::physics
