// The Cartesian velocity controller for an arm in the PhysicsWorld: each control tick (100 Hz,
// as Kinova's Cartesian velocity interface) it turns a tip twist into joint velocities by damped
// least squares on the model's Jacobian and sends them to the joint velocity motors; the physics
// steps at a finer rate (1 kHz) in between. Motions (motion.hpp) run in closed loop on the
// tracked tip frame, can be paused and resumed, and stop with a reason near singularities or
// joint limits. Frames: world (z up) unless named; m, rad, s.
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "feedsim/error.hpp"
#include "feedsim/geom.hpp"
#include "feedsim/kinematics.hpp"
#include "feedsim/limits.hpp"
#include "feedsim/model.hpp"
#include "feedsim/motion.hpp"
#include "feedsim/physics.hpp"

namespace feedsim {

struct ControllerDef {
  double control_dt = 0.01;     // s: control rate 100 Hz
  double physics_dt = kDefaultPhysicsStep;  // s: physics rate 300 Hz, three steps a tick (docs/performance.md §2); control_dt must be a multiple of it
  double damping = 0.02;        // DLS damping at the singular_stop threshold (m); 0 away from singularities
  double position_gain = 10.0;  // 1/s: tip position error feedback
  double orientation_gain = 10.0;  // 1/s: tip orientation error feedback
  double max_tracking_error = 0.01;  // m: a running motion stops when the tip is farther than this from its reference
  ControlLimits limits;
};
Status validate(const ControllerDef& d, const std::string& prefix = "controller");

// A twist: linear and angular velocity (m/s, rad/s), in the frame the call names.
struct Twist {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
};
enum class TwistFrame { World, Tool };

// One row of the motion trace (one per control tick).
struct TraceRow {
  double t = 0.0;                  // simulated time (s)
  std::string state;               // current motion segment, "hold" when none runs
  Eigen::VectorXd q;               // joint positions (rad), model q order
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();  // active tip pose in the world
  std::string tool;                // "spoon" or "pusher"
  Wrench wrench;                   // the wrist sensor over the last control tick (PhysicsWorld::sensedWrench): N, N m about its frame's origin, in that frame
};

class ArmController {
 public:
  // Controls robot `robot` of `world` (built from `model` at T_world_root). Both must outlive it.
  // An invalid `def` (validate()) makes every run() fail with its message; the arm holds still.
  ArmController(PhysicsWorld& world, RobotId robot, const RobotModel& model, const Eigen::Isometry3d& T_world_root,
                const ControllerDef& def = {});

  // Tool whose tip is tracked: "spoon" (link spoon_tip) or "pusher" (pusher_tip).
  Status setTool(const std::string& tool);
  const std::string& tool() const { return tool_; }

  // Regions the tools must keep out of (the user's head): an ellipsoid with semi-axes
  // `semi_axes` (m) along the axes of frame T_world_region. A planned motion is refused when a
  // point along the tools (the utensils' tips, the origins of their links and of the holder)
  // would go deeper into one somewhere along the path than at both of the motion's ends (depth:
  // KeepOut::depth; outside at both ends, when it would come in at all), as a swing of the pusher
  // into the face would; the spoon may still end inside, at the mouth. With a `surface` (the head
  // mesh in the world), also when such a point inside the ellipsoid would come nearer to the
  // surface than `clearance` and than at both ends (gap: KeepOut::gap), as the pusher slid along
  // the face from beside the mouth would, where the ellipsoid's depth need not grow. None by default.
  struct KeepOut {
    std::string name;
    Eigen::Isometry3d T_world_region = Eigen::Isometry3d::Identity();
    Eigen::Vector3d semi_axes = Eigen::Vector3d::Ones();
    std::shared_ptr<const geom::SurfaceDistance> surface;  // world frame; null: the ellipsoid alone
    double clearance = 0.01;                              // m
    // A world point's scaled radius: sqrt(sum (p_i / a_i)^2) in the region's frame (< 1 inside).
    double depth(const Eigen::Vector3d& p_world) const {
      return (T_world_region.inverse() * p_world).cwiseQuotient(semi_axes).norm();
    }
    // A world point's distance to the surface (m), at most `clearance`; `clearance` outside the
    // ellipsoid (which holds the surface with a margin) or without a surface.
    double gap(const Eigen::Vector3d& p_world) const {
      if (!surface || depth(p_world) >= 1.0) return clearance;
      return (*surface)(p_world, clearance);
    }
  };
  void setKeepOut(std::vector<KeepOut> regions) { keep_out_ = std::move(regions); }

