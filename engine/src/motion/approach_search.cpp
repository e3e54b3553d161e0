// Approaches through another configuration of the arm (approach_search.hpp).
#include "approach_search.hpp"

#include <algorithm>
#include <cmath>

#include "feedsim/joint_path.hpp"
#include "feedsim/kinematics.hpp"

namespace feedsim {
namespace {

// The joint positions a request's plan starts from.
Eigen::VectorXd startOf(const ArmController& arm, const ApproachRequest& r) {
  return r.q_from.size() > 0 ? r.q_from : arm.jointPositions();
}

// configurations()' IK starts for a 6-joint arm: base turns x first wrist joint turns x second
// wrist joint as is or mirrored x last joint as is or turned half round.
constexpr int kBaseTurns = 8, kWristTurns = 4;
constexpr int kSeeds = kBaseTurns * kWristTurns * 2 * 2;

// The configurations that put the tip at T_root_target: IK from q_now with the joints turned by
// a fixed set of offsets (the base in 45 deg steps, the first wrist joint in 90 deg steps, the
// second wrist joint mirrored, the last by 180 deg), distinct ones only (all joints within 0.05
// rad after whole turns of the continuous ones are the same configuration).
std::vector<Eigen::VectorXd> configurations(const RobotModel& model, int link, const Eigen::Isometry3d& T_root_target,
                                            const Eigen::VectorXd& q_now) {
  std::vector<Eigen::VectorXd> out;
  IkOptions opt;
  opt.position_tolerance = 1e-5;
  opt.orientation_tolerance = 1e-4;
  const int n = model.nq;
  if (n < 6) {
    if (auto q = solveIk(model, link, T_root_target, q_now, opt)) out.push_back(q.value());
    return out;
  }
  for (int a = 0; a < kBaseTurns; ++a)
    for (int b = 0; b < kWristTurns; ++b)
      for (int m = 0; m < 2; ++m)
        for (int c = 0; c < 2; ++c) {
          Eigen::VectorXd seed = q_now;
          seed[0] += a * 2.0 * M_PI / kBaseTurns;
          seed[3] += b * 2.0 * M_PI / kWristTurns;
          if (m == 1) seed[4] = 2.0 * M_PI - seed[4];
          seed[n - 1] += c * M_PI;
          auto q = solveIk(model, link, T_root_target, seed, opt);
          if (!q) continue;
          const Eigen::VectorXd s = motion::nearestEquivalent(model, q_now, q.value());
          const bool known = std::any_of(out.begin(), out.end(), [&](const Eigen::VectorXd& o) {
            return (o - s).cwiseAbs().maxCoeff() < 0.05;
          });
          if (!known) out.push_back(s);
        }
  return out;
}

// Rest to rest along a joint path within the limits of the tip and of every joint's velocity.
motion::Motion jointMotion(const ArmController& arm, int link, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                           double speed, const motion::MotionLimits& lim) {
  const RobotModel& model = arm.model();
  motion::Motion m = motion::makeMotion("approach", "", motion::jointPath(model, link, arm.rootPose(), q0, q1), speed, lim);
  const double rate = motion::jointPathRateLimit(model, q0, q1, motion::kMotionLimitShare);
  if (rate < m.profile.vmax) {
    const double U = m.profile.U, reach = std::sqrt(U * m.profile.amax);
    const double scale = std::min(rate, reach) / std::min(m.profile.vmax, reach);
    m.profile.vmax = rate;
    m.peak_linear_speed *= scale;
    m.peak_angular_speed *= scale;
  }
  return m;
}

// The ways from q0 to q1 in joint space, tried in this order: all joints together; the wrist
// (the joints from the fourth on) first, then the arm; the arm first, then the wrist. Each is a
// list of configurations, the straight joint paths between them the approach's parts.
std::vector<std::vector<Eigen::VectorXd>> stagings(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  std::vector<std::vector<Eigen::VectorXd>> out{{q0, q1}};
  if (q0.size() < 6) return out;
  Eigen::VectorXd wrist_first = q0, arm_first = q1;
  wrist_first.tail(q0.size() - 3) = q1.tail(q0.size() - 3);
  arm_first.tail(q0.size() - 3) = q0.tail(q0.size() - 3);
  out.push_back({q0, wrist_first, q1});
  out.push_back({q0, arm_first, q1});
  return out;
}

// Along the joint paths between `waypoints`, each tool tip stays no lower than 1 cm below where
// it is at both ends (q_from and q_to): the approach comes down only on its straight way down.
Status staysHigh(const ArmController& arm, const std::vector<Eigen::VectorXd>& waypoints, const Eigen::VectorXd& q_from,
                 const Eigen::VectorXd& q_to) {
  const RobotModel& model = arm.model();
  KinematicsData data;
  auto height = [&](const Eigen::VectorXd& q, int link) {
    forwardKinematics(model, q, data);
    return (arm.rootPose() * data.T_root_link[static_cast<size_t>(link)]).translation().z();
  };
  for (const char* tool : {"spoon", "pusher"}) {
    const int link = arm.tipLink(tool);
    if (link < 0) continue;
    const double lowest = std::min(height(q_from, link), height(q_to, link)) - 0.01;
    for (size_t k = 1; k < waypoints.size(); ++k)
      for (int i = 0; i <= 50; ++i) {
        const double z = height(waypoints[k - 1] + (waypoints[k] - waypoints[k - 1]) * (i / 50.0), link);
        if (z < lowest)
          return Error{std::string("the way there would take the ") + tool + " tip " + std::to_string(static_cast<int>(std::round((lowest + 0.01 - z) * 1000))) +
                       " mm lower than it is at either end"};
      }
  }
  return {};
}

}  // namespace

Result<std::vector<motion::Motion>> approachInAnotherConfiguration(const ArmController& arm, const ApproachRequest& r,
                                                                   const motion::MotionLimits& lim) {
  const int link = arm.tipLink(r.tool);
  if (link < 0) return Error{"approach: unknown tool '" + r.tool + "'"};
  if (!(r.via_height >= 0.0) || !(r.speed > 0.0) || !(r.down_speed > 0.0))
    return Error{"approach: via_height must be >= 0 and the speeds > 0"};
  auto after_before = arm.follow(r.before, startOf(arm, r));
  if (!after_before) return after_before.error();
  const Eigen::VectorXd q_now = after_before.value();  // where the joint-space part starts
  Eigen::Isometry3d above = r.start;
  above.translation().z() += r.via_height;

  std::vector<Eigen::VectorXd> found = configurations(arm.model(), link, arm.rootPose().inverse() * r.start, q_now);
  if (found.empty())
    return Error{"IK from " + std::to_string(arm.model().nq < 6 ? 1 : kSeeds) + " starts found no configuration of the arm that puts the " + r.tool +
                 " at the start pose"};
  auto turns = [&](const Eigen::VectorXd& q) { return (q - q_now).cwiseAbs().sum(); };
  std::stable_sort(found.begin(), found.end(), [&](const auto& a, const auto& b) { return turns(a) < turns(b); });

  size_t can_follow = 0;
  std::string first_then, first_way;
  for (const Eigen::VectorXd& q_start : found) {
    if (auto end = arm.follow(r.then, q_start); !end) {
      if (first_then.empty()) first_then = end.error().message;
      continue;
    }
    ++can_follow;
    // The via pose in the same configuration: up from the start, as the way down will come.
    motion::Motion up = motion::makeMotion("approach", r.tool, motion::linePath(r.start, above), r.down_speed, lim);
    auto q_above = arm.follow({up}, q_start);
    if (!q_above) {
      if (first_way.empty()) first_way = q_above.error().message;
      continue;
    }
    const Eigen::VectorXd q_via = motion::nearestEquivalent(arm.model(), q_now, q_above.value());
    for (const std::vector<Eigen::VectorXd>& waypoints : stagings(q_now, q_via)) {
      if (Status s = staysHigh(arm, waypoints, q_now, q_via); !s.ok()) {
        if (first_way.empty()) first_way = s.error().message;
        continue;
      }
      std::vector<motion::Motion> plan = r.before;
      for (size_t k = 1; k < waypoints.size(); ++k) {
        plan.push_back(jointMotion(arm, link, waypoints[k - 1], waypoints[k], r.speed, lim));
        plan.back().tool = r.tool;
      }
      plan.push_back(motion::makeMotion("approach", r.tool, motion::linePath(above, r.start), r.down_speed, lim));
      std::vector<motion::Motion> whole = plan;
      whole.insert(whole.end(), r.then.begin(), r.then.end());
      if (auto end = arm.follow(whole, startOf(arm, r)); !end) {
        if (first_way.empty()) first_way = end.error().message;
        continue;
      }
      return plan;
    }
  }
  if (can_follow == 0)
    return Error{"none of the arm's " + std::to_string(found.size()) + " configurations at the start pose can follow it (the nearest: " +
                 first_then + ")"};
  return Error{"the arm cannot get to any of the " + std::to_string(can_follow) +
               " configurations that can follow it (the nearest: " + first_way + ")"};
}

Result<std::vector<motion::Motion>> planApproach(const ArmController& arm, const ApproachRequest& r,
                                                 std::vector<motion::Motion> straight, bool approach_only, const std::string& what,
                                                 const motion::MotionLimits& lim) {
  auto finish = [&](std::vector<motion::Motion> approach) {
    if (!approach_only) approach.insert(approach.end(), r.then.begin(), r.then.end());
    return approach;
  };
  std::vector<motion::Motion> whole = straight;
  whole.insert(whole.end(), r.then.begin(), r.then.end());
  auto followed = arm.follow(whole, startOf(arm, r));
  if (followed) return finish(std::move(straight));
  if (straight.empty()) return Error{what + followed.error().message};
  auto other = approachInAnotherConfiguration(arm, r, lim);
  if (!other) return Error{what + followed.error().message + "; and through another configuration: " + other.error().message};
  return finish(std::move(other.value()));
}

}  // namespace feedsim
