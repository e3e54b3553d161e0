// ArmController (feedsim/controller.hpp): closed-loop Cartesian velocity control by damped least
// squares, with the real arm's limits, pausing by time scaling, and reach checks before moving.
#include "feedsim/controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "motion/contact_push.hpp"

namespace feedsim {
namespace {

// Within a tick the push into a contact stops at this share of limits.contact_force_n (the
// sensor's mean over its period lags the steps; docs/motion.md §5.3).
constexpr double kForceYieldShare = 0.5;
// A running motion's reference slows from this share of max_tracking_error behind the tip and
// waits at the second, while the arm's own limits hold the tip back (ArmController::tick).
constexpr double kLagSlow = 0.3;
constexpr double kLagWait = 0.8;
// A path is refused where a joint would come within this share of joint_limit_margin of its limit
// moving towards it (the command there is slowed to that share; checkPath).
constexpr double kLimitRoomShare = 0.1;
// A running motion whose reference advances at under kStallRate of its speed for kStallS, not
// paused, stops (ArmController::tick).
constexpr double kStallRate = 0.02;
constexpr double kStallS = 1.0;

// How far a limited joint at q (rad) moving at the sign of dq has to go to its position limit.
double limitRoom(const Joint& j, double q, double dq) { return dq > 0.0 ? j.upper - q : q - j.lower; }

std::string num(double v, const char* fmt = "%.4g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_ref, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R_ref * R.transpose());
  return aa.axis() * aa.angle();
}

// Scales v so that |v| <= limit.
Eigen::Vector3d clampNorm(const Eigen::Vector3d& v, double limit) {
  const double n = v.norm();
  return n > limit && n > 0.0 ? Eigen::Vector3d(v * (limit / n)) : v;
}

const char* tipLinkOf(const std::string& tool) {
  if (tool == "spoon") return "spoon_tip";
  if (tool == "pusher") return "pusher_tip";
  return nullptr;
}

}  // namespace

Status validate(const ControllerDef& d, const std::string& p) {
  if (Status s = checkRange(p + ".physics_dt", d.physics_dt, 0.0, 0.01, true); !s.ok()) return s;
  if (Status s = checkRange(p + ".control_dt", d.control_dt, d.physics_dt, 0.1); !s.ok()) return s;
  const double ratio = d.control_dt / d.physics_dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-9)
    return Error{p + ".control_dt must be a multiple of " + p + ".physics_dt (got " + num(d.control_dt) + " and " +
                 num(d.physics_dt) + ")"};
  if (Status s = checkRange(p + ".damping", d.damping, 0.0, 1.0); !s.ok()) return s;
  if (Status s = checkRange(p + ".position_gain", d.position_gain, 0.0, 100.0); !s.ok()) return s;
  if (Status s = checkRange(p + ".orientation_gain", d.orientation_gain, 0.0, 100.0); !s.ok()) return s;
  if (Status s = checkRange(p + ".max_tracking_error", d.max_tracking_error, 0.0, 1.0, true); !s.ok()) return s;
  return validate(d.limits, p + ".limits");
}

ArmController::ArmController(PhysicsWorld& world, RobotId robot, const RobotModel& model, const Eigen::Isometry3d& T_world_root,
                             const ControllerDef& def)
    : world_(world), robot_(robot), model_(model), T_world_root_(T_world_root), def_(def) {
  def_error_ = validate(def_);
  if (!def_error_.ok()) def_ = ControllerDef{};  // run() refuses; holding still stays safe
  setTool("spoon");
  hold_pose_ = tipPose();
  last_tip_ = hold_pose_.translation();
  for (const char* name : {"spoon_tip", "pusher_tip", "spoon", "pusher", "tool_holder"}) {
    const int l = model_.linkIndex(name);
    if (l < 0) continue;
    tool_points_.push_back({l, Eigen::Vector3d::Zero(), name, true});
    if (std::string(name) != "pusher") continue;
    const std::vector<Geometry>& boxes = model_.links[static_cast<size_t>(l)].collisions;
    for (std::size_t g = 0; g < boxes.size(); ++g) {
      if (boxes[g].type != ShapeType::Box) continue;
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d corner(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
        tool_points_.push_back({l, boxes[g].T_link_geom * corner.cwiseProduct(boxes[g].size),
                                std::string(name) + " (a corner of its collision box " + std::to_string(g + 1) + ")", false});
      }
    }
  }
  if (tip_link_ >= 0) {
    // The wrist sensor: the links held rigidly below the last moving joint on the way to the
    // spoon (on the JACO2: the end effector frame, the tool holder, both utensils and their tips),
    // in the frame of the first of them.
    int frame = tip_link_;
    for (int l = tip_link_; l > 0;) {
      const Joint& j = model_.joints[static_cast<size_t>(model_.links[static_cast<size_t>(l)].parent_joint)];
      if (j.type != JointType::Fixed) break;
      frame = l;
      l = j.parent_link;
    }
    std::vector<int> sensed{frame};
    for (size_t i = 0; i < sensed.size(); ++i)
      for (int j : model_.links[static_cast<size_t>(sensed[i])].child_joints)
        sensed.push_back(model_.joints[static_cast<size_t>(j)].child_link);
    world_.addWrenchSensor(robot_, frame, sensed);
    sensor_frame_ = frame;
  }
}

