#include "physics/rider_collider.hpp"

#include <new>

namespace feedsim::physics {

void RiderIslands::updateActivationState(btCollisionWorld* world, btDispatcher* dispatcher) {
  btSimulationIslandManager::updateActivationState(world, dispatcher);  // each object its own island, then touching pairs united
  for (const auto& [rider, body] : riders)
    if (rider->getIslandTag() >= 0 && body->getIslandTag() >= 0) getUnionFind().unite(rider->getIslandTag(), body->getIslandTag());
}

RiderWorld::RiderWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase, btMultiBodyConstraintSolver* solver,
                       btCollisionConfiguration* config)
    : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, config) {
  // The base class made and owns its island manager (aligned allocation, freed the same way in
  // its destructor): replaced by ours before any step.
  m_islandManager->~btSimulationIslandManager();
  btAlignedFree(m_islandManager);
  m_islandManager = new (btAlignedAlloc(sizeof(RiderIslands), 16)) RiderIslands();
}

void RiderWorld::followRiders() {
  for (const auto& [rider, body] : islands().riders) {
    rider->setWorldTransform(body->getWorldTransform());
    rider->setInterpolationWorldTransform(body->getInterpolationWorldTransform());
    if (rider->getActivationState() != body->getActivationState()) rider->forceActivationState(body->getActivationState());
  }
}

}  // namespace feedsim::physics
