// Contact material rules: the food's spinning resistance against the arm.
#include "physics/contact_material.hpp"

#include <algorithm>

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "physics/link_proxy.hpp"

namespace feedsim::physics {

namespace {

// The soft contact rule of link collider `link` with `other`, if it has one.
const SoftContact* softWith(const btCollisionObject* link, const btCollisionObject* other) {
  if (!btMultiBodyLinkCollider::upcast(link) || !link->getUserPointer()) return nullptr;
  const auto* soft = static_cast<const SoftContact*>(link->getUserPointer());
  return std::find(soft->surfaces.begin(), soft->surfaces.end(), other) != soft->surfaces.end() ? soft : nullptr;
}

}  // namespace

bool contactMaterial(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                     const btCollisionObjectWrapper* b, int, int) {
  const btCollisionObject *x = a->getCollisionObject(), *y = b->getCollisionObject();
  if (btMultiBodyLinkCollider::upcast(x) || btMultiBodyLinkCollider::upcast(y) || isProxy(x) || isProxy(y))
    cp.m_combinedSpinningFriction = 0.0;
  const SoftContact* soft = softWith(x, y);
  if (!soft) soft = softWith(y, x);
  if (soft) {
    if (cp.m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING) {  // a compliant surface too: in series
      cp.m_combinedContactStiffness1 = 1.0 / (1.0 / cp.m_combinedContactStiffness1 + 1.0 / soft->stiffness);
      cp.m_combinedContactDamping1 += soft->damping;
    } else {
      cp.m_combinedContactStiffness1 = soft->stiffness;
      cp.m_combinedContactDamping1 = soft->damping;
    }
    cp.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
  }
  return true;
}

}  // namespace feedsim::physics
