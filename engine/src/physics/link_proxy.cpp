#include "physics/link_proxy.hpp"

namespace feedsim::physics {
namespace {

// The group a proxied link hands to proxies includes g.
bool proxiedFor(const btCollisionObject* link, int g) {
  const int mark = link->getUserIndex3();
  return g > 0 && g < 31 && mark > 0 && ((mark >> g) & 1) != 0;
}

bool allowed(const btCollisionObject* x, const btCollisionObject* y) {
  if (isProxy(x)) return y->getUserIndex2() == proxyGroup(x);  // only its group's bodies
  return !(btMultiBodyLinkCollider::upcast(x) && proxiedFor(x, y->getUserIndex2()));
}

}  // namespace

bool ProxyFilter::needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const {
  if (!((a->m_collisionFilterGroup & b->m_collisionFilterMask) && (b->m_collisionFilterGroup & a->m_collisionFilterMask))) return false;
  const auto* x = static_cast<const btCollisionObject*>(a->m_clientObject);
  const auto* y = static_cast<const btCollisionObject*>(b->m_clientObject);
  return allowed(x, y) && allowed(y, x);
}

LinkProxy makeLinkProxy(btMultiBodyLinkCollider& link, int group) {
  LinkProxy p;
  btVector3 lo, hi;
  link.getCollisionShape()->getAabb(btTransform::getIdentity(), lo, hi);
  p.offset = (lo + hi) * 0.5;
  p.shape = std::make_unique<btCompoundShape>(false, 1);
  p.shape->addChildShape(btTransform(btQuaternion::getIdentity(), -p.offset), link.getCollisionShape());
  p.shape->setMargin(link.getCollisionShape()->getMargin());
  btVector3 inertia(0, 0, 0);
  p.shape->calculateLocalInertia(kProxyMass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(kProxyMass, nullptr, p.shape.get(), inertia);
  info.m_friction = link.getFriction();
  info.m_rollingFriction = link.getRollingFriction();
  info.m_spinningFriction = link.getSpinningFriction();
  info.m_restitution = link.getRestitution();
  p.body = std::make_unique<btRigidBody>(info);
  p.body->setFlags(p.body->getFlags() | BT_DISABLE_WORLD_GRAVITY);
  p.body->setGravity(btVector3(0, 0, 0));
  p.body->setActivationState(DISABLE_DEACTIVATION);
  p.body->setUserIndex3(-2 - group);
  const int mark = link.getUserIndex3() > 0 ? link.getUserIndex3() : 0;
  link.setUserIndex3(mark | (1 << group));
  syncProxy(*p.body, link, p.offset);
  const btMatrix3x3 I = btMatrix3x3::getIdentity();
  // The link collider's frame is its Bullet link's (COM) frame (rider_collider.hpp).
  p.weld = std::make_unique<btMultiBodyFixedConstraint>(link.m_multiBody, link.m_link, p.body.get(), p.offset,
                                                        btVector3(0, 0, 0), I, I);
  return p;
}

void syncProxy(btRigidBody& p, const btMultiBodyLinkCollider& link, const btVector3& offset) {
  const btTransform T = link.getWorldTransform() * btTransform(btQuaternion::getIdentity(), offset);
  p.setWorldTransform(T);
  p.setInterpolationWorldTransform(T);
  p.setLinearVelocity(btVector3(0, 0, 0));
  p.setAngularVelocity(btVector3(0, 0, 0));
  p.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  p.setInterpolationAngularVelocity(btVector3(0, 0, 0));
}

}  // namespace feedsim::physics
