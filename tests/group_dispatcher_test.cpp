// The dispatcher's list of manifolds between contact groups (engine/src/physics/group_dispatcher.cpp):
// at every step exactly the manifolds a walk over all of them keeps, in the walk's order, while
// pairs come and go and bodies leave the world.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "physics/group_dispatcher.hpp"

namespace feedsim::physics {
namespace {

TEST(GroupDispatcher, ListsTheManifoldsBetweenGroupsInTheDispatchersOrder) {
  btDefaultCollisionConfiguration config;
  GroupDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btBoxShape floor_shape{btVector3(0.2, 0.2, 0.01)};
  btSphereShape sphere{0.003};
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  auto add = [&](btCollisionShape* shape, double mass, const btVector3& at, int group) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
    info.m_startWorldTransform.setOrigin(at);
    info.m_restitution = 0.6;  // bouncing: contacts begin and end
    bodies.push_back(std::make_unique<btRigidBody>(info));
    bodies.back()->setUserIndex2(group);
    bodies.back()->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(bodies.back().get());
  };
  add(&floor_shape, 0.0, btVector3(0, 0, -0.01), -1);
  for (int i = 0; i < 60; ++i)  // a column of spheres in two groups and none, falling in a heap
    add(&sphere, 1e-4, btVector3(0.004 * (i % 4), 0.004 * ((i / 4) % 3), 0.004 + 0.0055 * i), i % 3 == 0 ? 0 : 1 + i % 2);
  int released_any = 0, cross_seen = 0;
  for (int step = 0; step < 1500; ++step) {
    world.stepSimulation(0.0025, 0, 0.0025);
    if (step % 100 == 50 && bodies.size() > 20) {  // a body leaves: its manifolds go, the last takes their places
      world.removeRigidBody(bodies[bodies.size() / 2].get());
      bodies.erase(bodies.begin() + static_cast<long>(bodies.size() / 2));
      ++released_any;
    }
    std::vector<btPersistentManifold*> walk;
    for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
      btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
      if (!withinGroup(m->getBody0(), m->getBody1())) walk.push_back(m);
    }
    ASSERT_EQ(dispatcher.crossGroupManifolds(), walk) << "step " << step;
    cross_seen += static_cast<int>(walk.size());
  }
  EXPECT_GT(released_any, 5);
  EXPECT_GT(cross_seen, 1000);
  for (auto& b : bodies) world.removeRigidBody(b.get());
}

}  // namespace
}  // namespace feedsim::physics
