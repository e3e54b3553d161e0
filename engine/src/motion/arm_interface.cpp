#include "feedsim/arm_interface.hpp"

#include "feedsim/number_text.hpp"

namespace feedsim {

Result<std::vector<motion::Motion>> SimArm::legMotions(const std::string& tool, const std::vector<MoveLeg>& legs) const {
  if (c_.busy()) return Error{"move: the arm is busy with '" + c_.state() + "'"};
  if (legs.empty()) return Error{"move: no leg"};
  const Result<Eigen::Isometry3d> now = c_.toolTipPose(tool);
  if (!now) return now.error();
  const motion::MotionLimits lim = c_.motionLimits();
  std::vector<motion::Motion> motions;
  Eigen::Isometry3d from = now.value();
  for (const MoveLeg& leg : legs) {
    if (!(leg.speed > 0.0)) return Error{"move 'move': speed must be > 0 (got " + shortestNumber(leg.speed) + ")"};
    motions.push_back(motion::makeMotion("move", tool, motion::linePath(from, leg.T_world_tip), leg.speed, lim));
    from = leg.T_world_tip;
  }
  return motions;
}

Status SimArm::moveTo(const std::string& tool, const std::vector<MoveLeg>& legs) {
  auto motions = legMotions(tool, legs);
  if (!motions) return motions.error();
  if (Status s = c_.setTool(tool); !s.ok()) return s;
  return c_.run(std::move(motions).value());
}

Status SimArm::checkMove(const std::string& tool, const std::vector<MoveLeg>& legs) const {
  auto motions = legMotions(tool, legs);
  if (!motions) return motions.error();
  if (auto end = c_.follow(motions.value(), c_.jointPositions()); !end) return end.error();
  return {};
}

Status SimArm::scoop(const ScoopPlan& plan) {
  auto motions = planScoop(c_, plan);
  if (!motions) return motions.error();
  return c_.run(motions.value());
}

Status SimArm::regroup(const std::vector<RegroupPlan>& arcs) {
  auto motions = planRegroups(c_, arcs);
  if (!motions) return motions.error();
  return c_.run(motions.value());
}

}  // namespace feedsim
