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
class RiderIslands : public btSimulationIslandManager {
 public:
  // Every rider of the world, with the collider Bullet moves for its link.
  std::vector<std::pair<btMultiBodyLinkCollider*, const btMultiBodyLinkCollider*>> riders;
  void updateActivationState(btCollisionWorld* world, btDispatcher* dispatcher) override;
};

// Bullet's multibody world with RiderIslands as its island manager.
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

 private:
  RiderIslands& islands() { return *static_cast<RiderIslands*>(m_islandManager); }
};

}  // namespace feedsim::physics
