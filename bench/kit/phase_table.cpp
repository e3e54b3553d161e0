#include "kit/phase_table.hpp"

#include <algorithm>

namespace feedsim::bench {

int PhaseTable::index(const std::string& name) {
  for (size_t i = 0; i < phases_.size(); ++i)
    if (phases_[i].name == name) return static_cast<int>(i);
  phases_.push_back({name});
  return static_cast<int>(phases_.size()) - 1;
}

void PhaseTable::add(int phase, long long steps, double wall_s, double cpu_s) {
  PhaseTime& p = phases_[static_cast<size_t>(phase)];
  p.steps += steps;
  p.wall_s += wall_s;
  p.cpu_s += cpu_s;
}

PhaseTime PhaseTable::get(const std::string& name) const {
  for (const PhaseTime& p : phases_)
    if (p.name == name) return p;
  return {name};
}

PhaseTime PhaseTable::total(const std::string& name) const {
  PhaseTime t{name};
  for (const PhaseTime& p : phases_) {
    t.steps += p.steps;
    t.wall_s += p.wall_s;
    t.cpu_s += p.cpu_s;
  }
  return t;
}

void PhaseTable::keepFaster(const PhaseTable& other) {
  for (PhaseTime& p : phases_) {
    const PhaseTime o = other.get(p.name);
    if (o.steps != p.steps) continue;
    p.wall_s = std::min(p.wall_s, o.wall_s);
    p.cpu_s = std::min(p.cpu_s, o.cpu_s);
  }
}

}  // namespace feedsim::bench
