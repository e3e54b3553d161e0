// Per-contact material rules (private to the engine): applied by Bullet as each contact point is
// added (contactMaterial) and, for compliant pairs, before each solve (shareCompliance).
#pragma once

#include <optional>
#include <vector>

#include <btBulletCollisionCommon.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include "physics/multibody_rows.hpp"

namespace feedsim::physics {

// Bullet's contact-added callback (gContactAddedCallback; it runs for bodies flagged
// CF_CUSTOM_MATERIAL_CALLBACK, the food's spheres with spinning resistance): no spinning
// resistance against a robot link. Returns true (Bullet ignores the value).
//
// Why: every row of a contact with a btMultiBody link fills a Jacobian and a response along the
// whole articulation, and the spin about the contact normal is one of its six rows (normal, two
// friction, two rolling, one spinning; docs/performance.md §4). A particle's spin about the spoon's
// normal moves no food: the bowl holds it by its shape, friction, rolling resistance and cohesion,
// which all stay. Between particles and against the plate spinning resistance stays too.
bool contactMaterial(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int part_a, int index_a,
                     const btCollisionObjectWrapper* b, int part_b, int index_b);

// A link's soft contacts (PhysicsWorld::setSoftContacts, the link collider's user pointer): a
// spring with a damper, N/m and N s/m for each manifold of its contact with each of these bodies.
struct SoftContact {
  double stiffness = 0.0;
  double damping = 0.0;
  std::vector<const btCollisionObject*> surfaces;
};

// A contact's compliance: N/m and N s/m for one manifold of two bodies (all its points).
struct Compliance {
  double stiffness = 0.0;
  double damping = 0.0;
};

// The compliance of a's contact with b, or none when both are rigid there: Bullet's own (either
// body's setContactStiffnessAndDamping; stiffnesses in series, dampings added) in series with a
// link's SoftContact rule for b.
std::optional<Compliance> pairCompliance(const btCollisionObject* a, const btCollisionObject* b);

// Shares a compliant pair's spring and damper among the points of its manifold, in proportion to
// each point's depth (equally while none is below the surface), so that the force follows how deep
// the bodies press, not how many points Bullet's manifold happens to hold (1 to 4, and more of
// them at a shorter step: docs/report.md § Invariance). Rigid pairs are left as they are.
void shareCompliance(btPersistentManifold& m);

// Bullet's multibody solver (its arm rows from a cache: multibody_rows.hpp) with shareCompliance
// applied to every manifold it is given.
class CompliantContactSolver : public CachedRowSolver {
 public:
  void solveMultiBodyGroup(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                           int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                           btMultiBodyConstraint** mb_constraints, int num_mb_constraints,
                           const btContactSolverInfo& info, btIDebugDraw* debug, btDispatcher* dispatcher) override;
};

}  // namespace feedsim::physics
