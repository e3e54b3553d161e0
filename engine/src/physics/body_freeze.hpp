// Freezing a dynamic rigid body in place (PhysicsWorld::freezeBody, thawBody; private to the
// engine): it becomes a static body — mass 0, asleep, filtered as Bullet filters static bodies (no
// pairs with other static bodies) — without leaving the world. Bullet's own way, removeRigidBody
// and addRigidBody, takes its handle out of the sweep and prune and puts it back, each a walk
// over the sorted edges of every body on three axes (~630,000 instructions among ~1,900 bodies,
// docs/performance.md §4). In place, only the pairs the new filter forbids or allows change.
#pragma once

#include <BulletCollision/BroadphaseCollision/btAxisSweep3.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btAlignedObjectArray.h>

namespace feedsim::physics {

class RiderWorld;

// The world's sweep and prune (32-bit, no ray-cast accelerator: nothing casts rays), which can
// list the handles overlapping a handle by its own test (the interleaving of sorted edges).
class SweepBroadphase final : public bt32BitAxisSweep3 {
 public:
  // Over [lo, hi] (m, world frame), for up to max_handles bodies.
  SweepBroadphase(const btVector3& lo, const btVector3& hi, unsigned max_handles);
  // The proxies whose boxes overlap p's on all three axes, p excluded, in the order of their
  // max edges on x (the same every run).
  void overlapping(const btBroadphaseProxy* p, btAlignedObjectArray<btBroadphaseProxy*>& out) const;
};

// `body` (dynamic, in `world`): static in place, at rest, with the box of its shape (no contact
// margin, as Bullet gives a body it adds), and no pair with another static body.
void freezeInPlace(btRigidBody& body, RiderWorld& world, SweepBroadphase& sweep);
// `body` (frozen by freezeInPlace): dynamic again with `mass` (kg) and its shape's inertia, at
// rest and awake, paired again with the static bodies its box overlaps.
void thawInPlace(btRigidBody& body, double mass, RiderWorld& world, SweepBroadphase& sweep);

}  // namespace feedsim::physics