Status ArmController::setTool(const std::string& tool) {
  const char* link = tipLinkOf(tool);
  if (!link) return Error{"unknown tool '" + tool + "' (expected spoon or pusher)"};
  const int l = model_.linkIndex(link);
  if (l < 0) return Error{"the model '" + model_.name + "' has no " + link + " frame for the " + tool};
  tool_ = tool;
  tip_link_ = l;
  return {};
}

const std::string& ArmController::state() const { return queue_.empty() ? hold_ : queue_.front().state; }

Eigen::Isometry3d ArmController::tipPose() const { return world_.linkPose(robot_, tip_link_); }

Result<Eigen::Isometry3d> ArmController::toolTipPose(const std::string& tool) const {
  const char* link = tipLinkOf(tool);
  const int l = link ? model_.linkIndex(link) : -1;
  if (l < 0) return Error{"unknown tool '" + tool + "' (expected spoon or pusher)"};
  return world_.linkPose(robot_, l);
}

TraceRow ArmController::traceRow() const {
  return TraceRow{t_, state(), world_.jointPositions(robot_), tipPose(), tool_, world_.sensedWrench(robot_)};
}

double ArmController::smallestSingularValue() const {
  forwardKinematics(model_, world_.jointPositions(robot_), kin_);
  return Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian(model_, kin_, tip_link_)).singularValues().minCoeff();
}

Eigen::Isometry3d ArmController::plannedEndPose() const {
  if (queue_.empty()) return tipPose();
  Eigen::Isometry3d T;
  Eigen::Vector3d v, w;
  queue_.back().reference(queue_.back().duration(), T, v, w);
  return T;
}

Result<motion::Motion> ArmController::planMove(const std::string& state, const Eigen::Isometry3d& goal, double speed) const {
  if (!(speed > 0.0)) return Error{"move '" + state + "': speed must be > 0 (got " + num(speed) + ")"};
  const std::string tool = queue_.empty() ? tool_ : queue_.back().tool;
  return motion::makeMotion(state, tool, motion::linePath(plannedEndPose(), goal), speed, motionLimits());
}

motion::MotionLimits ArmController::motionLimits() const {
  const ControlLimits& l = def_.limits;
  return {l.linear_speed, l.angular_speed, l.linear_accel, l.angular_accel};
}

