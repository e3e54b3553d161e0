// An approach that changes the arm's configuration (private to the motion layer): when the
// straight move of the tip to a motion's start cannot be followed, or ends in a configuration
// from which the motion itself cannot be, the configurations of the start pose are searched
// (IK from a fixed set of seeds) for one that can follow the motion, and the arm is planned to it
// by a joint-space path to a pose straight above the start, then straight down.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "feedsim/controller.hpp"
#include "feedsim/error.hpp"
#include "feedsim/motion.hpp"

namespace feedsim {

struct ApproachRequest {
  std::string tool;                       // "spoon" or "pusher"
  Eigen::Isometry3d start;                // T_world_tip where `then` starts
  std::vector<motion::Motion> then;       // what follows the approach; it must be followed whole
  std::vector<motion::Motion> before;     // run first, from where the arm is (e.g. a straight rise off the plate); the search starts where they end
  double via_height = 0.06;               // m: the joint-space part ends this far above start
  double speed = 0.15;                    // m/s: tip speed of the joint-space part
  double down_speed = 0.05;               // m/s: the straight way down
  Eigen::VectorXd q_from = Eigen::VectorXd();  // rad: the joint positions the plan starts from (empty: the arm's now)
};

// The approach motions ("approach": one to three joint-space paths, then the straight way down),
// checked with `then` from the arm's joint positions now. Of the configurations that can follow
// `then`, the nearest in joint space (sum of the joints' turns) first; to it all joints together,
// else the wrist first, else the arm first: the first way along which both tool tips stay no
// lower than 1 cm below where they are at its ends. The error says why none can: no
// configuration reaches the start pose, none of those that do can follow `then`, or the arm
// cannot get to any that can.
Result<std::vector<motion::Motion>> approachInAnotherConfiguration(const ArmController& arm, const ApproachRequest& r,
                                                                   const motion::MotionLimits& limits);

// What to run: `straight` (the straight approach; empty when the tool is at r.start already) if
// it and r.then can be followed from where the arm is, else approachInAnotherConfiguration's
// approach; then r.then unless approach_only. A refusal starts with `what` and gives the straight
// approach's reason and the search's.
Result<std::vector<motion::Motion>> planApproach(const ArmController& arm, const ApproachRequest& r,
                                                 std::vector<motion::Motion> straight, bool approach_only, const std::string& what,
                                                 const motion::MotionLimits& limits);

}  // namespace feedsim
