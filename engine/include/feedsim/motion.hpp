// Motions the Cartesian controller executes: a path for the tracked tip (pose as a function of
// a path parameter u) run with a trapezoidal speed profile in u, so every motion starts and ends
// at rest within the speed and acceleration limits. Frames: world (z up), metres, radians.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "feedsim/error.hpp"
#include "feedsim/trajectory.hpp"

namespace feedsim::motion {

// Motions' references use this share of the arm's speed and acceleration limits (makeMotion); the
// rest is for the curvature term of the acceleration and the controller's feedback corrections.
inline constexpr double kMotionLimitShare = 0.9;

// A point of a path: the tip pose and its derivatives with respect to u (world frame).
struct PathPoint {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  // T_world_tip at u
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();          // d position / du (m per unit u)
  Eigen::Vector3d dw = Eigen::Vector3d::Zero();          // angular velocity per unit du (rad per unit u)
};

// A geometric path for the tip, u in [0, length()].
class Path {
 public:
  virtual ~Path() = default;
  virtual PathPoint at(double u) const = 0;
  virtual double length() const = 0;  // range of u
};

// Straight line from T0 to T1 with the orientation interpolated by slerp; u in [0, 1].
std::unique_ptr<Path> linePath(const Eigen::Isometry3d& T0, const Eigen::Isometry3d& T1);
// A tool-frame curve (trajectory.hpp) laid out in the world by its start frame T_world_C; u = arc
// length (m). T_world_tip(u) = T_world_C * [R(z), p(z)] * [R_tangent_tip, 0]: the curve's tangent
// frame composed with a fixed rotation to the tip frame (identity for the spoon: z forward, y up).
std::unique_ptr<Path> curvePath(const ToolCurve& curve, const Eigen::Isometry3d& T_world_C,
                                const Eigen::Matrix3d& R_tangent_tip);
// Half circle (eqs. 10-11) of radius R about `centre` (world, its z is the tip height), from
// angle phi0 (rad, about world z from +x), turning by pi in `direction` (+1 CCW seen from above).
// The tip's z axis points down, its y axis towards the centre (the spoon, along the holder's +y,
// sticks out over the plate, above its floor) and its x axis (the blade normal) along the line of
// motion: the blade is perpendicular to the edge, and the tool yaws at v / R = pi / t. u = arc length (m).
// blade_angle (rad) yaws the tip about the vertical so the blade's outer end runs ahead by that
// angle: it ploughs the food inwards (0 = perpendicular to the edge, as in the paper).
std::unique_ptr<Path> arcPath(const Eigen::Vector3d& centre, double radius, double phi0, int direction,
                              double blade_angle = 0.0);
// `path` moved down by dz (m, world z): where a compliant motion's tool may ride below its plan.
std::unique_ptr<Path> loweredPath(std::shared_ptr<const Path> path, double dz);

// Trapezoidal profile of u: from rest to rest over [0, U] with |du/dt| <= vmax, |d2u/dt2| <= amax.
struct Profile {
  double U = 0.0, vmax = 1.0, amax = 1.0;
  double duration() const;
  double u(double t) const;
  double du(double t) const;
};

// One executable motion: a named segment ("approach", "scoop", "lift", "regroup", ...), run by
// the controller with the named tool's tip tracked.
struct Motion {
  std::string state;                // segment name written in traces
  std::string tool;                 // "spoon" or "pusher": whose tip frame is tracked
  std::shared_ptr<const Path> path;
  Profile profile;
  double peak_linear_speed = 0.0;   // m/s: largest tip speed of the reference (for pausing)
  double peak_angular_speed = 0.0;  // rad/s: largest turning rate of the reference (for pausing)
  bool compliant = false;           // meant to touch: reaches down for and rides the surface under it (limits.press_*)
  double reach = -1.0;              // m: how far below its plan a compliant motion may reach (< 0: limits.press_reach); set by ArmController::run

  // Reference pose and twist at motion time t (s): T_world_tip, v and w (world).
  void reference(double t, Eigen::Isometry3d& T, Eigen::Vector3d& v, Eigen::Vector3d& w) const;
  double duration() const { return profile.duration(); }
};

// Limits a reference must respect (a subset of the controller's).
struct MotionLimits {
  double linear_speed = 0.15;   // m/s
  double angular_speed = 1.07;  // rad/s
  double linear_accel = 0.64;   // m/s^2
  double angular_accel = 4.0;   // rad/s^2
};

// Builds a motion along `path` at forward speed `speed` with every limit respected: the profile's
// speed and acceleration in u are the tightest that the path's largest |dp/du| and |dw/du|
// (sampled) allow within 90 % of each limit (the rest is for curvature and feedback).
Motion makeMotion(std::string state, std::string tool, std::shared_ptr<const Path> path, double speed,
                  const MotionLimits& limits);
// The same, lasting exactly `duration` (s) from rest to rest: the cruise speed is raised above
// the mean speed length/duration just enough to make up for the acceleration ramps (eq. 10:
// the regroup takes t = pi R / v). Error when the limits do not allow it in that time.
Result<Motion> makeTimedMotion(std::string state, std::string tool, std::shared_ptr<const Path> path, double duration,
                               const MotionLimits& limits);

}  // namespace feedsim::motion