Status ArmController::checkPath(const motion::Motion& m, Eigen::VectorXd& q) const {
  const int link = tipLink(m.tool);
  if (link < 0) return Error{"motion '" + m.state + "': unknown tool '" + m.tool + "'"};
  const double U = m.path->length();
  // Keep-out regions: at every IK sample, each tool point's scaled radius in each region (< 1
  // inside) and gap to its surface; after the loop, the path is refused where a point goes deeper
  // than at both of its ends (or, already outside at both, comes in at all), as a swing into the
  // face would, or nearer to the surface.
  struct KeptOut {
    const ToolPoint* point;
    std::size_t region;
    std::vector<double> depth;  // at the start, then at every sample
    std::vector<double> gap;    // the same, KeepOut::gap (m)
  };
  std::vector<KeptOut> kept;
  const auto record_depths = [&] {
    for (KeptOut& k : kept) {
      const Eigen::Vector3d p = T_world_root_ * (kin_.T_root_link[static_cast<size_t>(k.point->link)] * k.point->p_link);
      k.depth.push_back(keep_out_[k.region].depth(p));
      k.gap.push_back(keep_out_[k.region].gap(p));
    }
  };
  if (!keep_out_.empty()) {
    for (const ToolPoint& t : tool_points_)
      for (std::size_t r = 0; r < keep_out_.size(); ++r) kept.push_back({&t, r, {}, {}});
    forwardKinematics(model_, q, kin_);
    record_depths();
  }
  // Follow the path with IK every few millimetres (or degrees), from where the arm will be.
  double span = 0.0;
  for (int k = 0; k < 8; ++k) {
    const motion::PathPoint a = m.path->at(U * k / 8.0), b = m.path->at(U * (k + 1) / 8.0);
    span += (b.T.translation() - a.T.translation()).norm() + 0.05 * Eigen::AngleAxisd(a.T.linear().transpose() * b.T.linear()).angle();
  }
  const int n = std::max(4, static_cast<int>(std::ceil(span / 0.004)));
  const std::vector<int> actuated = model_.actuatedJoints();
  IkOptions opt;
  opt.position_tolerance = 1e-4;
  opt.orientation_tolerance = 1e-3;
  opt.max_iterations = 1000;
  for (int k = 1; k <= n; ++k) {
    const double frac = static_cast<double>(k) / n;
    const Eigen::Isometry3d T = T_world_root_.inverse() * m.path->at(U * frac).T;
    auto sol = solveIk(model_, link, T, q, opt);
    if (!sol) {
      const Eigen::Vector3d p = m.path->at(U * frac).T.translation();
      std::string at_limit;
      for (int j = 0; j < model_.nq; ++j) {
        const Joint& jt = model_.joints[static_cast<size_t>(actuated[static_cast<size_t>(j)])];
        if (jt.limited && (q[j] - jt.lower < 0.02 || jt.upper - q[j] < 0.02)) at_limit += (at_limit.empty() ? "" : ", ") + jt.name;
      }
      forwardKinematics(model_, q, kin_);
      const double s_last = Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian(model_, kin_, link)).singularValues().minCoeff();
      const std::string near = s_last < def_.limits.singular_slow
                                   ? " (close to a singularity: smallest singular value " + num(s_last) + ")"
                                   : "";
      return Error{"motion '" + m.state + "' refused: out of reach at " + num(100.0 * frac, "%.0f") + " % of its path, at (" +
                   num(p.x(), "%.3f") + ", " + num(p.y(), "%.3f") + ", " + num(p.z(), "%.3f") + ") m: " + sol.error().message +
                   (at_limit.empty() ? "" : " (at its position limit: " + at_limit + ")") + near};
    }
    // Continuity: a step of more than a few degrees on a joint means the path crosses a fold.
    if ((sol.value() - q).cwiseAbs().maxCoeff() > 0.35)
      return Error{"motion '" + m.state + "' refused: at " + num(100.0 * frac, "%.0f") +
                   " % of its path the arm would have to flip its configuration (joint jump of " +
                   num((sol.value() - q).cwiseAbs().maxCoeff(), "%.2f") + " rad)"};
    // Inside joint_limit_margin the controller slows a command towards the limit in proportion to
    // the room left: a path that needs a joint all but at its limit would stop there.
    for (int j = 0; j < model_.nq; ++j) {
      const Joint& jt = model_.joints[static_cast<size_t>(actuated[static_cast<size_t>(j)])];
      const double dq = sol.value()[j] - q[j];
      if (!jt.limited || dq == 0.0) continue;
      const double room = limitRoom(jt, sol.value()[j], dq);
      if (room < kLimitRoomShare * def_.limits.joint_limit_margin)
        return Error{"motion '" + m.state + "' refused: at " + num(100.0 * frac, "%.0f") + " % of its path " + jt.name +
                     " would be at its position limit (" + num(room, "%.3f") + " rad from it), where the arm stops"};
    }
    q = sol.value();
    forwardKinematics(model_, q, kin_);
    record_depths();
    const double smin = Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian(model_, kin_, link)).singularValues().minCoeff();
    // Between singular_slow and singular_stop the arm slows down (and the path may bend a little
    // under the damping); at singular_stop it would stop: refuse such a path.
    if (smin < def_.limits.singular_stop)
      return Error{"motion '" + m.state + "' refused: it passes through a singularity at " + num(100.0 * frac, "%.0f") +
                   " % of its path (smallest singular value " + num(smin) + " < " + num(def_.limits.singular_stop) + ")"};
  }
  constexpr double kGapTolerance = 0.001;  // m
  for (const KeptOut& k : kept) {
    const double floor = std::min({1.0, k.depth.front(), k.depth.back()}) - 0.01;
    const double gap_floor = std::min(k.gap.front(), k.gap.back()) - kGapTolerance;
    const auto at = [&](std::size_t i) {
      return "motion '" + m.state + "' refused: at " + num(100.0 * static_cast<double>(i) / static_cast<double>(n), "%.0f") +
             " % of its path the arm's " + k.point->what;
    };
    for (std::size_t i = 1; i + 1 < k.depth.size(); ++i) {
      if (k.point->depth_rule && k.depth[i] < floor)
        return Error{at(i) + " would come into the " + keep_out_[k.region].name + " (deeper than at either end of the motion)"};
      if (k.gap[i] < gap_floor)
        return Error{at(i) + " would come within " + num(1000.0 * k.gap[i], "%.1f") + " mm of the " + keep_out_[k.region].name +
                     " (nearer than at either end of the motion, and than " + num(1000.0 * keep_out_[k.region].clearance, "%.0f") + " mm)"};
    }
  }
  return {};
}

