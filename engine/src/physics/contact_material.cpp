// Contact material rules: the food's spinning resistance against the arm; compliant contacts.
#include "physics/contact_material.hpp"

#include <algorithm>

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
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

// How far a contact point is below the surface (m), 0 when it is not.
double penetration(const btManifoldPoint& p) { return std::max(0.0, -static_cast<double>(p.getDistance())); }

bool compliantBody(const btCollisionObject* o) {
  return (o->getCollisionFlags() & btCollisionObject::CF_HAS_CONTACT_STIFFNESS_DAMPING) != 0;
}

}  // namespace

bool contactMaterial(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                     const btCollisionObjectWrapper* b, int, int) {
  const btCollisionObject *x = a->getCollisionObject(), *y = b->getCollisionObject();
  if (btMultiBodyLinkCollider::upcast(x) || btMultiBodyLinkCollider::upcast(y) || isProxy(x) || isProxy(y))
    cp.m_combinedSpinningFriction = 0.0;
  return true;
}

std::optional<Compliance> pairCompliance(const btCollisionObject* a, const btCollisionObject* b) {
  std::optional<Compliance> c;
  if (compliantBody(a) || compliantBody(b))  // as btManifoldResult combines them for each new point
    c = Compliance{btManifoldResult::calculateCombinedContactStiffness(a, b),
                   btManifoldResult::calculateCombinedContactDamping(a, b)};
  const SoftContact* soft = softWith(a, b);
  if (!soft) soft = softWith(b, a);
  if (soft) {
    if (c) c = Compliance{1.0 / (1.0 / c->stiffness + 1.0 / soft->stiffness), c->damping + soft->damping};
    else c = Compliance{soft->stiffness, soft->damping};
  }
  return c;
}

void shareCompliance(btPersistentManifold& m) {
  const int n = m.getNumContacts();
  if (n == 0) return;
  const std::optional<Compliance> c = pairCompliance(m.getBody0(), m.getBody1());
  if (!c) return;
  double depth_sum = 0.0;
  for (int k = 0; k < n; ++k) depth_sum += penetration(m.getContactPoint(k));
  for (int k = 0; k < n; ++k) {
    btManifoldPoint& p = m.getContactPoint(k);
    const double share = depth_sum > 0.0 ? penetration(p) / depth_sum : 1.0 / n;
    p.m_combinedContactStiffness1 = c->stiffness * share;
    p.m_combinedContactDamping1 = c->damping * share;
    p.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
  }
}

void CompliantContactSolver::solveMultiBodyGroup(btCollisionObject** bodies, int num_bodies,
                                                 btPersistentManifold** manifolds, int num_manifolds,
                                                 btTypedConstraint** constraints, int num_constraints,
                                                 btMultiBodyConstraint** mb_constraints, int num_mb_constraints,
                                                 const btContactSolverInfo& info, btIDebugDraw* debug,
                                                 btDispatcher* dispatcher) {
  for (int i = 0; i < num_manifolds; ++i) shareCompliance(*manifolds[i]);
  CachedRowSolver::solveMultiBodyGroup(bodies, num_bodies, manifolds, num_manifolds, constraints,
                                                   num_constraints, mb_constraints, num_mb_constraints, info,
                                                   debug, dispatcher);
}

}  // namespace feedsim::physics
