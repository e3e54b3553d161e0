// The colliders of links merged into another link's Bullet body (link_layout.hpp; private to the
// engine). Bullet moves, wakes and puts to sleep one collider per btMultiBody link; a merged link
// keeps a collider of its own (its contacts keep its name, its compliance and its wrench), on the
// same Bullet link, which rides along with the link's own collider.
#pragma once

#include <utility>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace feedsim::physics {

// Bullet's island manager that also keeps each rider in its body's simulation island, so the arm
// and everything touching any of its colliders are solved together. (Not a multibody constraint:
// the solver's row order follows the world's multibody constraints, and the arm's motors with it.)
// Installed by RiderWorld alone; its two walks over the objects visit RiderWorld::walked().
class RiderIslands : public btSimulationIslandManager {
 public:
  // Every rider of the world, with the collider Bullet moves for its link.
  std::vector<std::pair<btMultiBodyLinkCollider*, const btMultiBodyLinkCollider*>> riders;
  void updateActivationState(btCollisionWorld* world, btDispatcher* dispatcher) override;
  void storeIslandActivationState(btCollisionWorld* world) override;
};

// Bullet's multibody world with RiderIslands as its island manager, whose walks over every
// collision object each step (the boxes, the kinematic state, the islands' activation state)
// pass over the settled static ones: a static, not kinematic, inactive object (not a link's
// collider) whose island tag, companion and hit fraction already hold the values those walks
// give a static object (-1, -2, 1) is left exactly as they would leave it (the food's frozen
// heap: body_freeze.hpp). Only freezing and thawing (changedObjects), adding and removing change
// which objects those are: Bullet activates no static rigid body unless forced.
class RiderWorld : public btMultiBodyDynamicsWorld {
 public:
  RiderWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase, btMultiBodyConstraintSolver* solver,
             btCollisionConfiguration* config);
  // `rider` rides on `body`, the collider Bullet moves for their link.
  void addRider(btMultiBodyLinkCollider& rider, const btMultiBodyLinkCollider& body) { islands().riders.emplace_back(&rider, &body); }
  // Every rider where its body's collider is, awake or asleep as it is (after every step and every
  // pose change). Both shapes are in the link's Bullet (COM) frame: they share its world transform.
  void followRiders();
  // The world's dynamic rigid bodies, the ones it integrates (body_freeze.hpp changes the list in place).
  btAlignedObjectArray<btRigidBody*>& nonStaticBodies() { return m_nonStaticRigidBodies; }
  // The collision objects the walks visit, in the world's array order: every one but the settled
  // static ones (above), found again after any change marked by changedObjects().
  const std::vector<btCollisionObject*>& walked();
  // An object was frozen or thawed (its flags or activation changed): walked() is found again.
  void changedObjects() { walked_stale_ = true; }
  void addCollisionObject(btCollisionObject* o, int group = btBroadphaseProxy::StaticFilter,
                          int mask = btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter) override;  // Bullet's defaults
  void removeCollisionObject(btCollisionObject* o) override;
  void removeRigidBody(btRigidBody* body) override;
  void updateAabbs() override;
  void saveKinematicState(btScalar dt) override;

 private:
  RiderIslands& islands() { return *static_cast<RiderIslands*>(m_islandManager); }
  std::vector<btCollisionObject*> walked_;
  bool walked_stale_ = true;
};

// A static object that the walks of a step would leave as it is (RiderWorld).
bool settledStatic(const btCollisionObject& o);

}  // namespace feedsim::physics
