// Contact material rules: the food's spinning resistance against the arm.
#include "physics/contact_material.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "physics/link_proxy.hpp"

namespace feedsim::physics {

bool noSpinningAgainstLinks(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                            const btCollisionObjectWrapper* b, int, int) {
  const btCollisionObject *x = a->getCollisionObject(), *y = b->getCollisionObject();
  if (btMultiBodyLinkCollider::upcast(x) || btMultiBodyLinkCollider::upcast(y) || isProxy(x) || isProxy(y))
    cp.m_combinedSpinningFriction = 0.0;
  return true;
}

}  // namespace feedsim::physics
