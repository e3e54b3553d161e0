// Contact material rules: the food's spinning resistance against the arm.
#include "physics/contact_material.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace feedsim::physics {

bool noSpinningAgainstLinks(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                            const btCollisionObjectWrapper* b, int, int) {
  if (btMultiBodyLinkCollider::upcast(a->getCollisionObject()) || btMultiBodyLinkCollider::upcast(b->getCollisionObject()))
    cp.m_combinedSpinningFriction = 0.0;
  return true;
}

}  // namespace feedsim::physics
