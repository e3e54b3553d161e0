// The feeding mode's motion primitives, planned for an ArmController: the scoop (eq. 9, then a
// straight lift) and the regroup arc (eqs. 10-11), each with its approach. The CLI, the tests and
// (issue 4) the Lua sequencer build their motions here. Frames: world, z up; m, rad, s.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "feedsim/controller.hpp"
#include "feedsim/motion.hpp"
#include "feedsim/trajectory.hpp"

namespace feedsim {

// Where and how to scoop: the spoon tip starts at `at` heading `heading` (horizontal, unit).
struct ScoopPlan {
  Eigen::Vector3d at = Eigen::Vector3d::Zero();         // start of the spoon tip (m)
  Eigen::Vector3d heading = Eigen::Vector3d::UnitX();   // scoop direction, horizontal
  motion::ScoopDef scoop;                               // curve, speed, lift
  double approach_speed = 0.15;                         // m/s, for the move to the start
  bool approach_only = false;                           // plan only the approach (the eating cycle's step 1)
  double via_height = 0.06;                             // m: an approach in another configuration comes down straight from this high above `at`
  bool compliant = false;                               // the scoop reaches down for the plate floor and rides it (motion::Motion::compliant)
};

// The scoop's start frame C: origin `at`, z along `heading`, y up.
Eigen::Isometry3d scoopFrame(const ScoopPlan& plan);

// Default scoop heading: away from the arm base (radial), turned by 40 deg to the side away from
// the user. Near the radial heading the scoop's roll drives joint 5 through pi, where the 60-deg
// wrist's axes become coplanar (its singularity) and the path cannot be followed.
Eigen::Vector3d defaultScoopHeading(const Eigen::Vector3d& at, const Eigen::Vector3d& arm_base,
                                    const Eigen::Vector3d& mouth);

// Motions "approach" (straight line to the start pose; none when the spoon is already there,
// within 2 mm and 2 deg), "scoop" (the curve, interrupted where the spoon is level), "lift"
// (straight up by scoop.lift, orientation unchanged), for the spoon; all three checked as
// ArmController::run() checks them, from where the arm is. When the straight approach cannot be
// followed, or leaves the arm in a configuration that cannot follow the scoop and lift (the
// 60-deg wrist cannot take every orientation on the way), the approach goes to the start pose's
// configuration that can, nearest in joint space: a joint-space path to via_height above `at`,
// then straight down (docs/motion.md §3.3). Errors name the bad parameter, or say why no
// configuration can (the scoop's place and heading first).
Result<std::vector<motion::Motion>> planScoop(const ArmController& arm, const ScoopPlan& plan);

// Where and how to regroup: a half circle of the pusher tip about `centre` (its z is the tip's
// height) from angle phi0 (rad about world z from +x: the "bottom" of the plate).
struct RegroupPlan {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double phi0 = M_PI;
  motion::RegroupDef regroup;          // radius, speed, direction
  double blade_angle = 0.0;            // rad in (-pi/3, pi/3): the blade's outer end ahead of perpendicular to the edge (motion::arcPath)
  double approach_speed = 0.15;        // m/s
  double approach_height = 0.05;       // m: the pusher comes down onto the start from this high
  bool approach_only = false;          // plan only the approach (Gather's "go to the bottom of the plate")
  // The inward push after the arc (< 0 = none: the paper's arc alone). The arc leaves the food it
  // gathered piled ahead of the blade, past the arc's end: the pusher lifts, comes down behind
  // that pile, sweep_lead further on along the edge and sweep_from from the centre, with the
  // blade facing the centre, and pushes straight in until the tip is sweep_to from the centre.
  double sweep_to = -1.0;   // m, >= 0 to push; < sweep_from
  double sweep_from = 0.095;  // m from the centre (keep the blade's corners off the wall)
  double sweep_lead = 0.025;  // m along the edge past the arc's end (the blade's half width)
  bool compliant = false;     // the arc and the sweep reach down for the plate floor and ride it (motion::Motion::compliant)
};

// Motions "approach" (straight up first while the spoon or the pusher is lower than
// approach_height above the start, then above the start, then down; none when the pusher is
// already there),
// "regroup" (the arc, lasting pi R / v), "lift" (straight up); with sweep_to >= 0 then "over"
// (above the sweep's start, turning the blade to face the centre), "down", "sweep" (straight in
// at the arc's speed) and "lift"; for the pusher. Checked whole from where the arm is (or from
// the joint positions q_from, rad, when given); where the straight approach cannot lead into the
// arc, through another configuration as planScoop's.
Result<std::vector<motion::Motion>> planRegroup(const ArmController& arm, const RegroupPlan& plan,
                                                const Eigen::VectorXd& q_from = Eigen::VectorXd());

// Several arcs one after another (Gather's regrouping sequence): each planned as planRegroup from
// the configuration the one before it ends in, so that the whole sequence is refused, before
// anything moves, when any arc of it cannot be followed; the refusal names the arc ("arc 2 of 4: ...").
Result<std::vector<motion::Motion>> planRegroups(const ArmController& arm, const std::vector<RegroupPlan>& arcs);

// The regroup direction (+1 counter-clockwise seen from above) that sweeps the user's left half
// of the plate (left = true) or right half, starting from the bottom (the side towards the user).
int regroupDirection(const Eigen::Vector3d& plate_centre, const Eigen::Vector3d& mouth, bool left);
// The angle of the plate's bottom (the point of its edge towards the user) about world z.
double plateBottomAngle(const Eigen::Vector3d& plate_centre, const Eigen::Vector3d& mouth);

}  // namespace feedsim
