#include "feedsim/safety_monitor.hpp"

namespace feedsim {

SafetyMonitor::SafetyMonitor(const SafetyDef& def, std::set<std::string> arm_links)
    : def_(def), arm_links_(std::move(arm_links)) {}

std::string SafetyMonitor::brokenRule(const Contact& c) const {
  if (!def_.enabled) return "";
  const bool a_head = nameMatches("head", c.a), b_head = nameMatches("head", c.b);
  if (a_head == b_head) return "";
  const std::string& head = a_head ? c.a : c.b;
  const std::string& other = a_head ? c.b : c.a;
  if (arm_links_.count(other)) return "arm touches the head";
  if (other == "spoon" || other == "pusher") {
    if (head == "head/mouth") return c.force > def_.mouth_force_n ? "utensil presses the mouth" : "";
    return c.force > def_.head_force_n ? "utensil presses the head" : "";
  }
  return "";
}

bool SafetyMonitor::breaksAnew(const Contact& c) const {
  return !brokenRule(c).empty() && !violating_.count({c.a, c.b});
}

std::vector<SafetyViolation> SafetyMonitor::judge(const std::vector<Contact>& peaks) {
  std::vector<SafetyViolation> fresh;
  std::set<std::pair<std::string, std::string>> now;
  for (const Contact& c : peaks) {
    std::string rule = brokenRule(c);
    if (rule.empty()) continue;
    const auto key = std::make_pair(c.a, c.b);
    now.insert(key);
    if (!violating_.count(key)) fresh.push_back({c, std::move(rule)});
  }
  violating_ = std::move(now);
  return fresh;
}

}  // namespace feedsim
