// The safety monitor (SceneDef::safety): judges the contacts of every physics step, by their
// sensor-style forces (contacts.hpp), against the rules that protect the user's head. It only
// judges; the session stops the arm (docs/report.md).
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "feedsim/contacts.hpp"
#include "feedsim/scene.hpp"

namespace feedsim {

// A contact that breaks a rule, and the rule: "arm touches the head", "utensil presses the head",
// "utensil presses the mouth".
struct SafetyViolation {
  Contact contact;
  std::string rule;
};

class SafetyMonitor {
 public:
  // `arm_links`: the robot's link names that are not utensils (any touch of the head is a
  // violation); utensils are the links "spoon" and "pusher" (a violation above the force limits).
  SafetyMonitor(const SafetyDef& def, std::set<std::string> arm_links);

  // The rule `c` breaks, or "" (also when the monitor is disabled).
  std::string brokenRule(const Contact& c) const;
  // True when `c` breaks a rule and its pair did not in the last judged tick: what brakes the
  // arm within the physics step it happens in (ArmController::setStepWatch), before judge().
  bool breaksAnew(const Contact& c) const;
  // After a control tick, with its peaks (PhysicsWorld::takeContactPeaks: every pair that touched
  // in any of the tick's physics steps, at its largest force): the pairs that break a rule now and
  // did not in the tick before (one stop per pressing, not one per tick), in pair order.
  std::vector<SafetyViolation> judge(const std::vector<Contact>& peaks);

 private:
  SafetyDef def_;
  std::set<std::string> arm_links_;
  std::set<std::pair<std::string, std::string>> violating_;  // pairs breaking a rule in the last tick
};

}  // namespace feedsim
