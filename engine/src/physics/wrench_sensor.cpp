#include "physics/wrench_sensor.hpp"

#include <algorithm>

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "physics/link_proxy.hpp"

namespace feedsim::physics {

void WrenchSensor::sense(const std::vector<btPersistentManifold*>& manifolds, const std::function<int(const btCollisionObject*)>& linkOf,
                         const Eigen::Vector3d& origin, double t, double dt, double period) {
  const btVector3 o(origin.x(), origin.y(), origin.z());
  btVector3 f(0, 0, 0), tau(0, 0, 0);
  auto counts = [&](int l) { return l >= 0 && static_cast<size_t>(l) < sensed_.size() && sensed_[static_cast<size_t>(l)]; };
  // Only a link's collider or its proxy stands for a link: the food's thousands of manifolds
  // among themselves are passed over without asking `linkOf`.
  auto mayBeLink = [](const btCollisionObject* o) { return btMultiBodyLinkCollider::upcast(o) != nullptr || isProxy(o); };
  for (const btPersistentManifold* m : manifolds) {
    if (!mayBeLink(m->getBody0()) && !mayBeLink(m->getBody1())) continue;
    const bool on0 = counts(linkOf(m->getBody0())), on1 = counts(linkOf(m->getBody1()));
    if (on0 == on1) continue;  // neither, or the robot against itself (never collides)
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      // The impulse on body 0; body 1 gets the opposite.
      btVector3 j = p.m_normalWorldOnB * p.getAppliedImpulse() + p.m_lateralFrictionDir1 * p.m_appliedImpulseLateral1 +
                    p.m_lateralFrictionDir2 * p.m_appliedImpulseLateral2;
      const btVector3 at = on0 ? p.getPositionWorldOnA() : p.getPositionWorldOnB();
      if (!on0) j = -j;
      f += j;
      tau += (at - o).cross(j);
    }
  }
  Eigen::Matrix<double, 6, 1> v;
  v << f.x(), f.y(), f.z(), tau.x(), tau.y(), tau.z();
  steps_.emplace_back(t, v);
  const double window = std::max(period, dt);  // half a step of slack for the summed step times
  while (t - steps_.front().first > window - 0.5 * dt) steps_.pop_front();
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> WrenchSensor::reading(double period) const {
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
  for (const auto& step : steps_) sum += step.second;
  sum /= period;
  return {sum.head<3>(), sum.tail<3>()};
}

}  // namespace feedsim::physics
