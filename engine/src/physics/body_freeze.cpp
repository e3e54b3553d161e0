#include "physics/body_freeze.hpp"

#include <BulletCollision/CollisionShapes/btCollisionShape.h>

#include "physics/rider_collider.hpp"

namespace feedsim::physics {
namespace {

// The box Bullet gives a body it adds (its shape's, without the contact breaking margin that
// updateSingleAabb adds to moving bodies).
void setShapeBox(btRigidBody& body, btBroadphaseInterface& broadphase, btDispatcher* dispatcher) {
  btVector3 lo, hi;
  body.getCollisionShape()->getAabb(body.getWorldTransform(), lo, hi);
  broadphase.setAabb(body.getBroadphaseHandle(), lo, hi, dispatcher);
}

void setAtRest(btRigidBody& body) {
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setAngularVelocity(btVector3(0, 0, 0));
}

}  // namespace

SweepBroadphase::SweepBroadphase(const btVector3& lo, const btVector3& hi, unsigned max_handles)
    : bt32BitAxisSweep3(lo, hi, max_handles, nullptr, /*disableRaycastAccelerator=*/true) {}

void SweepBroadphase::overlapping(const btBroadphaseProxy* p, btAlignedObjectArray<btBroadphaseProxy*>& out) const {
  out.resize(0);
  const Handle* a = static_cast<const Handle*>(p);
  const Edge* x = m_pEdges[0];
  for (unsigned i = 1; i < 2u * m_numHandles + 1; ++i) {
    if (!x[i].IsMax()) continue;
    const Handle* b = getHandle(x[i].m_handle);
    if (b == a) continue;
    bool overlap = true;
    for (int axis = 0; axis < 3 && overlap; ++axis)
      overlap = a->m_maxEdges[axis] > b->m_minEdges[axis] && b->m_maxEdges[axis] > a->m_minEdges[axis];
    if (overlap) out.push_back(const_cast<Handle*>(b));
  }
}

void freezeInPlace(btRigidBody& body, RiderWorld& world, SweepBroadphase& sweep) {
  world.nonStaticBodies().remove(&body);
  setAtRest(body);
  body.setMassProps(0.0, btVector3(0, 0, 0));  // also marks it static
  body.updateInertiaTensor();
  body.setActivationState(ISLAND_SLEEPING);
  btBroadphaseProxy* p = body.getBroadphaseHandle();
  p->m_collisionFilterGroup = btBroadphaseProxy::StaticFilter;
  p->m_collisionFilterMask = btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter;
  btDispatcher* dispatcher = world.getDispatcher();
  setShapeBox(body, sweep, dispatcher);
  btOverlappingPairCache* pairs = sweep.getOverlappingPairCache();
  btAlignedObjectArray<btBroadphaseProxy*> near;
  sweep.overlapping(p, near);
  for (int i = 0; i < near.size(); ++i)
    if (!pairs->needsBroadphaseCollision(p, near[i])) pairs->removeOverlappingPair(p, near[i], dispatcher);
  // What the next step's walks over the objects give a static one (nothing reads them before):
  // settled, the world's walks pass over it from then on (RiderWorld::walked).
  body.setIslandTag(-1);
  body.setCompanionId(-2);
  body.setHitFraction(1.);
  world.changedObjects();
}

void thawInPlace(btRigidBody& body, double mass, RiderWorld& world, SweepBroadphase& sweep) {
  btVector3 inertia(0, 0, 0);
  body.getCollisionShape()->calculateLocalInertia(mass, inertia);
  body.setMassProps(mass, inertia);
  body.updateInertiaTensor();
  setAtRest(body);
  if (!(body.getFlags() & BT_DISABLE_WORLD_GRAVITY)) body.setGravity(world.getGravity());
  world.nonStaticBodies().push_back(&body);
  btBroadphaseProxy* p = body.getBroadphaseHandle();
  p->m_collisionFilterGroup = btBroadphaseProxy::DefaultFilter;
  p->m_collisionFilterMask = btBroadphaseProxy::AllFilter;
  btOverlappingPairCache* pairs = sweep.getOverlappingPairCache();
  btAlignedObjectArray<btBroadphaseProxy*> near;
  sweep.overlapping(p, near);
  for (int i = 0; i < near.size(); ++i) pairs->addOverlappingPair(p, near[i]);  // filtered; an existing pair stays as it is
  body.activate(true);
  world.changedObjects();  // walked again
}

}  // namespace feedsim::physics
