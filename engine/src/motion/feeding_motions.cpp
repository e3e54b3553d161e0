#include "feedsim/feeding_motions.hpp"

#include <cmath>
#include <cstdio>

#include "approach_search.hpp"
#include "feedsim/kinematics.hpp"

namespace feedsim {
namespace {

Eigen::Vector3d horizontal(Eigen::Vector3d v, const Eigen::Vector3d& fallback) {
  v.z() = 0.0;
  return v.norm() < 1e-9 ? fallback : Eigen::Vector3d(v.normalized());
}

Eigen::Isometry3d raised(Eigen::Isometry3d T, double height) {
  T.translation().z() += height;
  return T;
}

// Already at the start of a motion: no approach is planned (2 mm, 2 deg).
bool near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const double angle = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  return (a.translation() - b.translation()).norm() < 0.002 && angle < 2.0 * M_PI / 180.0;
}

// The tip of `tool` in the world: where the arm is now (from the physics), or at the joint
// positions q (forward kinematics) when given.
Result<Eigen::Isometry3d> tipAt(const ArmController& arm, const std::string& tool, const Eigen::VectorXd& q) {
  if (q.size() == 0) return arm.toolTipPose(tool);
  const int link = arm.tipLink(tool);
  if (link < 0) return Error{"unknown tool '" + tool + "' (expected spoon or pusher)"};
  if (q.size() != arm.model().nq) return Error{"planning from " + std::to_string(q.size()) + " joint positions (the arm has " +
                                               std::to_string(arm.model().nq) + ")"};
  KinematicsData data;
  forwardKinematics(arm.model(), q, data);
  return arm.rootPose() * data.T_root_link[static_cast<size_t>(link)];
}

}  // namespace

Eigen::Isometry3d scoopFrame(const ScoopPlan& plan) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = horizontal(plan.heading, Eigen::Vector3d::UnitX()), y = Eigen::Vector3d::UnitZ();
  T.linear() << y.cross(z), y, z;
  T.translation() = plan.at;
  return T;
}