double ArmController::compliantReach(const motion::Motion& m, const Eigen::VectorXd& q_start) const {
  // A tool riding a surface below its plan needs other joint positions than the plan: reaching
  // down where a joint would have to pass its limit (or the arm a singularity) would stall the
  // motion there. So it reaches at most as far as its path, moved down by that much, can be followed.
  const double full = def_.limits.press_reach;
  if (!(full > 0.0) || !(def_.limits.press_force_n > 0.0)) return 0.0;  // compliance off
  for (double reach = full; reach >= 0.25 * full; reach *= 0.5) {
    motion::Motion lowered = m;
    lowered.path = motion::loweredPath(m.path, reach);
    Eigen::VectorXd q = q_start;
    if (checkPath(lowered, q).ok()) return reach;
  }
  return 0.0;
}

Result<Eigen::VectorXd> ArmController::follow(const std::vector<motion::Motion>& motions, Eigen::VectorXd q) const {
  if (q.size() != model_.nq) return Error{"follow: q has " + std::to_string(q.size()) + " values, the model " + std::to_string(model_.nq)};
  for (const motion::Motion& m : motions)
    if (Status s = checkPath(m, q); !s.ok()) return s.error();
  return q;
}

Eigen::VectorXd ArmController::jointPositions() const { return world_.jointPositions(robot_); }

int ArmController::tipLink(const std::string& tool) const {
  const char* name = tipLinkOf(tool);
  return name ? model_.linkIndex(name) : -1;
}

Status ArmController::run(std::vector<motion::Motion> motions) {
  if (!def_error_.ok()) return def_error_;
  if (!queue_.empty()) return Error{"the arm is busy with '" + queue_.front().state + "'"};
  const double smin = smallestSingularValue();
  if (smin < def_.limits.singular_stop)
    return Error{"the arm is at a singular configuration (smallest singular value " + num(smin) + " < " +
                 num(def_.limits.singular_stop) + "): move it away by jogging first"};
  Eigen::VectorXd q = jointPositions();
  for (motion::Motion& m : motions) {
    if (m.compliant) m.reach = compliantReach(m, q);
    if (Status s = checkPath(m, q); !s.ok()) return s;
  }
  queue_ = std::move(motions);
  motion_time_ = 0.0;
  arm_lag_ = false;
  jog_ff_ = Twist{};
  sigma_ = pausing_ ? 0.0 : 1.0;
  stop_reason_.reset();
  if (!queue_.empty()) {
    setTool(queue_.front().tool);
    Eigen::Vector3d v, w;
    queue_.front().reference(0.0, hold_pose_, v, w);
  }
  return {};
}

void ArmController::commandTwist(const Twist& twist, TwistFrame frame) {
  // A jog that was held back (a contact, a joint limit) left its reference ahead of the tip, in
  // the direction it pushed: a new jog (other keys, or none) starts from where the tip is, backed
  // off kBackOff against that direction (clear of what held it, rather than resting on it), so
  // that neither a jog back out nor holding still goes on pushing that way.
  if (jog_held_back_ && (twist.v != jog_.v || twist.w != jog_.w || frame != jog_frame_)) {
    constexpr double kBackOff = 0.001;  // m
    const Eigen::Isometry3d T = tipPose();
    const Eigen::Vector3d lag = hold_pose_.translation() - T.translation();
    hold_pose_ = T;
    if (lag.norm() > 0.0) hold_pose_.translation() -= lag.normalized() * std::min(kBackOff, lag.norm());
    jog_ff_ = Twist{};
    jog_held_back_ = false;
  }
  jog_ = twist;
  jog_frame_ = frame;
}

void ArmController::pause() { pausing_ = true; }

bool ArmController::atRest() const {
  return (queue_.empty() || sigma_ == 0.0) && last_cmd_.v.norm() < 1e-4 && last_cmd_.w.norm() < 1e-3;
}
void ArmController::resume() { pausing_ = false; }

void ArmController::stop(const std::string& reason) {
  queue_.clear();
  press_z_ = 0.0;
  stalled_s_ = 0.0;
  motion_time_ = 0.0;
  arm_lag_ = false;
  stop_reason_ = reason;
  hold_pose_ = tipPose();
}

void ArmController::brake(const std::string& reason) {
  stop(reason);
  jog_ = Twist{};
  jog_ff_ = Twist{};
  last_cmd_ = Twist{};
  world_.setJointVelocityTargets(robot_, Eigen::VectorXd::Zero(model_.nq));
}

ArmController::Sample ArmController::sample() const {
  Sample s;
  s.q = world_.jointPositions(robot_);
  forwardKinematics(model_, s.q, kin_);
  s.J = jacobian(model_, kin_, tip_link_);
  // Far from a singularity the commands do not depend on the value (jointCommand): J J^T - s^2 I
  // positive definite (a Cholesky factor exists) proves every singular value above s, with a
  // margin far beyond the rounding of J J^T (~1e-15 against s^2 ~ 1e-4). Nearer, the exact value.
  const double s_above = kSingularCertain * def_.limits.singular_slow;
  Eigen::Matrix<double, 6, 6> M = s.J * s.J.transpose();
  M.diagonal().array() -= s_above * s_above;
  s.smin = s.J.cols() >= 6 && M.llt().info() == Eigen::Success ? HUGE_VAL
                                                                 : Eigen::JacobiSVD<Eigen::MatrixXd>(s.J).singularValues().minCoeff();
  return s;
}

