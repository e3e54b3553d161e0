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

std::vector<Contact> scanContacts(const std::vector<btPersistentManifold*>& manifolds, const ContactNamer& name, double dt) {
  // Keyed by the names' addresses (stable for the scan): no string is built per point.
  std::map<std::pair<const std::string*, const std::string*>, Contact> pairs;
  for (const btPersistentManifold* m : manifolds) {
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      const double impulse = p.getAppliedImpulse();
      if (p.getDistance() >= kTouching && !(impulse > 0.0)) continue;
      const std::string* a = &name(m->getBody0(), p.m_index0);
      const std::string* b = &name(m->getBody1(), p.m_index1);
      btVector3 on_a = p.getPositionWorldOnA(), n = p.m_normalWorldOnB;  // n points from b to a
      if (*b < *a) {
        std::swap(a, b);
        on_a = p.getPositionWorldOnB();
        n = -n;
      }
      const double depth = -p.getDistance();
      auto [it, fresh] = pairs.try_emplace({a, b});
      Contact& c = it->second;
      if (fresh || depth > c.depth) {
        c.point = Eigen::Vector3d(on_a.x(), on_a.y(), on_a.z());
        c.normal = Eigen::Vector3d(n.x(), n.y(), n.z());
        c.depth = depth;
      }
      c.impulse += impulse;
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
      m.impulse += c.impulse;
    } else {
      merged.push_back(std::move(c));
    }
  }
  for (Contact& c : merged) c.force = dt > 0.0 ? c.impulse / dt : 0.0;
  return merged;
}

std::vector<Contact> ContactTracker::update(std::vector<Contact> scanned, double t, double dt) {
  // The sensor's window: the steps ending within the last period (a step longer than the period
  // is its own window). Half a step of slack absorbs the rounding of the summed step times.
  const double period = std::max(period_, dt);
  for (const Contact& c : scanned) {
    Window& w = windows_[{c.a, c.b}];
    w.steps.emplace_back(t, c.impulse);
  }
  for (auto it = windows_.begin(); it != windows_.end();) {
    Window& w = it->second;
    while (!w.steps.empty() && t - w.steps.front().first > period - 0.5 * dt) {
      w.steps.pop_front();
    }
    if (w.steps.empty()) it = windows_.erase(it);
    else ++it;
  }
  std::vector<Contact> now;
  now.reserve(scanned.size());
  std::map<Key, Contact> next;
  for (Contact& c : scanned) {
    if (!touching(c)) continue;
    const Key key{c.a, c.b};
    const Window& w = windows_.at(key);
    double sum = 0.0;  // summed afresh each step: a running sum would drift by rounding
    for (const auto& step : w.steps) sum += step.second;
    c.force = sum / period;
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
    s.max_impulse_ns = std::max(s.max_impulse_ns, c.impulse);
    s.max_penetration_m = std::max(s.max_penetration_m, c.depth);
    auto [peak, fresh] = peaks_.try_emplace(key, c);
    if (!fresh) {
      const double largest_impulse = std::max(peak->second.impulse, c.impulse);
      if (c.force > peak->second.force) peak->second = c;
      peak->second.impulse = largest_impulse;
    }
    next.emplace(key, c);
    now.push_back(std::move(c));
  }
  for (const auto& [key, last] : active_)
    if (!next.count(key)) events_.push_back({t, false, last});
  active_ = std::move(next);
  return now;
}

std::vector<Contact> ContactTracker::takePeaks() {
  std::vector<Contact> out;
  out.reserve(peaks_.size());
  for (auto& [key, c] : peaks_) out.push_back(std::move(c));
  peaks_.clear();
  return out;
}

std::vector<ContactPairSummary> ContactTracker::summaries() const {
  std::vector<ContactPairSummary> out;
  out.reserve(summary_.size());
  for (const auto& [key, s] : summary_) out.push_back(s);
  return out;
}

}  // namespace physics
}  // namespace feedsim
