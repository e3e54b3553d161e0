// The arm's Cartesian limits, as on the real JACO2 (a scene's `limits` table sets them).
#pragma once

#include <string>

#include "feedsim/error.hpp"

namespace feedsim {

// Limits as on the real arm; all configurable, checked by validate().
struct ControlLimits {
  double linear_speed = 0.15;      // m/s, in [0.04, 0.20] (JACO: 15 cm/s)
  double angular_speed = 1.07;     // rad/s, in (0, 1.07]
  double linear_accel = 0.64;      // m/s^2, in (0, 0.64]
  double angular_accel = 4.0;      // rad/s^2, > 0
  double joint_limit_margin = 0.05;  // rad: commands towards a position limit slow down inside this
  double singular_slow = 0.012;    // smallest singular value of the 6x6 Jacobian (m) below which commands slow down
  double singular_stop = 0.004;    // ... and at which the arm stops, > 0 and < singular_slow
  // N, in [0, 1000], 0 = off: a motion pressing on something harder than this (the wrist
  // sensor's force) gives way: the command's part into the contact is dropped and the tip yields
  // out of it in proportion to the excess, so a blocked motion ends on its tracking error
  // instead of pushing on (jogs: bounded by their reference's lag).
  double contact_force_n = 40.0;
  // Compliance (docs/motion.md §5.7): a compliant motion (motion::Motion::compliant: the
  // feeding mode's scoop and regroup, meant to touch the plate) reaches down for the surface
  // under its path, at press_speed (m/s, in (0, 0.05]) and at most press_reach (m, in [0, 0.05])
  // below it, and rides it: while the wrist sensor's upward force passes press_force_n (N, in
  // [0, contact_force_n / 2]; any without a force limit) the reference rises to the tip instead
  // of pushing on. 0 = rigid.
  double press_force_n = 3.0;
  double press_reach = 0.015;
  double press_speed = 0.02;
  // Riding a surface, the horizontal force up to press_friction times the upward one is taken for
  // the surface's sliding friction (in [0, 2]): it holds the tool back, it is not a push into
  // something, so the within-tick force stop does not count it (docs/motion.md §5.7).
  double press_friction = 0.5;
};
Status validate(const ControlLimits& l, const std::string& prefix = "limits");

}  // namespace feedsim
