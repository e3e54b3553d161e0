// Bullet's collision dispatcher that also lists the manifolds between bodies of different contact
// groups (private to engine/src/physics): the ones contact reporting, the wrist sensor and
// PhysicsWorld::groupContacts read, without walking the food's thousands of manifolds among
// themselves. A contact group is a collision object's user index 2 (> 0; 0 or less: none).
#pragma once

#include <vector>

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

namespace feedsim::physics {

// Two bodies of one contact group (both > 0 and equal).
inline bool withinGroup(const btCollisionObject* a, const btCollisionObject* b) {
  const int g = a->getUserIndex2();
  return g > 0 && g == b->getUserIndex2();
}

class GroupDispatcher : public btCollisionDispatcher {
 public:
  explicit GroupDispatcher(btCollisionConfiguration* config) : btCollisionDispatcher(config) {}
  btPersistentManifold* getNewManifold(const btCollisionObject* b0, const btCollisionObject* b1) override;
  void releaseManifold(btPersistentManifold* manifold) override;
  // Every manifold whose bodies are not within one group, in the dispatcher's own order
  // (getManifoldByIndexInternal's), so that sums over them add in the same order as a walk
  // over all manifolds. (A body's group must not change while it has manifolds.)
  const std::vector<btPersistentManifold*>& crossGroupManifolds() const { return cross_; }

 private:
  std::vector<btPersistentManifold*> cross_;  // ascending m_index1a, the manifold's index in the dispatcher
};

}  // namespace feedsim::physics
