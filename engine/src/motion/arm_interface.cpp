#include "feedsim/arm_interface.hpp"

namespace feedsim {

Status SimArm::moveTo(const std::string& tool, const Eigen::Isometry3d& T_world_tip, double speed) {
  if (c_.busy()) return Error{"move: the arm is busy with '" + c_.state() + "'"};
  if (Status s = c_.setTool(tool); !s.ok()) return s;
  auto m = c_.planMove("move", T_world_tip, speed);
  if (!m) return m.error();
  return c_.run({m.value()});
}

Status SimArm::scoop(const ScoopPlan& plan) {
  auto motions = planScoop(c_, plan);
  if (!motions) return motions.error();
  return c_.run(motions.value());
}

Status SimArm::regroup(const RegroupPlan& plan) {
  auto motions = planRegroup(c_, plan);
  if (!motions) return motions.error();
  return c_.run(motions.value());
}

}  // namespace feedsim