Eigen::VectorXd ArmController::jointCommand(const Sample& arm, const Twist& tw, double& scale, std::string& reason,
                                            bool leaving) const {
  const Eigen::VectorXd& q = arm.q;
  const Eigen::MatrixXd& J = arm.J;
  const double smin = arm.smin;
  Eigen::Matrix<double, 6, 1> x;
  x << T_world_root_.linear().transpose() * tw.v, T_world_root_.linear().transpose() * tw.w;
  const ControlLimits& L = def_.limits;
  // Near a singularity: damp, and slow down to a stop at singular_stop.
  const double near = std::clamp((smin - L.singular_stop) / (L.singular_slow - L.singular_stop), 0.0, 1.0);
  const double lambda = def_.damping * (1.0 - near);
  const Eigen::MatrixXd A = J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(6, 6);
  scale = near;
  if (near < 1.0 && leaving && x.squaredNorm() > 0.0) {
    // Does the command lead away? The smallest singular value one tick ahead along it.
    const Eigen::VectorXd ahead = q + J.transpose() * A.ldlt().solve(x) * def_.control_dt;
    forwardKinematics(model_, ahead, probe_kin_);
    const double s_ahead = Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian(model_, probe_kin_, tip_link_)).singularValues().minCoeff();
    if (s_ahead > smin) scale = 1.0;
  }
  if (scale < 1.0) reason = "near a singularity (smallest singular value " + num(smin) + ")";
  Eigen::VectorXd qd = J.transpose() * A.ldlt().solve(x * scale);
  // Joint velocity limits: scale the whole command (its direction is kept).
  const std::vector<int> actuated = model_.actuatedJoints();
  double s = 1.0;
  for (int k = 0; k < model_.nq; ++k) {
    const Joint& j = model_.joints[static_cast<size_t>(actuated[static_cast<size_t>(k)])];
    if (j.velocity > 0.0 && std::abs(qd[k]) > j.velocity && j.velocity / std::abs(qd[k]) < s) {
      s = j.velocity / std::abs(qd[k]);
      reason = j.name + " at its velocity limit";
    }
  }
  // Position limits: slow down inside the margin, stop at the limit.
  for (int k = 0; k < model_.nq; ++k) {
    const Joint& j = model_.joints[static_cast<size_t>(actuated[static_cast<size_t>(k)])];
    if (!j.limited || qd[k] == 0.0) continue;
    const double room = limitRoom(j, q[k], qd[k]);
    if (room < L.joint_limit_margin) {
      const double f = std::max(0.0, room) / L.joint_limit_margin;
      if (f < s) {
        s = f;
        reason = j.name + " at its position limit";
      }
    }
  }
  scale *= s;
  return qd * s;
}

