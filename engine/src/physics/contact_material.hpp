// Per-contact material rules, applied by Bullet as each contact point is added (private to the engine).
#pragma once

#include <vector>

#include <btBulletCollisionCommon.h>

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
//
// And for a robot link flagged so, with a SoftContact as its user pointer (PhysicsWorld::
// setSoftContacts: the utensils): its contacts with the surfaces listed there become springs with
// dampers, per contact point, in series with the surface's own compliance if it has one. Its
// other contacts (the food, the head) stay as they are.
bool contactMaterial(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int part_a, int index_a,
                     const btCollisionObjectWrapper* b, int part_b, int index_b);

// A link's soft contacts (contactMaterial): N/m and N s/m per contact point, with these bodies.
struct SoftContact {
  double stiffness = 0.0;
  double damping = 0.0;
  std::vector<const btCollisionObject*> surfaces;
};

}  // namespace feedsim::physics