  // Queues motions to run one after another. Refused, before anything moves, when the path of
  // any of them leaves the reachable workspace (IK followed along it), needs a configuration
  // flip, passes through a singularity (smallest singular value < singular_stop), takes a tool
  // tip into a keep-out region (setKeepOut) or the arm is busy; the message says which motion
  // and why.
  Status run(std::vector<motion::Motion> motions);
  // The limits motions are planned with: def().limits' tip speeds (m/s, rad/s) and accelerations.
  motion::MotionLimits motionLimits() const;
  // A point-to-point move of the tool's tip to T_world_goal (straight line, slerp), as `state`.
  Result<motion::Motion> planMove(const std::string& state, const Eigen::Isometry3d& T_world_goal, double speed) const;
  // Planned start pose of the next motion: where the queue ends, or the current tip pose.
  Eigen::Isometry3d plannedEndPose() const;
  // Follows `motions` with IK as run() checks them, but from the joint positions q (model order)
  // instead of the arm's: the configuration at their end, or why they cannot be followed (run()'s
  // messages). Nothing moves.
  Result<Eigen::VectorXd> follow(const std::vector<motion::Motion>& motions, Eigen::VectorXd q) const;

  // Jogging: moves the held pose with `twist` (ramped within the acceleration limits) until the
  // next call, the tip tracking it with the motions' feedback; zero decelerates to a hold.
  // Ignored while motions run.
  void commandTwist(const Twist& twist, TwistFrame frame);

  // Pausing decelerates the running motion within the acceleration limit and holds; resuming
  // continues it on the same path from where it stopped.
  void pause();
  void resume();
  bool paused() const { return pausing_; }
  // Nothing moves: no motion runs (none queued, or paused and slowed to a stop) and the last
  // command was below 0.1 mm/s and 1 mrad/s.
  bool atRest() const;
  bool busy() const { return !queue_.empty(); }
  // The motions still to run, the running one first (empty when none runs): their paths are the plan.
  const std::vector<motion::Motion>& queued() const { return queue_; }
  // Clears every queued motion and decelerates to rest.
  void stop(const std::string& reason);
  // A protective stop: clears every queued motion and jog and brakes at once (joint velocity
  // targets zero, within the motors' force limits), without the acceleration-limited ramp.
  void brake(const std::string& reason);
  // Called after every physics step of a tick; when it returns true the controller brakes
  // there, for the rest of the tick (the safety monitor's reaction within the step, not at the
  // tick's end). Empty: none (the default).
  void setStepWatch(std::function<bool()> watch) { step_watch_ = std::move(watch); }

  // One control tick: feedback, limits, DLS, motor targets, then control_dt / physics_dt physics steps.
  void tick();

  double time() const { return t_; }
  const std::string& state() const;
  // Why the last motion stopped early (singularity, joint limit, stop()), if it did.
  const std::optional<std::string>& stopReason() const { return stop_reason_; }
  Eigen::Isometry3d tipPose() const;  // active tip in the world (from Bullet)
  // The tip of `tool` ("spoon" or "pusher") in the world now, active or not; error for an unknown tool.
  Result<Eigen::Isometry3d> toolTipPose(const std::string& tool) const;
  // The pose the tip is steered to in this tick: the running motion's reference, else the held pose.
  const Eigen::Isometry3d& referencePose() const { return hold_pose_; }
  TraceRow traceRow() const;
  const ControllerDef& def() const { return def_; }
  RobotId robot() const { return robot_; }  // the robot of the world it controls
  const RobotModel& model() const { return model_; }  // the arm's kinematic model
  Eigen::VectorXd jointPositions() const;  // now, from Bullet (model q order; rad)
  // The model's link index of `tool`'s tip frame ("spoon" or "pusher"); -1 when unknown.
  int tipLink(const std::string& tool) const;
  const Eigen::Isometry3d& rootPose() const { return T_world_root_; }  // T_world_root of the arm
  // How much the last tick's command was scaled down (1 = not at all) and by what.
  double lastScale() const { return last_scale_; }
  const std::string& lastLimit() const { return last_limit_; }
  // Smallest singular value of the tip Jacobian at the current configuration (m).
  double smallestSingularValue() const;