void ArmController::tick() {
  const double dt = def_.control_dt;
  const ControlLimits& L = def_.limits;
  const Eigen::Isometry3d T = tipPose();
  const Sample arm = sample();  // q, Jacobian and singular value: the same for both uses below
  // Did the tip follow the last tick's executed command? At least half its speed along it.
  const Eigen::Vector3d moved = (T.translation() - last_tip_) / dt;
  const double executed = last_cmd_.v.norm();
  // The lag is the arm's own from a tick its limits scaled the command down while the tip followed
  // what was executed, until the tip fails to follow (blocked, pushed) or the lag is gone: a tick
  // at the full command (the feedback alone can pass a limit, or not) keeps it the arm's.
  const bool followed = moved.dot(last_cmd_.v) >= 0.5 * executed * executed;
  if (executed > 0.0 && !followed) arm_lag_ = false;
  else if (executed > 0.0 && last_scale_ < 1.0) arm_lag_ = true;
  last_tip_ = T.translation();
  Twist cmd;
  bool running = !queue_.empty();
  bool pressing = false;  // a compliant motion rides a surface this tick
  const bool compliant = running && queue_.front().compliant && L.press_force_n > 0.0 && L.press_reach > 0.0 && sensor_frame_ >= 0;
  // How far below its plan the running motion may reach (compliantReach).
  const double reach = compliant && queue_.front().reach >= 0.0 ? std::min(queue_.front().reach, L.press_reach) : L.press_reach;
  if (running) {
    const motion::Motion& m = queue_.front();
    Eigen::Isometry3d T_ref;
    m.reference(motion_time_, T_ref, cmd.v, cmd.w);
    const double seek = pressOffset(compliant, reach, T, T_ref.translation().z(), pressing);
    T_ref.translation().z() += press_z_;
    // Far off the path (caught on something, pushed): stop and hold rather than fight it. A
    // compliant motion held up by a surface it reaches for is not off its path by that much.
    Eigen::Vector3d off = T_ref.translation() - T.translation();
    if (compliant && off.z() < 0.0) off.z() = std::min(0.0, off.z() + reach);
    const double err = off.norm();
    if (err > def_.max_tracking_error) {
      stop("tracking error " + num(err * 1000.0, "%.1f") + " mm > " + num(def_.max_tracking_error * 1000.0, "%.1f") +
           " mm during '" + m.state + "' (blocked or pushed?)");  // clears the queue: m is gone
      running = false;
      cmd = Twist{};
    } else {
      // Pausing and resuming ramp the time scale so that neither the tip's speed nor its turning
      // rate changes faster than the acceleration limits allow.
      const double dsigma = 0.9 * dt * std::min(L.linear_accel / std::max(m.peak_linear_speed, 1e-3),
                                                L.angular_accel / std::max(m.peak_angular_speed, 1e-3));
      sigma_ = std::clamp(sigma_ + (pausing_ ? -dsigma : dsigma), 0.0, 1.0);
      // The reference slows down as much as the arm must to follow it (joint velocity limits,
      // singularity), so the tip stays on the path rather than falling behind it.
      double ff_scale = 1.0;
      std::string ff_reason;
      jointCommand(arm, cmd, ff_scale, ff_reason);
      // And it waits for the tip when the arm's own limits hold it back: since a tick whose command
      // was scaled down (a joint at its velocity or position limit, a singularity) the tip has
      // followed what was executed (arm_lag_), so the lag is the arm's, not a block's (which still
      // stops the motion on its tracking error). From 30 % of max_tracking_error it slows, at 80 %
      // it waits.
      const double lag_share = err / def_.max_tracking_error;
      if (lag_share <= kLagSlow) arm_lag_ = false;
      const double wait = arm_lag_ && lag_share > kLagSlow
                              ? std::clamp((kLagWait - lag_share) / (kLagWait - kLagSlow), 0.0, 1.0)
                              : 1.0;
      const double rate = sigma_ * ff_scale * wait;
      // Not paused, yet its reference all but stands still for kStallS: the arm cannot follow the
      // path there (a joint held at its position limit, a singularity): stop, saying why, rather
      // than wait for ever.
      stalled_s_ = !pausing_ && rate < kStallRate ? stalled_s_ + dt : 0.0;
      cmd.v = rate * cmd.v + def_.position_gain * (T_ref.translation() - T.translation());
      cmd.v.z() -= seek;
      if (pressing) cmd.v.z() = std::max(cmd.v.z(), 0.0);  // riding the surface: nothing more into it
      cmd.w = rate * cmd.w + def_.orientation_gain * rotationError(T_ref.linear(), T.linear());
      motion_time_ += rate * dt;
      if (stalled_s_ > kStallS) {
        const std::string why = last_limit_.empty() ? "held back" : last_limit_;
        stop("'" + m.state + "' cannot follow its path: for " + num(kStallS, "%.0f") + " s the arm could not go on (" + why + ")");
        running = false;
        cmd = Twist{};
      }
    }
  }
  bool jog_blocked = false;
  const bool jogging = !running && (jog_.v.squaredNorm() + jog_.w.squaredNorm() > 0.0 ||
                                    jog_ff_.v.squaredNorm() + jog_ff_.w.squaredNorm() > 0.0);
  if (!jogging) jog_held_back_ = false;
  if (jogging) {
    // Jogging steers a reference pose that moves with the jog twist (ramped within the
    // acceleration limits), with the same feedback as motions: a linear jog does not turn the
    // tool, an angular one does not move its tip, whatever the damping near singularities does.
    Twist target = jog_;
    if (jog_frame_ == TwistFrame::Tool) {
      target.v = hold_pose_.linear() * jog_.v;  // eq. (2)
      target.w = hold_pose_.linear() * jog_.w;
    }
    target.v = clampNorm(target.v, L.linear_speed);
    target.w = clampNorm(target.w, L.angular_speed);
    jog_ff_.v += clampNorm(target.v - jog_ff_.v, L.linear_accel * dt);
    jog_ff_.w += clampNorm(target.w - jog_ff_.w, L.angular_accel * dt);
    if (jog_ff_.v.norm() < 1e-9 && jog_ff_.w.norm() < 1e-9) jog_ff_ = Twist{};
    // Held back (pressing on something): the reference waits max_tracking_error ahead of the
    // tip, so the push stays bounded instead of growing with the jog's duration.
    const Eigen::Vector3d lag = hold_pose_.translation() - T.translation();
    jog_blocked = lag.norm() > 0.9 * def_.max_tracking_error;  // at the cap, give or take the tip's give
    jog_held_back_ = lag.norm() > 0.5 * def_.max_tracking_error;
    if (lag.norm() > def_.max_tracking_error) {
      hold_pose_.translation() = T.translation() + lag * (def_.max_tracking_error / lag.norm());
      jog_ff_ = Twist{};
    }
    cmd.v = jog_ff_.v + def_.position_gain * (hold_pose_.translation() - T.translation());
    cmd.w = jog_ff_.w + def_.orientation_gain * rotationError(hold_pose_.linear(), T.linear());
  } else if (!running) {
    cmd.v = def_.position_gain * (hold_pose_.translation() - T.translation());
    cmd.w = def_.orientation_gain * rotationError(hold_pose_.linear(), T.linear());
  }
  // The force limit (limits.contact_force_n; docs/motion.md §5.3). Within the tick, the physics
  // steps stop the joints at the step where the wrist sensor's force passes half the limit while
  // the command pushes into it (below): the sensor's 10 ms mean lags a push that rises within
  // steps, and a rigid push saturates the motors within a few. At the tick, a running motion
  // pressing harder than the limit loses its command's part into the contact and yields out of it
  // at kYield per newton of excess, so a motion held back ends on its tracking error. (A jog's
  // push is also bounded by its reference's lag, jog_blocked above.)
  const bool force_limited = (running || jogging) && L.contact_force_n > 0.0 && sensor_frame_ >= 0;
  std::string force_limit;
  if (force_limited && running) {
    constexpr double kYield = 0.002;  // m/s per N over the limit
    const Eigen::Vector3d f = sensedForce();
    const double excess = f.norm() - L.contact_force_n;
    if (excess > 0.0) {
      const Eigen::Vector3d out = f.normalized();  // the contacts push the tool this way
      const double into = cmd.v.dot(out);
      if (into < 0.0) cmd.v -= into * out;
      cmd.v += out * (kYield * excess);
      force_limit = "force limit: " + num(f.norm(), "%.0f") + " N on the tool > " + num(L.contact_force_n, "%.0f") + " N";
    }
  }
  // Speed, then acceleration limits on the commanded tip twist; the accelerations at 98 % of the
  // limits, as the arm's joints follow a change of their velocity targets with a little
  // overshoot (a command at the full 0.64 m/s² was executed at 0.643 m/s² with 2.5 ms steps; docs/motion.md §5.1).
  constexpr double kCommandedAccelShare = 0.98;
  cmd.v = clampNorm(cmd.v, L.linear_speed);
  cmd.w = clampNorm(cmd.w, L.angular_speed);
  cmd.v = last_cmd_.v + clampNorm(cmd.v - last_cmd_.v, kCommandedAccelShare * L.linear_accel * dt);
  cmd.w = last_cmd_.w + clampNorm(cmd.w - last_cmd_.w, kCommandedAccelShare * L.angular_accel * dt);

  double scale = 1.0;
  std::string reason;
  const Eigen::VectorXd qd = jointCommand(arm, cmd, scale, reason, jogging);
  last_cmd_.v = cmd.v * scale;
  last_cmd_.w = cmd.w * scale;
  last_scale_ = scale;
  last_limit_ = jog_blocked ? "jog blocked: the tip is held back " + num(def_.max_tracking_error * 1000.0, "%.0f") +
                                  " mm behind its reference (contact?)"
                            : !force_limit.empty() && reason.empty() ? force_limit : reason;
  if (running && scale <= 0.0) stop(reason);
  if (jogging && scale < 1e-3 && arm.smin < L.singular_stop + 1e-3 * (L.singular_slow - L.singular_stop)) {
    // Stopped at a singularity (the slow-down nears singular_stop and never quite gets there): the reference waits at the tip, so that what it lagged behind
    // on the way in does not hold a jog that leads back out (jointCommand's `leaving`).
    hold_pose_ = T;
    jog_ff_ = Twist{};
  } else if (jogging) {
    // The reference goes on only as far as the arm can follow (slowed by the same scale), so it
    // never runs away from a tip held back by a limit.
    const Eigen::Vector3d w = jog_ff_.w * scale;
    hold_pose_.translation() += jog_ff_.v * scale * dt;
    if (w.norm() > 0.0) hold_pose_.linear() = (Eigen::AngleAxisd(w.norm() * dt, w.normalized()) * hold_pose_.linear()).eval();
    jog_ff_.v *= scale;  // what was executed: the next tick ramps on from there
    jog_ff_.w *= scale;
  }

  world_.setJointVelocityTargets(robot_, qd);
  const int steps = static_cast<int>(std::lround(dt / def_.physics_dt));
  bool braked = false;
  bool yielded = false;
  for (int k = 0; k < steps; ++k) {
    world_.step(def_.physics_dt);
    if (!braked && step_watch_ && step_watch_()) {
      brake("protective stop");
      braked = true;
    }
    if (!braked && !yielded && !pressing && compliant && !queue_.empty() && k + 1 < steps &&
        last_cmd_.v.z() < 0.0 && sensedForce().z() > L.press_force_n) {
      // A compliant motion meeting its surface within the tick: its way along the surface goes
      // on, its push into it stops (the next tick rides it).
      Twist along = last_cmd_;
      along.v.z() = 0.0;
      double s_along = 1.0;
      std::string why;
      world_.setJointVelocityTargets(robot_, jointCommand(arm, along, s_along, why));
      last_cmd_.v = along.v * s_along;
      last_cmd_.w = along.w * s_along;
      pressing = true;
      pressed_in_tick_ = true;  // the next tick's reference rides the surface (pressOffset)
    }
    if (!braked && !yielded && force_limited && k + 1 < steps) {
      const Eigen::Vector3d f = sensedForce();
      // (Riding a surface, its sliding friction holding the tool back is not a push into it.)
      if (f.norm() > kForceYieldShare * L.contact_force_n && pushesInto(f, last_cmd_.v, pressing, L.press_friction)) {
        // Pushing into a contact past the share of the limit: the joints stop for the rest of
        // the tick, and the next tick's command ramps up again from rest.
        world_.setJointVelocityTargets(robot_, Eigen::VectorXd::Zero(model_.nq));
        yielded = true;
        pressed_in_tick_ = compliant;
        last_cmd_ = Twist{};
        if (jogging) jog_ff_ = Twist{};
        if (reason.empty())
          last_limit_ = "force limit: " + num(f.norm(), "%.0f") + " N on the tool, the push stopped at half the " +
                        num(L.contact_force_n, "%.0f") + " N limit";
      }
    }
  }
  t_ += dt;

  if (!queue_.empty() && motion_time_ >= queue_.front().duration()) {
    Eigen::Vector3d v, w;
    queue_.front().reference(queue_.front().duration(), hold_pose_, v, w);  // hold where it ends
    queue_.erase(queue_.begin());
    if (queue_.empty()) {  // held where it ended as it rode the surface, not pressing on into it
      hold_pose_.translation().z() += press_z_;
      press_z_ = 0.0;
    }
    motion_time_ = 0.0;
    if (!queue_.empty()) setTool(queue_.front().tool);
  }
  // The reference for the state the arm is now in (what referencePose() and traces compare with).
  if (!queue_.empty()) {
    Eigen::Vector3d v, w;
    queue_.front().reference(motion_time_, hold_pose_, v, w);
    hold_pose_.translation().z() += press_z_;
  }
}

