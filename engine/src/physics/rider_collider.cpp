#include "physics/rider_collider.hpp"

#include <new>

namespace feedsim::physics {

bool settledStatic(const btCollisionObject& o) {
  // Not a multibody's link collider: Bullet switches a fixed base's collider between active and
  // FIXED_BASE_MULTI_BODY as the body wakes and sleeps, and nothing would mark the change.
  if (btMultiBodyLinkCollider::upcast(&o)) return false;
  const int flags = o.getCollisionFlags();
  return (flags & btCollisionObject::CF_STATIC_OBJECT) && !(flags & btCollisionObject::CF_KINEMATIC_OBJECT) && !o.isActive() &&
         o.getIslandTag() == -1 && o.getCompanionId() == -2 && o.getHitFraction() == btScalar(1.);
}

void RiderIslands::updateActivationState(btCollisionWorld* world, btDispatcher* dispatcher) {
  // Each object its own island (Bullet 3.24's walk with STATIC_SIMULATION_ISLAND_OPTIMIZATION),
  // then the touching pairs united. The world is the RiderWorld that installed these islands.
  int index = 0;
  for (btCollisionObject* o : static_cast<RiderWorld*>(world)->walked()) {
    if (!o->isStaticOrKinematicObject()) o->setIslandTag(index++);
    o->setCompanionId(-1);
    o->setHitFraction(btScalar(1.));
  }
  initUnionFind(index);
  findUnions(dispatcher, world);
  for (const auto& [rider, body] : riders)
    if (rider->getIslandTag() >= 0 && body->getIslandTag() >= 0) getUnionFind().unite(rider->getIslandTag(), body->getIslandTag());
}

void RiderIslands::storeIslandActivationState(btCollisionWorld* world) {
  int index = 0;  // Bullet 3.24's walk: the island ids ('find' values) into the tags
  for (btCollisionObject* o : static_cast<RiderWorld*>(world)->walked()) {
    if (!o->isStaticOrKinematicObject()) {
      o->setIslandTag(getUnionFind().find(index));
      getUnionFind().getElement(index).m_sz = o->getWorldArrayIndex();  // the object's place in the world's array
      o->setCompanionId(-1);
      index++;
    } else {
      o->setIslandTag(-1);
      o->setCompanionId(-2);
    }
  }
}

const std::vector<btCollisionObject*>& RiderWorld::walked() {
  if (walked_stale_) {
    walked_.clear();
    for (int i = 0; i < m_collisionObjects.size(); i++)
      if (!settledStatic(*m_collisionObjects[i])) walked_.push_back(m_collisionObjects[i]);
    walked_stale_ = false;
  }
  return walked_;
}

void RiderWorld::addCollisionObject(btCollisionObject* o, int group, int mask) {
  btMultiBodyDynamicsWorld::addCollisionObject(o, group, mask);
  walked_stale_ = true;
}

void RiderWorld::removeCollisionObject(btCollisionObject* o) {
  btMultiBodyDynamicsWorld::removeCollisionObject(o);
  walked_stale_ = true;
}

void RiderWorld::removeRigidBody(btRigidBody* body) {
  btMultiBodyDynamicsWorld::removeRigidBody(body);
  walked_stale_ = true;
}

void RiderWorld::updateAabbs() {
  if (m_forceUpdateAllAabbs) {  // every box, static ones too
    btMultiBodyDynamicsWorld::updateAabbs();
    return;
  }
  for (btCollisionObject* o : walked())  // only active objects' boxes (a settled static one is not active)
    if (o->isActive()) updateSingleAabb(o);
}

void RiderWorld::saveKinematicState(btScalar dt) {
  for (btCollisionObject* o : walked()) {  // Bullet 3.24's btDiscreteDynamicsWorld walk
    btRigidBody* body = btRigidBody::upcast(o);
    if (body && body->getActivationState() != ISLAND_SLEEPING && body->isKinematicObject()) body->saveKinematicState(dt);
  }
  for (int i = 0; i < m_multiBodies.size(); i++) {  // and btMultiBodyDynamicsWorld's
    btMultiBody* mb = m_multiBodies[i];
    if (mb->isBaseKinematic()) mb->saveKinematicState(dt);
  }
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
