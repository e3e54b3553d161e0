#include "physics/contact_tracker.hpp"

#include <algorithm>

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

namespace feedsim {

bool nameMatches(const std::string& pattern, const std::string& name) {
  // glob match with '*' and '?', iterative with backtracking to the last '*'
  auto glob = [](const std::string& p, const std::string& s) {
    size_t i = 0, j = 0, star = std::string::npos, mark = 0;
    while (j < s.size()) {
      if (i < p.size() && (p[i] == '?' || p[i] == s[j])) {
        ++i;
        ++j;
      } else if (i < p.size() && p[i] == '*') {
        star = i++;
        mark = j;
      } else if (star != std::string::npos) {
        i = star + 1;
        j = ++mark;
      } else {
        return false;
      }
    }
    while (i < p.size() && p[i] == '*') ++i;
    return i == p.size();
  };
  if (glob(pattern, name)) return true;
  const size_t slash = name.find('/');
  return pattern.find('/') == std::string::npos && slash != std::string::npos && glob(pattern, name.substr(0, slash));
}

namespace physics {

std::vector<Contact> scanContacts(btCollisionDispatcher& d, const ContactNamer& name, double dt) {
  constexpr double kTouching = 1e-4;  // m: closest points this near count as touching
  std::map<std::pair<std::string, std::string>, Contact> pairs;
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      if (p.getDistance() >= kTouching) continue;
      std::string a = name(m->getBody0(), p.m_index0), b = name(m->getBody1(), p.m_index1);
      btVector3 on_a = p.getPositionWorldOnA(), n = p.m_normalWorldOnB;  // n points from b to a
      if (b < a) {
        std::swap(a, b);
        on_a = p.getPositionWorldOnB();
        n = -n;
      }
      if (a.rfind("food/", 0) == 0 && b.rfind("food/", 0) == 0) continue;
      const double depth = -p.getDistance(), force = dt > 0.0 ? p.getAppliedImpulse() / dt : 0.0;
      auto [it, fresh] = pairs.try_emplace({a, b});
      Contact& c = it->second;
      if (fresh || depth > c.depth) {
        c.a = a;
        c.b = b;
        c.point = Eigen::Vector3d(on_a.x(), on_a.y(), on_a.z());
        c.normal = Eigen::Vector3d(n.x(), n.y(), n.z());
        c.depth = depth;
      }
      c.force += force;
    }
  }
  std::vector<Contact> out;
  out.reserve(pairs.size());
  for (auto& [key, c] : pairs) out.push_back(std::move(c));
  return out;
}

void ContactTracker::update(const std::vector<Contact>& now, double t, double dt) {
  std::map<std::pair<std::string, std::string>, Active> next;
  for (const Contact& c : now) {
    const auto key = std::make_pair(c.a, c.b);
    ContactPairSummary& s = summary_[key];
    if (!active_.count(key)) {
      if (s.count == 0) {
        s.a = c.a;
        s.b = c.b;
        s.first_t = t;
      }
      ++s.count;
      events_.push_back({t, true, c});
    }
    s.last_t = t;
    s.duration_s += dt;
    s.max_force_n = std::max(s.max_force_n, c.force);
    s.max_penetration_m = std::max(s.max_penetration_m, c.depth);
    next[key] = Active{c};
  }
  for (const auto& [key, a] : active_)
    if (!next.count(key)) events_.push_back({t, false, a.last});
  active_ = std::move(next);
}

std::vector<ContactPairSummary> ContactTracker::summaries() const {
  std::vector<ContactPairSummary> out;
  out.reserve(summary_.size());
  for (const auto& [key, s] : summary_) out.push_back(s);
  return out;
}

}  // namespace physics
}  // namespace feedsim
