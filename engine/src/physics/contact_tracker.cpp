#include "physics/contact_tracker.hpp"

#include <algorithm>
#include <tuple>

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
  // Keyed by the names' addresses (stable for the scan): no string is built per point.
  std::map<std::pair<const std::string*, const std::string*>, Contact> pairs;
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    const int g0 = m->getBody0()->getUserIndex2(), g1 = m->getBody1()->getUserIndex2();
    if (g0 > 0 && g0 == g1) continue;  // within one contact group
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      if (p.getDistance() >= kTouching) continue;
      const std::string* a = &name(m->getBody0(), p.m_index0);
      const std::string* b = &name(m->getBody1(), p.m_index1);
      btVector3 on_a = p.getPositionWorldOnA(), n = p.m_normalWorldOnB;  // n points from b to a
      if (*b < *a) {
        std::swap(a, b);
        on_a = p.getPositionWorldOnB();
        n = -n;
      }
      const double depth = -p.getDistance(), force = dt > 0.0 ? p.getAppliedImpulse() / dt : 0.0;
      auto [it, fresh] = pairs.try_emplace({a, b});
      Contact& c = it->second;
      if (fresh || depth > c.depth) {
        c.point = Eigen::Vector3d(on_a.x(), on_a.y(), on_a.z());
        c.normal = Eigen::Vector3d(n.x(), n.y(), n.z());
        c.depth = depth;
      }
      c.force += force;
    }
  }
  std::vector<Contact> out;
  out.reserve(pairs.size());
  for (auto& [key, c] : pairs) {
    c.a = *key.first;
    c.b = *key.second;
    out.push_back(std::move(c));
  }
  std::sort(out.begin(), out.end(), [](const Contact& x, const Contact& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  // Two bodies of one name (two spheres both named "ball" outside any group, say) give the same
  // pair under two keys: merge them.
  std::vector<Contact> merged;
  for (Contact& c : out) {
    if (!merged.empty() && merged.back().a == c.a && merged.back().b == c.b) {
      Contact& m = merged.back();
      if (c.depth > m.depth) {
        m.point = c.point;
        m.normal = c.normal;
        m.depth = c.depth;
      }
      m.force += c.force;
    } else {
      merged.push_back(std::move(c));
    }
  }
  return merged;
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
