#include "physics/group_dispatcher.hpp"

#include <algorithm>

namespace feedsim::physics {

namespace {
bool byIndex(const btPersistentManifold* m, int index) { return m->m_index1a < index; }
}  // namespace

btPersistentManifold* GroupDispatcher::getNewManifold(const btCollisionObject* b0, const btCollisionObject* b1) {
  btPersistentManifold* m = btCollisionDispatcher::getNewManifold(b0, b1);
  if (m && !withinGroup(b0, b1)) cross_.push_back(m);  // the dispatcher's last: the order holds
  return m;
}

void GroupDispatcher::releaseManifold(btPersistentManifold* manifold) {
  // Bullet moves its last manifold into the released one's index (m_index1a): the list follows.
  const int index = manifold->m_index1a;
  btPersistentManifold* last = getManifoldByIndexInternal(getNumManifolds() - 1);
  if (!withinGroup(manifold->getBody0(), manifold->getBody1())) {
    const auto it = std::lower_bound(cross_.begin(), cross_.end(), index, byIndex);
    if (it != cross_.end() && *it == manifold) cross_.erase(it);
  }
  const bool moves = last != manifold && !withinGroup(last->getBody0(), last->getBody1());
  if (moves) cross_.pop_back();  // the highest index: the list's last
  btCollisionDispatcher::releaseManifold(manifold);
  if (moves) cross_.insert(std::lower_bound(cross_.begin(), cross_.end(), index, byIndex), last);
}

}  // namespace feedsim::physics