 private:
  Status checkPath(const motion::Motion& m, Eigen::VectorXd& q) const;
  // Updates press_z_ for this tick of the running motion (`compliant`: it is, and compliance is on;
  // at most `reach` below its plan; tip pose T, its plan's height plan_z, m); `pressing`: it rides a surface. Returns how fast
  // (m/s) the reference reaches down below its plan.
  double pressOffset(bool compliant, double reach, const Eigen::Isometry3d& T, double plan_z, bool& pressing);
  // How far (m) below its plan the compliant motion m, from joint positions q_start, may reach:
  // limits.press_reach, or half or a quarter of it, where its path moved down by that much can be
  // followed (checkPath); else 0.
  double compliantReach(const motion::Motion& m, const Eigen::VectorXd& q_start) const;
  // The wrist sensor's force on the tool over its last period, in the world (N); sensor_frame_ >= 0.
  Eigen::Vector3d sensedForce() const;
  // The arm's state one tick works from: joint positions, tip Jacobian (root frame) and its
  // smallest singular value, computed once per tick.
  struct Sample {
    Eigen::VectorXd q;
    Eigen::MatrixXd J;
    double smin = 0.0;  // J's smallest singular value (m); +inf where certainly above kSingularCertain × singular_slow
  };
  static constexpr double kSingularCertain = 1.05;
  Sample sample() const;
  // The joint velocities for a world twist within the limits (docs/motion.md §5.3, steps 4-6);
  // `leaving`: near a singularity a command that leads away from it (the smallest singular value
  // grows along it) is not slowed, only damped, so a jog can always back out of one.
  Eigen::VectorXd jointCommand(const Sample& s, const Twist& twist_world, double& scale, std::string& limit_reason,
                               bool leaving = false) const;

  PhysicsWorld& world_;
  RobotId robot_;
  const RobotModel& model_;
  Eigen::Isometry3d T_world_root_;
  ControllerDef def_;
  std::string tool_ = "spoon";
  int tip_link_ = -1;
  int sensor_frame_ = -1;  // the wrist sensor's frame link (-1: none)
  std::vector<motion::Motion> queue_;
  std::function<bool()> step_watch_;
  double motion_time_ = 0.0;   // time inside the running motion (s), advanced by sigma * dt
  double sigma_ = 1.0;         // time scaling: 1 running, 0 paused
  double last_scale_ = 1.0;
  bool arm_lag_ = false;       // the running motion's lag behind its reference is the arm's own limits' (tick)
  Status def_error_;           // the ControllerDef given was invalid: run() refuses with this
  std::string last_limit_;
  bool pausing_ = false;
  Twist jog_;
  TwistFrame jog_frame_ = TwistFrame::World;
  Twist jog_ff_;               // jog twist being executed (world), ramped within the acceleration limits
  bool jog_held_back_ = false; // the last tick's jog reference was over half of max_tracking_error ahead of the tip
  Twist last_cmd_;             // last commanded world twist (for the acceleration limit)
  double stalled_s_ = 0.0;     // s: how long the running motion's reference has all but stood still (not paused)
  Eigen::Vector3d last_tip_ = Eigen::Vector3d::Zero();  // the tip's position at the last tick (world, m)
  bool pressed_in_tick_ = false;  // a compliant motion's push into a surface was stopped within the last tick
  double press_z_ = 0.0;       // m: how far the reference sits above (> 0) or below its plan, world z (compliance, limits.press_*)
  double t_ = 0.0;
  Eigen::Isometry3d hold_pose_ = Eigen::Isometry3d::Identity();  // held when nothing runs
  std::optional<std::string> stop_reason_;
  std::string hold_ = "hold";
  std::vector<KeepOut> keep_out_;
  // The points along the tools that keep-out regions are judged at (checkPath), from the model:
  // the utensils' tips, the origins of their links and of the holder (depth and surface), and the
  // corners of the pusher's collision boxes (the surface only: its blade is 5 cm wide).
  struct ToolPoint {
    int link;
    Eigen::Vector3d p_link;  // m, in the link's frame
    std::string what;        // for messages
    bool depth_rule;         // the ellipsoid's depth is judged too
  };
  std::vector<ToolPoint> tool_points_;
  mutable KinematicsData kin_;
  mutable KinematicsData probe_kin_;  // jointCommand's look one tick ahead
};

}  // namespace feedsim