Eigen::Vector3d ArmController::sensedForce() const {
  return world_.linkPose(robot_, sensor_frame_).linear() * world_.sensedWrench(robot_).force;
}

double ArmController::pressOffset(bool compliant, double reach, const Eigen::Isometry3d& T, double plan_z, bool& pressing) {
  // Compliance (docs/motion.md §5.7). A compliant motion's reference reaches down below its plan
  // at press_speed, at most `reach` (m), until the wrist sensor's upward force passes
  // press_force_n; then it rises to the tip (and on at kYield per newton over), so the tool rides
  // the surface where it is, not where it was recorded. Another motion lets the offset it
  // inherits go back to its plan at press_speed. Returns the reference's downward speed (m/s).
  const ControlLimits& L = def_.limits;
  pressing = false;
  const bool pressed_in_tick = pressed_in_tick_;
  pressed_in_tick_ = false;
  if (!compliant && press_z_ == 0.0) return 0.0;
  constexpr double kYield = 0.002;  // m/s per N over press_force_n
  const double dt = def_.control_dt;
  const double step = L.press_speed * dt * sigma_;  // paused, it does not move either
  double seek = 0.0;
  if (!compliant) {
    press_z_ = press_z_ > 0.0 ? std::max(0.0, press_z_ - step) : std::min(0.0, press_z_ + step);
  } else {
    const double fz = sensedForce().z();
    if (fz > L.press_force_n || pressed_in_tick) {
      pressing = true;
      // Rising at kYield per newton over press_force_n; a push stopped within the tick whose mean
      // force ends below it settles back towards the surface at the same rate per newton under.
      press_z_ = std::max(press_z_, T.translation().z() - plan_z) + kYield * (fz - L.press_force_n) * dt;
    } else if (press_z_ > -reach) {
      press_z_ -= step;
      seek = L.press_speed * sigma_;
    }
    if (press_z_ < -reach) press_z_ = std::min(-reach, press_z_ + step);  // reaching farther than this motion may
    press_z_ = std::clamp(press_z_, -L.press_reach, L.press_reach);
  }
  return seek;
}

}  // namespace feedsim
