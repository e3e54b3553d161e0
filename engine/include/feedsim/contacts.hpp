// Contacts between named bodies (PhysicsWorld::trackContacts): who touches whom, when, where and
// how hard. Names: a robot link's URDF name ("spoon", "pusher", "tool_holder",
// "j2n6s300_link_6"), a static or dynamic body's name ("table"), or its contact group ("food", every food particle), and for a body made
// of regions the region after a slash ("plate/floor", "plate/wall", "plate/rim", "head/face",
// "head/mouth"). A pair is written with its names in ascending order. World frame, m, N, s.
//
// Forces are reported as a force sensor reports them (docs/report.md §Forces): a pair's force is
// its normal impulse summed over the physics steps of the last sensor period (PhysicsDef::
// sensor_period_s, the 10 ms control tick), divided by that period; an impact's impulse does not
// depend on the physics step, so neither does its force. The largest single-step impulse is kept
// beside it (N s).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace feedsim {

// Two bodies touching now: the deepest of their contact points.
struct Contact {
  std::string a, b;        // the pair, a < b
  Eigen::Vector3d point;   // contact point on a (world, m)
  Eigen::Vector3d normal;  // unit contact normal, pointing from b towards a (world)
  double depth = 0.0;      // penetration (m): > 0 overlapping, down to -0.1 mm for bodies just touching
  double force = 0.0;      // sensor-style normal force (N): the pair's normal impulses over the last sensor period / the period
  double impulse = 0.0;    // the pair's normal impulse in this step (N s), summed over its points
};

// A pair starts (begin) or stops (end) touching, at the end of a physics step.
struct ContactEvent {
  double t = 0.0;          // simulated time of the step's end (s)
  bool begin = true;       // true: began touching; false: ended
  Contact contact;         // begin: the contact then; end: its last state
};

// What a pair did over the whole run.
struct ContactPairSummary {
  std::string a, b;
  int count = 0;                 // times it began touching
  double first_t = 0.0;          // first begin (s)
  double last_t = 0.0;           // last step it touched (s)
  double duration_s = 0.0;       // total time touching (s), counted in physics steps
  double max_force_n = 0.0;      // largest sensor-style normal force (N), judged after every physics step
  double max_impulse_ns = 0.0;   // largest normal impulse in one physics step (N s)
  double max_penetration_m = 0.0;  // largest penetration (m)
};

// True when `name` matches `pattern`: '*' matches any run of characters (also '/'), '?' any
// one; a pattern without a slash also matches the regions below that name ("plate" matches
// "plate/floor"). Case-sensitive.
bool nameMatches(const std::string& pattern, const std::string& name);

}  // namespace feedsim
