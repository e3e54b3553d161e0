// Per-contact material rules, applied by Bullet as each contact point is added (private to the engine).
#pragma once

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
bool noSpinningAgainstLinks(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int part_a, int index_a,
                            const btCollisionObjectWrapper* b, int part_b, int index_b);

}  // namespace feedsim::physics
