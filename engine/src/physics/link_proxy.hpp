// Rigid proxies of robot links (private to engine/src/physics; docs/performance.md §4): a contact
// group whose SphereDef names `proxy_links` touches those links only through a rigid body welded
// to each (btMultiBodyFixedConstraint), so that each of its contacts is a row between two rigid
// bodies instead of rows along the arm's multibody chain (~5 rows a contact point, each a
// Jacobian over the 12-link chain). The link keeps its contacts with everything else, the weld
// passes the food's load to the arm, and the arm still yields in a jam. The marks live in a
// collision object's user index 3 (Bullet's default there is -1: neither):
//   a proxy of group g: -(2 + g);   a link whose contacts with group g go through a proxy: bit g set.
#pragma once

#include <memory>
#include <set>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace feedsim::physics {

// The proxy's mass (kg): small beside the arm's, large beside a particle (0.2 g).
constexpr double kProxyMass = 0.05;

inline bool isProxy(const btCollisionObject* o) { return o->getUserIndex3() <= -2; }
// The contact group a proxy serves (> 0), or 0 for other objects.
inline int proxyGroup(const btCollisionObject* o) { return isProxy(o) ? -2 - o->getUserIndex3() : 0; }

// Broadphase filtering for proxies, on top of the groups and masks: a proxy pairs only with
// bodies of its group, and a proxied link never with them.
struct ProxyFilter final : btOverlapFilterCallback {
  bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override;
};

struct LinkProxy {
  std::unique_ptr<btRigidBody> body;
  std::unique_ptr<btMultiBodyFixedConstraint> weld;
  std::unique_ptr<btCompoundShape> shape;  // the link's shape, about the proxy's own origin
  btVector3 offset{0, 0, 0};               // m: the proxy's origin in the link collider's frame
};

// A proxy of `link` (its collision shape, friction and pose; no gravity; never sleeps) for
// contact group `group`, its origin at the centre of the link's shape's box, welded there to the
// link; marks the link as proxied for the group. Add the body and the weld to the world yourself.
// (A merged link's collider has its body's frame, which can lie far from its shape: a proxy with
// its origin there would turn about a point 15 cm from the spoon's bowl, light against the
// food's pushes at the bowl.)
LinkProxy makeLinkProxy(btMultiBodyLinkCollider& link, int group);

// Puts the proxy where its link is (`offset` from the link collider's frame), at rest (after
// joint positions were set, which zeroes the joint velocities).
void syncProxy(btRigidBody& proxy, const btMultiBodyLinkCollider& link, const btVector3& offset);

// The proxies of a world: which link of which robot each stands for, by body id.
class LinkProxies {
 public:
  struct Proxy {
    int robot = -1, link = -1;  // the URDF link it stands for
    int body = -1;              // its body id
    btRigidBody* rigid = nullptr;
    std::unique_ptr<btMultiBodyFixedConstraint> weld;
    std::unique_ptr<btCompoundShape> shape;
    btVector3 offset{0, 0, 0};  // m, in the link collider's frame
  };
  // True the first time for a group: its proxies are to be made.
  bool claim(int group) { return groups_.insert(group).second; }
  void add(Proxy p) { list_.push_back(std::move(p)); }
  const std::vector<Proxy>& list() const { return list_; }
  bool empty() const { return list_.empty(); }
  ProxyFilter& filter() { return filter_; }
  // The URDF link of robot `robot` that body `body` is a proxy of, or -1.
  int linkOf(int robot, int body) const {
    for (const Proxy& p : list_)
      if (p.body == body && p.robot == robot) return p.link;
    return -1;
  }

 private:
  std::vector<Proxy> list_;
  std::set<int> groups_;
  ProxyFilter filter_;
};

}  // namespace feedsim::physics