// See feeding_motions.hpp: the 40 deg turn keeps the scoop out of the band of headings near the
// radial one in which joint 5 passes pi (where the band lies depends on the plate's place: the
// measurements are in docs/motion.md, section 3.3).
Eigen::Vector3d defaultScoopHeading(const Eigen::Vector3d& at, const Eigen::Vector3d& base, const Eigen::Vector3d& mouth) {
  const Eigen::Vector3d radial = horizontal(at - base, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d from_user = horizontal(at - mouth, Eigen::Vector3d::UnitX());
  const Eigen::AngleAxisd ccw(40.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d a = ccw * radial, b = ccw.inverse() * radial;
  return a.dot(from_user) > b.dot(from_user) ? a : b;
}

Result<std::vector<motion::Motion>> planScoop(const ArmController& arm, const ScoopPlan& plan) {
  if (Status s = motion::validate(plan.scoop, "scoop"); !s.ok()) return s.error();
  if (!plan.at.allFinite()) return Error{"scoop.at must be finite"};
  const motion::MotionLimits lim = arm.motionLimits();
  auto path = std::shared_ptr<const motion::Path>(
      motion::curvePath(motion::scoopCurve(plan.scoop), scoopFrame(plan), Eigen::Matrix3d::Identity()));
  const Eigen::Isometry3d start = path->at(0.0).T, end = path->at(path->length()).T;
  if (arm.busy()) return Error{"scoop: plan it while the arm is idle"};
  const Eigen::Isometry3d from = arm.toolTipPose("spoon").value();
  std::vector<motion::Motion> body;  // the scoop and the lift: every approach must lead into them
  body.push_back(motion::makeMotion("scoop", "spoon", path, plan.scoop.speed, lim));
  body.back().compliant = plan.compliant;
  body.push_back(motion::makeMotion("lift", "spoon", motion::linePath(end, raised(end, plan.scoop.lift)), 0.05, lim));
  std::vector<motion::Motion> straight;
  if (!near(from, start))
    straight.push_back(motion::makeMotion("approach", "spoon", motion::linePath(from, start), plan.approach_speed, lim));
  char where[160];
  const double heading_deg = std::atan2(plan.heading.y(), plan.heading.x()) * 180.0 / M_PI;
  std::snprintf(where, sizeof where, "scoop at (%.3f, %.3f, %.3f) m heading %.0f deg: ", plan.at.x(), plan.at.y(), plan.at.z(),
                heading_deg);
  ApproachRequest request{"spoon", start, std::move(body), {}};
  request.via_height = plan.via_height;
  request.speed = plan.approach_speed;
  request.down_speed = std::min(plan.approach_speed, 0.05);
  return planApproach(arm, request, std::move(straight), plan.approach_only, where, lim);
}

int regroupDirection(const Eigen::Vector3d& plate, const Eigen::Vector3d& mouth, bool left) {
  const Eigen::Vector3d toward_user = horizontal(mouth - plate, -Eigen::Vector3d::UnitX());
  const Eigen::Vector3d users_left = Eigen::Vector3d::UnitZ().cross(-toward_user);
  const Eigen::Vector3d ccw_start_tangent = Eigen::Vector3d::UnitZ().cross(toward_user);
  const int ccw_goes_left = ccw_start_tangent.dot(users_left) > 0.0 ? 1 : -1;
  return left ? ccw_goes_left : -ccw_goes_left;
}

double plateBottomAngle(const Eigen::Vector3d& plate, const Eigen::Vector3d& mouth) {
  const Eigen::Vector3d toward_user = horizontal(mouth - plate, -Eigen::Vector3d::UnitX());
  return std::atan2(toward_user.y(), toward_user.x());
}

Result<std::vector<motion::Motion>> planRegroup(const ArmController& arm, const RegroupPlan& plan, const Eigen::VectorXd& q_from) {
  if (Status s = motion::validate(plan.regroup, "regroup"); !s.ok()) return s.error();
  if (!plan.centre.allFinite() || !std::isfinite(plan.phi0)) return Error{"regroup.centre and phi0 must be finite"};
  if (!(plan.approach_height >= 0.0)) return Error{"regroup.approach_height must be >= 0"};
  if (plan.sweep_to >= 0.0 && !(plan.sweep_to < plan.sweep_from && std::isfinite(plan.sweep_from)))
    return Error{"regroup.sweep_to must be < regroup.sweep_from (m)"};
  if (!std::isfinite(plan.sweep_lead)) return Error{"regroup.sweep_lead must be finite (m)"};
  if (!(std::abs(plan.blade_angle) < M_PI / 3.0)) return Error{"regroup.blade_angle must be in (-60, 60) deg"};
  const motion::MotionLimits lim = arm.motionLimits();
  auto arc = std::shared_ptr<const motion::Path>(
      motion::arcPath(plan.centre, plan.regroup.radius, plan.phi0, plan.regroup.direction, plan.blade_angle));
  const Eigen::Isometry3d start = arc->at(0.0).T, end = arc->at(arc->length()).T;
  const Eigen::Isometry3d above = raised(start, plan.approach_height);
  if (arm.busy()) return Error{"regroup: plan it while the arm is idle"};
  const Result<Eigen::Isometry3d> pusher = tipAt(arm, "pusher", q_from);
  if (!pusher) return pusher.error();
  const Eigen::Isometry3d from = pusher.value();
  auto timed = motion::makeTimedMotion("regroup", "pusher", arc, motion::regroupDuration(plan.regroup), lim);
  if (!timed) return timed.error();
  std::vector<motion::Motion> straight;    // the approach
  std::vector<motion::Motion> rise_first;  // its straight rise off the plate, kept by any other approach
  if (!near(from, start)) {
    // From low over the plate (the spoon at a scoop target, say), first straight up, so that the
    // turn to the pusher's pose does not swing the spoon through the wall or the rim.
    const double low = start.translation().z() + plan.approach_height;
    const Result<Eigen::Isometry3d> spoon = tipAt(arm, "spoon", q_from);
    const double spoon_z = spoon ? spoon.value().translation().z() : low;
    const double rise = low - std::min(from.translation().z(), spoon_z);
    Eigen::Isometry3d lifted = from;
    if (rise > 0.002) {
      lifted = raised(from, rise);
      straight.push_back(motion::makeMotion("approach", "pusher", motion::linePath(from, lifted), 0.05, lim));
      rise_first.push_back(straight.back());
    }
    straight.push_back(motion::makeMotion("approach", "pusher", motion::linePath(lifted, above), plan.approach_speed, lim));
    straight.push_back(motion::makeMotion("approach", "pusher", motion::linePath(above, start), 0.05, lim));
  }
  std::vector<motion::Motion> body;  // the arc, its lift and the sweep: every approach must lead into them
  body.push_back(timed.value());
  body.back().compliant = plan.compliant;
  body.push_back(motion::makeMotion("lift", "pusher", motion::linePath(end, raised(end, plan.approach_height)), 0.05, lim));
  if (plan.sweep_to >= 0.0) {
    // On the arc the blade normal (tip x) lies along the motion; at the sweep's angle, a quarter
    // turn further about world z (the tip's z is down) lays it along the radius: the blade faces
    // the centre.
    const int dir = plan.regroup.direction;
    const double lead = plan.sweep_lead / plan.regroup.radius;  // rad past the arc's end
    const double phi = plan.phi0 + dir * (M_PI + lead);
    const Eigen::Vector3d radial(std::cos(phi), std::sin(phi), 0.0);
    Eigen::Isometry3d from_pose = end, to_pose = end;
    from_pose.linear() = Eigen::AngleAxisd(dir * (M_PI / 2.0 + lead - plan.blade_angle), Eigen::Vector3d::UnitZ()) * end.linear();
    to_pose.linear() = from_pose.linear();
    from_pose.translation() = plan.centre + plan.sweep_from * radial;
    to_pose.translation() = plan.centre + plan.sweep_to * radial;
    body.push_back(motion::makeMotion("over", "pusher", motion::linePath(raised(end, plan.approach_height),
                                                                         raised(from_pose, plan.approach_height)),
                                      plan.approach_speed, lim));
    body.push_back(motion::makeMotion("down", "pusher", motion::linePath(raised(from_pose, plan.approach_height), from_pose),
                                      0.05, lim));
    body.push_back(motion::makeMotion("sweep", "pusher", motion::linePath(from_pose, to_pose), plan.regroup.speed, lim));
    body.back().compliant = plan.compliant;
    body.push_back(motion::makeMotion("lift", "pusher", motion::linePath(to_pose, raised(to_pose, plan.approach_height)), 0.05, lim));
  }
  char where[160];
  std::snprintf(where, sizeof where, "regroup about (%.3f, %.3f, %.3f) m, radius %.3f m: ", plan.centre.x(), plan.centre.y(),
                plan.centre.z(), plan.regroup.radius);
  ApproachRequest request{"pusher", start, std::move(body), std::move(rise_first)};
  request.via_height = plan.approach_height;
  request.speed = plan.approach_speed;
  request.down_speed = std::min(plan.approach_speed, 0.05);
  request.q_from = q_from;
  return planApproach(arm, request, std::move(straight), plan.approach_only, where, lim);
}

Result<std::vector<motion::Motion>> planRegroups(const ArmController& arm, const std::vector<RegroupPlan>& arcs) {
  if (arcs.empty()) return Error{"regroup: no arc"};
  std::vector<motion::Motion> all;
  Eigen::VectorXd q;  // where the next arc starts: empty for the first (the arm now)
  for (size_t k = 0; k < arcs.size(); ++k) {
    const std::string which = arcs.size() > 1 ? "arc " + std::to_string(k + 1) + " of " + std::to_string(arcs.size()) + ": " : "";
    auto motions = planRegroup(arm, arcs[k], q);
    if (!motions) return Error{which + motions.error().message};
    if (k + 1 < arcs.size()) {
      auto end = arm.follow(motions.value(), q.size() > 0 ? q : arm.jointPositions());
      if (!end) return Error{which + end.error().message};
      q = end.value();
    }
    all.insert(all.end(), motions.value().begin(), motions.value().end());
  }
  return all;
}

}  // namespace feedsim
