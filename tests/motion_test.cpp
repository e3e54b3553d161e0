// The Cartesian controller executing the paper's motions in Bullet (issue: tool-frame motion):
// configuration independence of the scoop, the regroup arc, the limits in every trace, refusals
// before moving, pausing and resuming.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <tuple>

#include "feedsim/arm_interface.hpp"
#include "feedsim/controller.hpp"
#include "feedsim/feeding_motions.hpp"
#include "feedsim/kinematics.hpp"
#include "feedsim/scene_model.hpp"
#include "motion/approach_search.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The default scene in a fresh world, optionally with the plate moved, with a controller on the arm.
SceneModel defaultScene(const Eigen::Vector2d* plate_xy = nullptr) {
  SceneModel s = compileScene(loadSceneFile(defaultScenePath()).value()).value();
  if (plate_xy) s.def.plate.pose.xyz.head<2>() = *plate_xy;
  return s;
}

struct Bench {
  explicit Bench(const Eigen::Vector2d* plate_xy = nullptr) : scene(defaultScene(plate_xy)) {}
  SceneModel scene;
  PhysicsWorld world;
  SceneBodies bodies = populateWorld(scene, world).value();
  ArmController arm{world, bodies.robot, scene.arm, scene.def.arm.mount.transform()};
  std::vector<TraceRow> trace;

  Eigen::Vector3d plate() const { return scene.def.plate.pose.xyz; }
  Eigen::Vector3d mouth() const { return scene.def.mouthPose().translation(); }
  Eigen::Vector3d base() const { return scene.def.arm.mount.xyz; }
  // Ticks until the arm is idle (plus `extra` s), recording one row per tick.
  void runToEnd(double extra = 0.3, double limit = 60.0) {
    double idle = 0.0;
    while (idle < extra && arm.time() < limit) {
      trace.push_back(arm.traceRow());
      arm.tick();
      if (!arm.busy()) idle += arm.def().control_dt;
    }
    trace.push_back(arm.traceRow());
  }
  // Moves the tip to p (world, m) keeping its orientation, and returns its pose there.
  Eigen::Isometry3d tipTo(const Eigen::Vector3d& p) {
    Eigen::Isometry3d T = arm.tipPose();
    T.translation() = p;
    EXPECT_TRUE(test::ok(arm.run({arm.planMove("approach", T, 0.10).value()})));
    while (arm.busy() && arm.time() < 20) arm.tick();
    return T;
  }
  std::vector<const TraceRow*> rows(const std::string& state) const {
    std::vector<const TraceRow*> out;
    for (const auto& r : trace)
      if (r.state == state) out.push_back(&r);
    return out;
  }
};

// Largest tip speed and acceleration in a trace, by finite differences at the control rate.
void expectWithinLimits(const std::vector<TraceRow>& trace, const ControlLimits& lim, const std::string& what) {
  double vmax = 0.0, amax = 0.0;
  for (size_t i = 2; i < trace.size(); ++i) {
    const double dt1 = trace[i].t - trace[i - 1].t, dt0 = trace[i - 1].t - trace[i - 2].t;
    const Eigen::Vector3d v1 = (trace[i].tip.translation() - trace[i - 1].tip.translation()) / dt1;
    const Eigen::Vector3d v0 = (trace[i - 1].tip.translation() - trace[i - 2].tip.translation()) / dt0;
    vmax = std::max(vmax, v1.norm());
    amax = std::max(amax, (v1 - v0).norm() / dt1);
  }
  EXPECT_LE(vmax, lim.linear_speed) << what << ": tip speed (m/s)";
  EXPECT_LE(amax, lim.linear_accel) << what << ": tip acceleration (m/s^2)";
  EXPECT_GT(vmax, 0.01) << what << ": the arm moved";
}

// The executed scoop, from the trace: in its start frame C the tip follows y(z) within 1 mm, the
// spoon is level when the curve ends, and the lift goes straight up without turning.
void expectTheScoop(const Bench& b, const ScoopPlan& plan, const std::string& name) {
  // In the start frame C the executed tip path follows y(z).
  const Eigen::Isometry3d C = scoopFrame(plan);
  const motion::ToolCurve curve = motion::scoopCurve(plan.scoop);
  const auto scoop = b.rows("scoop"), lift = b.rows("lift");
  ASSERT_GT(scoop.size(), 50u) << name;
  ASSERT_FALSE(lift.empty()) << name;
  double worst = 0.0;
  for (const TraceRow* r : scoop) {
    const Eigen::Vector3d p = C.inverse() * r->tip.translation();
    const double z = std::clamp(p.z(), 0.0, curve.z_end);
    worst = std::max({worst, std::abs(p.y() - curve.y.value(z)), std::abs(p.x())});
  }
  EXPECT_LE(worst, 1e-3) << name << ": deviation from y(z) (m)";
  // Level when the scoop ends: the bowl's forward axis horizontal.
  const Eigen::Vector3d fwd = lift.front()->tip.linear().col(2);
  EXPECT_LE(std::abs(std::asin(fwd.z())), 1.0 * kDeg) << name << ": pitch at the end of the scoop";
  // Then the lift: vertical within 1 mm, orientation unchanged within 0.5 deg.
  const Eigen::Isometry3d& L0 = lift.front()->tip;
  for (const TraceRow* r : lift) {
    const Eigen::Vector3d d = r->tip.translation() - L0.translation();
    EXPECT_LE(std::hypot(d.x(), d.y()), 1e-3) << name << ": lift drift";
    EXPECT_LE(Eigen::AngleAxisd(L0.linear().transpose() * r->tip.linear()).angle(), 0.5 * kDeg) << name;
  }
  const Eigen::Vector3d rise = b.trace.back().tip.translation() - L0.translation();
  EXPECT_NEAR(rise.z(), plan.scoop.lift, 1e-3) << name;
}

struct ScoopCase {
  double x, y, heading_offset_deg;  // plate centre on the table; heading relative to the default
};

// The paper's central claim: the same tool-frame scoop from different plate positions and
// headings traces the same curve in its own start frame.
TEST(Motion, ScoopIsConfigurationIndependent) {
  const ScoopCase cases[] = {{0.50, -0.05, 0}, {0.45, -0.20, 0}, {0.55, 0.08, 0}, {0.40, 0.00, -20}, {0.60, -0.12, 30},
                             {0.48, 0.12, -40}};
  int done = 0;
  for (const ScoopCase& c : cases) {
    const Eigen::Vector2d plate_xy(c.x, c.y);
    Bench b(&plate_xy);
    ScoopPlan plan;
    // At the plate's centre, 3 mm above the floor at the lowest point: this test is about the
    // path, not the contact.
    plan.at = b.plate() + Eigen::Vector3d(0, 0, plan.scoop.depth + 0.003);
    plan.heading = Eigen::AngleAxisd(c.heading_offset_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                   defaultScoopHeading(plan.at, b.base(), b.mouth());
    auto motions = planScoop(b.arm, plan);
    ASSERT_TRUE(motions) << motions.error().message;
    Status s = b.arm.run(motions.value());
    ASSERT_TRUE(test::ok(s)) << "case (" << c.x << ", " << c.y << ", " << c.heading_offset_deg << "): " << s.error().message;
    b.runToEnd();
    ASSERT_FALSE(b.arm.stopReason()) << *b.arm.stopReason();
    const std::string name = "scoop at (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
    expectTheScoop(b, plan, name);
    expectWithinLimits(b.trace, b.arm.def().limits, name);
    ++done;
  }
  EXPECT_GE(done, 5);
}

// Headings at which the straight approach from home turns the spoon through orientations the
// 60-deg wrist cannot take (docs/motion.md §3.3): the approach goes to another configuration of
// the start pose, one that can follow the scoop and lift, and comes down straight to it.
TEST(Motion, AScoopTheStraightApproachCannotReachGoesThroughAnotherConfiguration) {
  for (double heading_deg : {-120.0, -90.0, -45.0}) {
    Bench b;
    ScoopPlan plan;
    plan.at = b.plate() + Eigen::Vector3d(0, 0, plan.scoop.depth + 0.003);
    plan.heading = Eigen::AngleAxisd(heading_deg * kDeg, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX();
    const std::string name = "heading " + std::to_string(heading_deg) + " deg";
    // The straight line alone is refused on the way.
    const Eigen::Isometry3d start =
        motion::curvePath(motion::scoopCurve(plan.scoop), scoopFrame(plan), Eigen::Matrix3d::Identity())->at(0.0).T;
    auto straight = b.arm.planMove("approach", start, plan.approach_speed);
    ASSERT_TRUE(straight) << name;
    EXPECT_FALSE(b.arm.follow({straight.value()}, b.arm.jointPositions()).ok()) << name << ": the straight approach";
    auto motions = planScoop(b.arm, plan);
    ASSERT_TRUE(motions) << name << ": " << motions.error().message;
    ASSERT_GE(motions->size(), 4u) << name << ": joint-space approach in 1-3 parts, the way down, scoop, lift";
    ASSERT_LE(motions->size(), 6u) << name;
    EXPECT_EQ((*motions)[motions->size() - 3].path->at(1.0).T.translation().z(), plan.at.z()) << name << ": down to the start";
    const double lowest = std::min(b.arm.tipPose().translation().z(), plan.at.z() + plan.via_height) - 0.01;
    ASSERT_TRUE(test::ok(b.arm.run(motions.value()))) << name;
    b.runToEnd();
    ASSERT_FALSE(b.arm.stopReason()) << name << ": " << *b.arm.stopReason();
    expectTheScoop(b, plan, name);
    expectWithinLimits(b.trace, b.arm.def().limits, name);
    const auto approach = b.rows("approach");
    ASSERT_FALSE(approach.empty());
    int low = 0;  // rows lower than the approach may go, other than straight above the start
    for (const TraceRow* r : approach)
      if (r->tip.translation().z() < lowest && (r->tip.translation() - plan.at).head<2>().norm() > 2e-3) ++low;
    EXPECT_EQ(low, 0) << name << ": the spoon comes down only straight above the start";
  }
}

TEST(Motion, AScoopHeadingNoConfigurationCanFollowIsRefusedSayingSo) {
  Bench b;
  const Eigen::Isometry3d before = b.arm.tipPose();
  ScoopPlan plan;
  plan.at = b.plate() + Eigen::Vector3d(0, 0, plan.scoop.depth + 0.003);
  plan.heading = -Eigen::Vector3d::UnitX();  // 180 deg: towards the arm's base
  auto motions = planScoop(b.arm, plan);
  ASSERT_FALSE(motions);
  const std::string& why = motions.error().message;
  EXPECT_NE(why.find("scoop at (0.500, -0.050,"), std::string::npos) << why;
  EXPECT_NE(why.find("180 deg"), std::string::npos) << why;
  EXPECT_NE(why.find("starts found no configuration of the arm that puts the spoon at the start pose"), std::string::npos) << why;
  EXPECT_NE(why.find("through another configuration: "), std::string::npos) << why;
  EXPECT_FALSE(b.arm.busy());
  for (int k = 0; k < 50; ++k) b.arm.tick();
  EXPECT_LT((b.arm.tipPose().translation() - before.translation()).norm(), 1e-4) << "no motion";
}

// The largest distance of the rows' tips from the regroup's circle, radially or in height (m).
double offCircle(const std::vector<const TraceRow*>& rows, const RegroupPlan& plan) {
  double worst = 0.0;
  for (const TraceRow* r : rows) {
    const Eigen::Vector3d d = r->tip.translation() - plan.centre;
    worst = std::max({worst, std::abs(std::hypot(d.x(), d.y()) - plan.regroup.radius), std::abs(d.z())});
  }
  return worst;
}

TEST(Motion, RegroupArcFollowsTheCircleAndLastsPiROverV) {
  for (bool left : {true, false}) {
    Bench b;
    RegroupPlan plan;
    plan.regroup.radius = 0.07;  // the 5 cm blade reaches 9.5 cm: inside the 10.5 cm plate
    plan.regroup.speed = 0.05;
    plan.centre = b.plate() + Eigen::Vector3d(0, 0, 0.002);
    plan.phi0 = plateBottomAngle(plan.centre, b.mouth());
    plan.regroup.direction = regroupDirection(plan.centre, b.mouth(), left);
    auto motions = planRegroup(b.arm, plan);
    ASSERT_TRUE(motions) << motions.error().message;
    Status s = b.arm.run(motions.value());
    ASSERT_TRUE(test::ok(s)) << s.error().message;
    b.runToEnd();
    ASSERT_FALSE(b.arm.stopReason()) << *b.arm.stopReason();
    const auto arc = b.rows("regroup");
    ASSERT_GT(arc.size(), 100u);
    EXPECT_LE(offCircle(arc, plan), 2e-3) << (left ? "left" : "right") << ": distance from the circle (m)";
    const double duration = arc.back()->t - arc.front()->t + b.arm.def().control_dt;
    EXPECT_NEAR(duration, M_PI * 0.07 / 0.05, 0.02 * M_PI * 0.07 / 0.05) << "eq. 10";
    // It swept the requested half: the middle of the arc is on the user's left or right.
    const Eigen::Vector3d mid = arc[arc.size() / 2]->tip.translation() - plan.centre;
    const Eigen::Vector3d toward_user = (b.mouth() - plan.centre).cwiseProduct(Eigen::Vector3d(1, 1, 0)).normalized();
    const Eigen::Vector3d users_left = Eigen::Vector3d::UnitZ().cross(-toward_user);
    EXPECT_EQ(mid.dot(users_left) > 0.0, left);
    // The tool yawed by pi: the pusher's x axis reversed.
    EXPECT_LT(arc.front()->tip.linear().col(0).dot(arc.back()->tip.linear().col(0)), -0.99);
    expectWithinLimits(b.trace, b.arm.def().limits, left ? "regroup left" : "regroup right");
  }
}

// Gather's regrouping sequence is planned whole (issue 16 §1): the second arc is planned from the
// configuration the first ends in, and when it cannot be followed the sequence is refused before
// anything moves. Before, each arc was planned when the one before it had run, so an arc refused
// after the first had run left the regroup neither done nor refused.
TEST(Motion, RegroupArcsArePlannedWholeBeforeAnythingMoves) {
  Bench b;
  auto arcOn = [&](bool left, const Eigen::Vector3d& centre) {
    RegroupPlan plan;
    plan.regroup.radius = 0.07;
    plan.centre = centre;
    plan.phi0 = plateBottomAngle(plan.centre, b.mouth());
    plan.regroup.direction = regroupDirection(plan.centre, b.mouth(), left);
    return plan;
  };
  const Eigen::Vector3d centre = b.plate() + Eigen::Vector3d(0, 0, 0.002);
  const RegroupPlan left = arcOn(true, centre), right = arcOn(false, centre);
  // The pair: the first arc's motions, then the second's planned from where the first ends.
  auto first = planRegroup(b.arm, left);
  ASSERT_TRUE(first) << first.error().message;
  auto first_end = b.arm.follow(first.value(), b.arm.jointPositions());
  ASSERT_TRUE(first_end) << first_end.error().message;
  auto second = planRegroup(b.arm, right, first_end.value());
  ASSERT_TRUE(second) << second.error().message;
  auto both = planRegroups(b.arm, {left, right});
  ASSERT_TRUE(both) << both.error().message;
  ASSERT_EQ(both.value().size(), first.value().size() + second.value().size());
  // The second arc's approach starts where the first arc's lift ends.
  const motion::Motion& lift = both.value()[first.value().size() - 1];
  const motion::Motion& next = both.value()[first.value().size()];
  EXPECT_EQ(lift.state, "lift");
  EXPECT_LT((lift.path->at(lift.path->length()).T.translation() - next.path->at(0.0).T.translation()).norm(), 1e-4);
  SimArm sim(b.arm);
  ASSERT_TRUE(test::ok(sim.regroup({left, right})));
  b.runToEnd();
  ASSERT_FALSE(b.arm.stopReason()) << *b.arm.stopReason();
  EXPECT_GT(b.rows("regroup").size(), 200u) << "both arcs ran";

  // A second arc out of the arm's reach (its centre 1.5 m away): refused whole, naming the arc,
  // and nothing is queued; the first alone still plans.
  Bench c;
  const RegroupPlan far = arcOn(false, centre + Eigen::Vector3d(1.5, 0, 0));
  SimArm arm(c.arm);
  const Status refused = arm.regroup({left, far});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("arc 2 of 2: "), std::string::npos) << refused.error().message;
  EXPECT_FALSE(c.arm.busy()) << "nothing moves";
  EXPECT_TRUE(planRegroups(c.arm, {left}).ok());
  EXPECT_FALSE(planRegroups(c.arm, {}).ok());
}

// user.regroup_sweep_to: after the arc the pusher lifts, comes down behind the pile past the
// arc's end with the blade facing the centre, pushes straight in to the given radius, and lifts.
// A regroup arc that starts where the straight approach from home cannot lead into it (30 deg
// about the plate centre from +x: the straight line, or the arc after it, leaves the wrist's
// reach): the pusher goes through another configuration and the arc is the same circle.
TEST(Motion, ARegroupTheStraightApproachCannotLeadIntoGoesThroughAnotherConfiguration) {
  Bench b;
  RegroupPlan plan;
  plan.regroup.radius = 0.07;
  plan.centre = b.plate() + Eigen::Vector3d(0, 0, 0.002);
  plan.phi0 = 30.0 * kDeg;
  const Eigen::Isometry3d start = motion::arcPath(plan.centre, 0.07, plan.phi0, plan.regroup.direction)->at(0.0).T;
  Eigen::Isometry3d above = start;
  above.translation().z() += plan.approach_height;
  auto arc = motion::makeTimedMotion("regroup", "pusher",
                                     std::shared_ptr<const motion::Path>(motion::arcPath(plan.centre, 0.07, plan.phi0, plan.regroup.direction)),
                                     motion::regroupDuration(plan.regroup), motion::MotionLimits{});
  ASSERT_TRUE(arc);
  ASSERT_TRUE(test::ok(b.arm.setTool("pusher")));
  auto to_above = b.arm.planMove("approach", above, plan.approach_speed);
  ASSERT_TRUE(to_above);
  motion::Motion way_down = motion::makeMotion("approach", "pusher", motion::linePath(above, start), 0.05, motion::MotionLimits{});
  EXPECT_FALSE(b.arm.follow({to_above.value(), way_down, arc.value()}, b.arm.jointPositions()).ok()) << "the straight way";
  auto motions = planRegroup(b.arm, plan);
  ASSERT_TRUE(motions) << motions.error().message;
  ASSERT_TRUE(test::ok(b.arm.run(motions.value())));
  b.runToEnd();
  ASSERT_FALSE(b.arm.stopReason()) << *b.arm.stopReason();
  const auto rows = b.rows("regroup");
  ASSERT_GT(rows.size(), 100u);
  EXPECT_LE(offCircle(rows, plan), 2e-3) << "distance from the circle (m)";
  expectWithinLimits(b.trace, b.arm.def().limits, "regroup through another configuration");
}

// What an approach must do first (planRegroup's straight rise off the plate) is kept: the
// search starts where it ends.
TEST(Motion, AnApproachThroughAnotherConfigurationKeepsWhatMustComeFirst) {
  Bench b;
  ASSERT_TRUE(test::ok(b.arm.setTool("pusher")));
  const Eigen::Vector3d centre = b.plate() + Eigen::Vector3d(0, 0, 0.002);
  auto arc_path = std::shared_ptr<const motion::Path>(motion::arcPath(centre, 0.07, 30.0 * kDeg, +1));
  auto arc = motion::makeTimedMotion("regroup", "pusher", arc_path, M_PI * 0.07 / 0.05, motion::MotionLimits{});
  ASSERT_TRUE(arc);
  const Eigen::Isometry3d from = b.arm.tipPose();
  Eigen::Isometry3d up = from;
  up.translation().z() += 0.03;
  ApproachRequest r{"pusher", arc_path->at(0.0).T, {arc.value()},
                    {motion::makeMotion("approach", "pusher", motion::linePath(from, up), 0.05, motion::MotionLimits{})}};
  r.via_height = 0.05;
  auto plan = approachInAnotherConfiguration(b.arm, r, motion::MotionLimits{});
  ASSERT_TRUE(plan) << plan.error().message;
  ASSERT_GE(plan->size(), 3u) << "the rise, 1-3 joint-space parts, the way down";
  EXPECT_EQ(plan->front().path, r.before.front().path) << "the rise first";
  EXPECT_LE((plan->back().path->at(1.0).T.translation() - arc_path->at(0.0).T.translation()).norm(), 1e-9) << "down to the start";
  std::vector<motion::Motion> all = plan.value();
  all.push_back(arc.value());
  ASSERT_TRUE(test::ok(b.arm.run(all)));
  b.runToEnd();
  ASSERT_FALSE(b.arm.stopReason()) << *b.arm.stopReason();
  RegroupPlan circle;
  circle.centre = centre;
  circle.regroup.radius = 0.07;
  EXPECT_LE(offCircle(b.rows("regroup"), circle), 2e-3);
  // Where the rise ends (its planned duration, give or take the time scaling), the pusher is
  // 3 cm straight above where it started.
  const auto risen = std::find_if(b.trace.begin(), b.trace.end(), [&](const TraceRow& row) {
    return row.tip.translation().z() >= from.translation().z() + 0.03 - 5e-4;
  });
  ASSERT_NE(risen, b.trace.end());
  EXPECT_LE((risen->tip.translation() - from.translation()).head<2>().norm(), 1e-3) << "straight up";
  EXPECT_LE(risen->t, plan->front().duration() + 0.2) << "first";
}

TEST(Motion, RegroupSweepPushesThePileAtTheArcsEndIntoTheCentre) {
  for (bool left : {true, false}) {
    Bench b;
    RegroupPlan plan;
    plan.blade_angle = left ? 0.0 : M_PI / 4.0;  // user.regroup_blade_angle_deg
    plan.regroup.radius = 0.07;
    plan.centre = b.plate() + Eigen::Vector3d(0, 0, 0.002);
    plan.phi0 = plateBottomAngle(plan.centre, b.mouth());
    plan.regroup.direction = regroupDirection(plan.centre, b.mouth(), left);
    plan.sweep_to = 0.02;
    plan.sweep_from = 0.09;
    auto motions = planRegroup(b.arm, plan);
    ASSERT_TRUE(motions) << motions.error().message;
    std::vector<std::string> states;
    for (const auto& m : motions.value()) states.push_back(m.state);
    EXPECT_EQ(states, (std::vector<std::string>{"approach", "approach", "regroup", "lift", "over", "down", "sweep", "lift"}));
    Status s = b.arm.run(motions.value());
    ASSERT_TRUE(test::ok(s)) << s.error().message;
    b.runToEnd();
    ASSERT_FALSE(b.arm.stopReason()) << *b.arm.stopReason();
    const auto arc = b.rows("regroup"), sweep = b.rows("sweep");
    ASSERT_GT(sweep.size(), 50u);
    // On the arc the blade (along tip y, its inner end towards the centre) is turned by the
    // blade angle from the radius, its outer end ahead in the direction of motion.
    for (const TraceRow* r : arc) {
      const Eigen::Vector3d d = r->tip.translation() - plan.centre;
      const Eigen::Vector3d inward = -Eigen::Vector3d(d.x(), d.y(), 0.0).normalized();
      const Eigen::Vector3d y = r->tip.linear().col(1);
      EXPECT_NEAR(std::acos(std::clamp(y.dot(inward), -1.0, 1.0)), plan.blade_angle, 1.0 * kDeg);
      const Eigen::Vector3d ahead = plan.regroup.direction * Eigen::Vector3d::UnitZ().cross(-inward);
      if (plan.blade_angle > 0.0) {
        EXPECT_GT(-y.dot(ahead), 0.5) << "the outer end (-y) leads";
      }
    }
    // The sweep runs in along the radius sweep_lead (2.5 cm) past the arc's end, 2 mm above the
    // floor, from sweep_from to sweep_to, with the blade facing the centre (its normal, tip x,
    // along the radius).
    const Eigen::Vector3d arc_end = arc.back()->tip.translation() - plan.centre;
    const Eigen::Vector3d first = sweep.front()->tip.translation() - plan.centre;
    const double lead = std::atan2(arc_end.cross(first).z(), arc_end.dot(first)) * plan.regroup.direction;
    EXPECT_NEAR(lead, plan.sweep_lead / plan.regroup.radius, 0.03) << "rad past the arc's end, in its direction";
    EXPECT_NEAR(std::hypot(first.x(), first.y()), 0.09, 2e-3);
    const Eigen::Vector3d out = Eigen::Vector3d(first.x(), first.y(), 0.0).normalized();
    for (const TraceRow* r : sweep) {
      const Eigen::Vector3d d = r->tip.translation() - plan.centre;
      EXPECT_LE((d - d.dot(out) * out).norm(), 2e-3) << "off the radius";
      EXPECT_LE(std::abs(d.z()), 2e-3) << "height";
      EXPECT_GT(std::abs(r->tip.linear().col(0).dot(out)), 0.99) << "the blade faces the centre";
    }
    const Eigen::Vector3d end = sweep.back()->tip.translation() - plan.centre;
    EXPECT_NEAR(std::hypot(end.x(), end.y()), 0.02, 2e-3);
    expectWithinLimits(b.trace, b.arm.def().limits, left ? "sweep left" : "sweep right");
  }
  Bench b;
  RegroupPlan bad;
  bad.regroup.radius = 0.07;
  bad.sweep_to = 0.1;
  auto refused = planRegroup(b.arm, bad);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "regroup.sweep_to must be < regroup.sweep_from (m)");
}

// From low over the plate (the spoon at a scoop's start, as after a go-back) the regroup's
// approach first rises straight up until both tips are approach_height above the arc.
TEST(Motion, RegroupApproachRisesFirstFromLowOverThePlate) {
  Bench b;
  ScoopPlan scoop;
  scoop.at = b.plate() + Eigen::Vector3d(0.04, 0.0, scoop.scoop.depth + 0.003);
  scoop.heading = defaultScoopHeading(scoop.at, b.base(), b.mouth());
  scoop.approach_only = true;
  auto to_target = planScoop(b.arm, scoop);
  ASSERT_TRUE(to_target) << to_target.error().message;
  ASSERT_TRUE(test::ok(b.arm.run(to_target.value())));
  b.runToEnd();
  RegroupPlan plan;
  plan.regroup.radius = 0.07;
  plan.centre = b.plate() + Eigen::Vector3d(0, 0, 0.002);
  plan.phi0 = plateBottomAngle(plan.centre, b.mouth());
  plan.regroup.direction = regroupDirection(plan.centre, b.mouth(), true);
  plan.approach_only = true;
  auto motions = planRegroup(b.arm, plan);
  ASSERT_TRUE(motions) << motions.error().message;
  ASSERT_EQ(motions.value().size(), 3u) << "rise, over, down";
  const motion::Path& rise = *motions.value().front().path;
  const Eigen::Isometry3d T0 = rise.at(0.0).T, T1 = rise.at(rise.length()).T;
  const Eigen::Vector3d d = T1.translation() - T0.translation();
  EXPECT_LE(std::hypot(d.x(), d.y()), 1e-9) << "straight up";
  EXPECT_LE(Eigen::AngleAxisd(T0.linear().transpose() * T1.linear()).angle(), 1e-9) << "no turn while rising";
  const double spoon_z = b.arm.toolTipPose("spoon").value().translation().z();
  EXPECT_NEAR(std::min(spoon_z, T0.translation().z()) + d.z(), plan.centre.z() + plan.approach_height, 1e-6);
}

TEST(Motion, OutOfReachIsRefusedBeforeAnythingMoves) {
  Bench b;
  const Eigen::Isometry3d before = b.arm.tipPose();
  ScoopPlan plan;
  plan.at = Eigen::Vector3d(1.4, 0.3, 0.76);  // beyond the arm's reach
  plan.heading = Eigen::Vector3d::UnitX();
  auto motions = planScoop(b.arm, plan);  // refused when planned: every plan is checked whole
  ASSERT_FALSE(motions);
  const std::string& why = motions.error().message;
  EXPECT_NE(why.find("motion 'approach' refused: out of reach at"), std::string::npos) << why;
  EXPECT_NE(why.find("starts found no configuration of the arm that puts the spoon at the start pose"), std::string::npos) << why;
  // run() refuses the same straight line on its own.
  Eigen::Isometry3d goal = b.arm.tipPose();
  goal.translation() = plan.at;
  auto line = b.arm.planMove("approach", goal, 0.1);
  ASSERT_TRUE(line);
  EXPECT_FALSE(test::ok(b.arm.run({line.value()})));
  EXPECT_FALSE(b.arm.busy());
  for (int k = 0; k < 100; ++k) b.arm.tick();
  EXPECT_LT((b.arm.tipPose().translation() - before.translation()).norm(), 1e-4) << "no motion";
}

// Keep-out regions (ArmController::setKeepOut, the user's head in a session): a straight move
// whose tools pass through one is refused before anything moves, saying which point and where;
// the same move is accepted without the region, and a move whose spoon tip ends inside it (the
// mouth) is accepted with it.
TEST(Motion, AMoveThroughAKeepOutRegionIsRefusedAndOneEndingInsideIsNot) {
  Bench b;
  const Eigen::Isometry3d from = b.arm.tipPose();
  Eigen::Isometry3d goal = from;
  goal.translation() += Eigen::Vector3d(0.0, 0.20, 0.0);
  ArmController::KeepOut region;
  region.name = "test region";
  region.T_world_region = Eigen::Translation3d(from.translation() + Eigen::Vector3d(0.0, 0.10, 0.0)) * Eigen::Isometry3d::Identity();
  region.semi_axes = Eigen::Vector3d::Constant(0.03);
  auto through = b.arm.planMove("move", goal, 0.1);
  ASSERT_TRUE(through);
  ASSERT_TRUE(b.arm.follow({through.value()}, b.arm.jointPositions())) << "without the region the move can be followed";
  b.arm.setKeepOut({region});
  const Status refused = b.arm.run({through.value()});
  ASSERT_FALSE(refused.ok()) << "the spoon tip would pass through the region";
  EXPECT_NE(refused.error().message.find("spoon_tip would come into the test region"), std::string::npos) << refused.error().message;
  EXPECT_FALSE(b.arm.busy());
  // The region around the goal instead: the spoon tip ends inside it, the rest of the tools
  // stay outside; accepted.
  region.T_world_region = Eigen::Translation3d(goal.translation()) * Eigen::Isometry3d::Identity();
  region.semi_axes = Eigen::Vector3d::Constant(0.015);
  b.arm.setKeepOut({region});
  EXPECT_TRUE(test::ok(b.arm.run({through.value()}))) << "the active tip may end inside (the spoon into the mouth)";
}

// A keep-out region with its surface (the head mesh, in a session): a tool point already inside
// the ellipsoid may not pass nearer to the surface than 1 cm and than at either end, even where
// its depth in the ellipsoid never grows (the pusher slid along the face from beside the mouth:
// 73 N on the face, a safety stop, 2026-12-24 in the workspace sweep). Here the spoon tip moves
// 20 cm straight towards the ellipsoid's centre (its depth falls all the way) past a small square
// of surface 3 mm to its side: refused; with the square 3 cm aside: accepted.
TEST(Motion, AMovePassingNearAKeepOutsSurfaceIsRefused) {
  Bench b;
  const Eigen::Isometry3d from = b.arm.tipPose();
  Eigen::Isometry3d goal = from;
  goal.translation() += Eigen::Vector3d(0.0, 0.20, 0.0);
  auto move = b.arm.planMove("move", goal, 0.1);
  ASSERT_TRUE(move);
  auto square = [&](double aside) {
    geom::TriMesh m;
    const Eigen::Vector3d c = from.translation() + Eigen::Vector3d(aside, 0.10, 0.0);
    for (const auto& [dy, dz] : {std::pair{-0.01, -0.01}, {0.01, -0.01}, {0.01, 0.01}, {-0.01, 0.01}})
      m.vertices.push_back(c + Eigen::Vector3d(0.0, dy, dz));
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return std::make_shared<const geom::SurfaceDistance>(m);
  };
  ArmController::KeepOut region;
  region.name = "test region";
  region.T_world_region = Eigen::Translation3d(from.translation() + Eigen::Vector3d(0.0, 0.5, 0.0)) * Eigen::Isometry3d::Identity();
  region.semi_axes = Eigen::Vector3d::Constant(0.6);
  b.arm.setKeepOut({region});
  ASSERT_TRUE(b.arm.follow({move.value()}, b.arm.jointPositions())) << "the ellipsoid alone: its depth never grows";
  region.surface = square(0.003);
  b.arm.setKeepOut({region});
  const Status refused = b.arm.run({move.value()});
  ASSERT_FALSE(refused.ok()) << "the spoon tip passes 3 mm from the surface";
  EXPECT_NE(refused.error().message.find("would come within"), std::string::npos) << refused.error().message;
  EXPECT_NE(refused.error().message.find("mm of the test region (nearer than at either end of the motion, and than 10 mm)"),
            std::string::npos)
      << refused.error().message;
  EXPECT_FALSE(b.arm.busy());
  region.surface = square(0.03);
  b.arm.setKeepOut({region});
  EXPECT_TRUE(test::ok(b.arm.run({move.value()}))) << "3 cm aside";
}

TEST(Motion, SingularConfigurationIsRefusedWithNoMotion) {
  Bench b;
  Eigen::VectorXd straight(6);
  straight << 0.0, M_PI, M_PI, 0.0, 0.0, 0.0;  // arm straight up: rank-deficient Jacobian
  b.world.setJointPositions(b.bodies.robot, straight);
  ArmController arm(b.world, b.bodies.robot, b.scene.arm, b.scene.def.arm.mount.transform());
  EXPECT_LT(arm.smallestSingularValue(), 1e-6);
  Eigen::Isometry3d goal = arm.tipPose();
  goal.translation() += Eigen::Vector3d(0.05, 0.0, -0.05);
  auto move = arm.planMove("approach", goal, 0.1);
  ASSERT_TRUE(move);
  const Status s = arm.run({move.value()});
  ASSERT_FALSE(test::ok(s));
  EXPECT_NE(s.error().message.find("the arm is at a singular configuration (smallest singular value"), std::string::npos)
      << s.error().message;
  const Eigen::Vector3d before = arm.tipPose().translation();
  for (int k = 0; k < 100; ++k) arm.tick();
  EXPECT_LT((arm.tipPose().translation() - before).norm(), 1e-4);
}

// A move of 12 cm, run through once, and once paused half-way for a second.
struct PausedMove {
  Bench b;
  Eigen::Isometry3d goal;
  explicit PausedMove(double pause_at, double pause_for) {
    goal = b.arm.tipPose();
    goal.translation() += Eigen::Vector3d(0.0, 0.12, 0.0);
    const Status s = b.arm.run({b.arm.planMove("approach", goal, 0.10).value()});
    EXPECT_TRUE(test::ok(s));
    while (b.arm.busy() && b.arm.time() < 20.0) {
      if (pause_at > 0.0 && b.arm.time() >= pause_at && b.arm.time() < pause_at + pause_for) b.arm.pause();
      else b.arm.resume();
      b.trace.push_back(b.arm.traceRow());
      b.arm.tick();
    }
    b.runToEnd(0.2);
  }
};

TEST(Motion, PauseStopsWithinTheAccelerationLimitAndResumeFinishesTheSamePath) {
  PausedMove plain(0.0, 0.0), paused(0.8, 1.0);
  const auto& tr = paused.b.trace;
  const double dt = paused.b.arm.def().control_dt, a = paused.b.arm.def().limits.linear_accel;
  // Speed when the pause started, and where the tip came to rest.
  size_t k0 = 0;
  while (k0 < tr.size() && tr[k0].t < 0.8) ++k0;
  ASSERT_GT(k0, 1u);
  const double v0 = (tr[k0].tip.translation() - tr[k0 - 1].tip.translation()).norm() / dt;
  EXPECT_GT(v0, 0.05) << "moving when paused";
  size_t k1 = k0;
  while (k1 + 1 < tr.size() && tr[k1 + 1].t < 1.75) ++k1;
  const double v_held = (tr[k1].tip.translation() - tr[k1 - 1].tip.translation()).norm() / dt;
  EXPECT_LT(v_held, 1e-3) << "tip speed while paused (m/s)";
  const double travelled = (tr[k1].tip.translation() - tr[k0].tip.translation()).norm();
  EXPECT_LE(travelled, v0 * v0 / (2 * a) / 0.9 + 2e-3) << "stopping distance (m)";
  // Resumed, it ends where the uninterrupted move ends.
  EXPECT_LT((paused.b.trace.back().tip.translation() - plain.b.trace.back().tip.translation()).norm(), 5e-4);
  EXPECT_LT((paused.b.trace.back().tip.translation() - paused.goal.translation()).norm(), 5e-4);
  expectWithinLimits(paused.b.trace, paused.b.arm.def().limits, "paused move");
}

// The safety monitor's reaction within a tick (ArmController::setStepWatch): a watch that fires
// in the first physics step of a tick (of three at 3⅓ ms) brakes the arm there - the motion cleared, no
// acceleration-limited ramp; the tip still travels the next step and stops in the one after, as
// with any new target (2/3 of the tick's travel instead of all of it) - where a stop() at the
// tick's end decelerates at 0.64 m/s^2 for ~0.15 s more.
TEST(Motion, AStepWatchBrakesTheArmInTheStepItFires) {
  auto moving = [](Bench& b) {
    Eigen::Isometry3d goal = b.arm.tipPose();
    goal.translation() += Eigen::Vector3d(0.0, 0.12, 0.0);
    ASSERT_TRUE(test::ok(b.arm.run({b.arm.planMove("approach", goal, 0.10).value()})));
    while (b.arm.time() < 0.8) b.arm.tick();  // at its 0.1 m/s cruise
  };
  Bench braked, stopped;
  moving(braked);
  moving(stopped);
  const Eigen::Vector3d p0 = braked.arm.tipPose().translation();
  ASSERT_LT((p0 - stopped.arm.tipPose().translation()).norm(), 1e-12) << "the same run";
  int calls = 0;
  braked.arm.setStepWatch([&] { return ++calls == 1; });
  braked.arm.tick();
  EXPECT_EQ(calls, 1) << "called after each physics step until it fires";
  EXPECT_FALSE(braked.arm.busy()) << "the motion is cleared";
  ASSERT_TRUE(braked.arm.stopReason().has_value());
  EXPECT_EQ(*braked.arm.stopReason(), "protective stop");
  const Eigen::Vector3d p1 = braked.arm.tipPose().translation();
  stopped.arm.tick();
  stopped.arm.stop("at the tick's end");
  const Eigen::Vector3d q1 = stopped.arm.tipPose().translation();
  EXPECT_LT((p1 - p0).norm(), 0.8 * (q1 - p0).norm()) << "braked from the first step on: less travel in the tick";
  braked.arm.setStepWatch({});
  double after_brake = 0.0, after_stop = 0.0;  // the farthest each tip gets in the next 0.3 s (m)
  for (int k = 0; k < 30; ++k) {
    braked.arm.tick();
    stopped.arm.tick();
    after_brake = std::max(after_brake, (braked.arm.tipPose().translation() - p1).norm());
    after_stop = std::max(after_stop, (stopped.arm.tipPose().translation() - q1).norm());
  }
  const double v0 = (q1 - p0).norm() / stopped.arm.def().control_dt;
  EXPECT_GT(v0, 0.05) << "moving (m/s)";
  EXPECT_GT(after_stop, 0.5 * v0 * v0 / (2 * stopped.arm.def().limits.linear_accel)) << "the ramped stop travels on: ~v^2 / 2a";
  EXPECT_LT(after_brake, 0.2 * after_stop) << "braked: at rest at once (m travelled in the next 0.3 s)";
}

// An arm with the force limit at limit_n (N; 0 = off), sensor-style forces on, its spoon tip
// 3 cm above the table beside the plate.
std::unique_ptr<ArmController> armAboveTheTable(Bench& b, double limit_n) {
  b.world.trackContacts(true);  // sensor-style forces (docs/report.md)
  ControllerDef def = controllerDef(b.scene.def);
  def.limits.contact_force_n = limit_n;
  auto arm = std::make_unique<ArmController>(b.world, b.bodies.robot, b.scene.arm, b.scene.def.arm.mount.transform(), def);
  Eigen::Isometry3d above = arm->tipPose();
  above.translation() = Eigen::Vector3d(0.50, -0.24, b.scene.def.table.top.xyz.z() + 0.03);
  EXPECT_TRUE(test::ok(arm->run({arm->planMove("approach", above, 0.10).value()})));
  while (arm->busy() && arm->time() < 20) arm->tick();
  return arm;
}

// The force limit (limits.contact_force_n): a motion driving the spoon 4 cm into the rigid table
// at 5 cm/s. Without the limit the velocity motors push on at their saturation; with it the tip
// gives way near the limit; either way the motion ends on its tracking error, 10 mm behind.
TEST(Motion, TheForceLimitBoundsAPushOnTheTable) {
  struct Push {
    double peak = 0.0;  // the wrist sensor's largest force (N)
    std::string stop, limit;
  };
  auto push = [](double limit_n) {
    Bench b;
    const std::unique_ptr<ArmController> owned = armAboveTheTable(b, limit_n);
    ArmController& arm = *owned;
    const double table_z = b.scene.def.table.top.xyz.z();
    Eigen::Isometry3d into = arm.tipPose();
    into.translation().z() = table_z - 0.04;
    auto m = arm.planMove("approach", into, 0.05);
    EXPECT_TRUE(m) << (m ? "" : m.error().message);
    EXPECT_TRUE(test::ok(arm.run({m.value()})));
    Push out;
    const double t0 = arm.time();
    while (arm.time() < t0 + 3.0) {
      arm.tick();
      const double f = arm.traceRow().wrench.force.norm();
      out.peak = std::max(out.peak, f);
      if (out.limit.empty() && arm.lastLimit().find("force limit") != std::string::npos) out.limit = arm.lastLimit();
    }
    out.stop = arm.stopReason().value_or("");
    return out;
  };
  const Push off = push(0.0), on = push(40.0), low = push(15.0);
  EXPECT_GT(off.peak, 1.3 * low.peak) << "without the limit the push rises to the motors' saturation (N)";
  EXPECT_LT(on.peak, 40.0) << "with it the push stops within the limit";
  EXPECT_LT(low.peak, 15.0) << "whatever the limit";
  EXPECT_NE(on.limit.find("force limit: "), std::string::npos) << "lastLimit() says so";
  EXPECT_NE(on.stop.find("tracking error"), std::string::npos) << "the blocked motion ends on its tracking error: " << on.stop;
  std::printf("push on the table: off peak %.1f N (%s); on peak %.1f N (%s)\n", off.peak, off.stop.c_str(), on.peak, on.stop.c_str());
}

// The force limit bounds a jog too (issue 16 §3): the spoon jogged down onto the rigid table at
// the jog speed and held there for 3 s. Without the limit the velocity motors push at their
// saturation; with it the joints stop within the tick where the push passes half the limit, so
// the sensor's force stays within it, whatever the limit; the spoon rests on the table, not in
// it, and the keys released, the arm no longer presses.
TEST(Motion, TheForceLimitBoundsAJogIntoTheTable) {
  struct Jog {
    double peak = 0.0;  // the wrist sensor's largest force (N)
    double lowest = 1.0;  // the spoon tip's lowest height (m)
    double after = 0.0;   // the largest force in the second after the release (N)
    bool said = false;    // lastLimit() named the force limit
  };
  auto jog = [](double limit_n) {
    Bench b;
    const std::unique_ptr<ArmController> owned = armAboveTheTable(b, limit_n);
    ArmController& arm = *owned;
    const double table_z = b.scene.def.table.top.xyz.z();
    Jog out;
    const Twist down{Eigen::Vector3d(0, 0, -0.05), Eigen::Vector3d::Zero()};
    for (int k = 0; k < 400; ++k) {
      arm.commandTwist(down, TwistFrame::World);
      arm.tick();
      out.peak = std::max(out.peak, arm.traceRow().wrench.force.norm());
      out.lowest = std::min(out.lowest, arm.tipPose().translation().z() - table_z);
      out.said = out.said || arm.lastLimit().find("force limit: ") != std::string::npos;
    }
    for (int k = 0; k < 200; ++k) {
      arm.commandTwist(Twist{}, TwistFrame::World);
      arm.tick();
      if (k >= 100) out.after = std::max(out.after, arm.traceRow().wrench.force.norm());
    }
    return out;
  };
  const Jog off = jog(0.0);
  double low_peak = 0.0;  // the peak under the lower limit, below the motors' saturation at any step
  for (double limit : {40.0, 15.0}) {
    const Jog on = jog(limit);
    low_peak = on.peak;
    EXPECT_LT(on.peak, limit) << "the jog's push stays within the limit of " << limit << " N";
    EXPECT_GT(on.peak, 0.2 * limit) << "and it does press: the table holds the jog back";
    EXPECT_TRUE(on.said) << "lastLimit() names the force limit";
    EXPECT_GT(on.lowest, -0.002) << "on the table, not through it (m below its top)";
    EXPECT_LT(on.after, 2.0) << "released, the arm no longer presses (N)";
    std::printf("jog onto the table: off peak %.1f N; limit %.0f N: peak %.1f N\n", off.peak, limit, on.peak);
  }
  EXPECT_GT(off.peak, 1.3 * low_peak) << "without the limit the jog pushes at the motors' saturation (N)";
}

// Compliance (limits.press_*, docs/motion.md §5.7, issue 16 §3): a compliant motion planned
// across the rigid table at a height the spoon misses (a surface recorded too high) reaches down
// and rides the table to its end, pressing no harder than the force limit; planned into the table
// (recorded too low) it rides it too instead of ending on its tracking error. A rigid motion
// passes over in the first case and stops in the second; a compliant one planned farther above
// than press_reach never gets there; paused, it does not reach down either.
TEST(Motion, ACompliantMotionReachesForTheSurfaceUnderItAndRidesIt) {
  struct Ride {
    double lowest = 1.0;  // the spoon's lowest point over the table top, from the tip's height (m)
    double peak = 0.0;    // the wrist sensor's largest force (N)
    double touching = 0.0;  // s with a force over 1 N
    std::string stop;
    double travelled = 0.0;  // m along the way
  };
  constexpr double kLimit = 20.0;
  auto ride = [&](double planned_above, bool compliant, bool pause_first = false) {
    Bench b;
    const std::unique_ptr<ArmController> owned = armAboveTheTable(b, kLimit);
    ArmController& arm = *owned;
    const double table_z = b.scene.def.table.top.xyz.z();
    // From 2 cm above the table (rigid) down to planned_above at the end of 8 cm (the motion).
    Eigen::Isometry3d start = arm.tipPose();
    start.translation().z() = table_z + 0.02;
    Eigen::Isometry3d end = start;
    end.translation() += Eigen::Vector3d(0.08, 0.0, planned_above - 0.02);
    auto down = arm.planMove("approach", start, 0.05);
    EXPECT_TRUE(test::ok(arm.run({down.value()})));
    while (arm.busy() && arm.time() < 20) arm.tick();
    motion::Motion along = arm.planMove("scoop", end, 0.03).value();
    along.compliant = compliant;
    EXPECT_TRUE(test::ok(arm.run({along})));
    Ride out;
    const double x0 = arm.tipPose().translation().x();
    if (pause_first) {
      arm.pause();
      for (int k = 0; k < 100; ++k) arm.tick();
      out.lowest = arm.tipPose().translation().z() - table_z;
      return out;
    }
    while (arm.busy() && arm.time() < 40) {
      arm.tick();
      const double f = arm.traceRow().wrench.force.norm();
      out.peak = std::max(out.peak, f);
      if (f > 1.0) out.touching += arm.def().control_dt;
      out.lowest = std::min(out.lowest, arm.tipPose().translation().z() - table_z);
    }
    out.stop = arm.stopReason().value_or("");
    out.travelled = arm.tipPose().translation().x() - x0;
    return out;
  };
  // The spoon level over the table: where its tip is when the bowl rests on the table.
  const Ride resting = ride(-0.003, false);
  const Ride over = ride(0.010, false), reached = ride(0.010, true);
  EXPECT_EQ(over.touching, 0.0) << "rigid, 10 mm up: it passes over";
  EXPECT_EQ(over.stop, "");
  EXPECT_EQ(reached.stop, "") << "compliant: to its end";
  EXPECT_NEAR(reached.travelled, 0.08, 0.002);
  EXPECT_GT(reached.touching, 1.0) << "riding the table (s in contact)";
  EXPECT_LT(reached.peak, kLimit) << "within the force limit (N)";
  EXPECT_LT(reached.lowest, resting.lowest + 0.001) << "the spoon down on the table (its tip's height, m)";
  const Ride into = ride(-0.010, true), blocked = ride(-0.010, false);
  EXPECT_NE(blocked.stop.find("tracking error"), std::string::npos) << "rigid, 10 mm into it: " << blocked.stop;
  EXPECT_EQ(into.stop, "") << "compliant: rides it to its end";
  EXPECT_NEAR(into.travelled, 0.08, 0.002);
  EXPECT_LT(into.peak, kLimit) << "within the force limit (N)";
  EXPECT_GT(into.lowest, resting.lowest - 0.002) << "on the table, not through it (m)";
  const Ride far = ride(0.025, true);
  EXPECT_EQ(far.touching, 0.0) << "25 mm up, beyond press_reach (15 mm): it never gets there";
  EXPECT_EQ(far.stop, "");
  const Ride paused = ride(0.010, true, true);
  EXPECT_NEAR(paused.lowest, 0.020, 0.001) << "paused at its start, it stays where it was (m)";
  std::printf("compliant ride: 10 mm up %.1f s touching, peak %.1f N; 10 mm into: peak %.1f N, lowest %.1f mm (resting %.1f mm)\n",
              reached.touching, reached.peak, into.peak, 1000 * into.lowest, 1000 * resting.lowest);
}

// A compliant motion reaches down below its plan only as far as its path, lowered that much, can
// be followed (issue 16's sweep: a regroup riding the floor of a plate near the arm's base ran
// up to 15 mm under its plan, where joint 3 needed more than its limit, and stalled there). Here
// the joint that lowering the tip turns most gets a position limit halfway between where the
// plan and where the path 15 mm lower need it: the motion planned 10 mm above the table reaches
// down half or a quarter of press_reach, misses the table and ends; before, it reached 10 mm
// down to the table, where only the joint's limit margin held it.
TEST(Motion, ACompliantMotionReachesDownOnlyAsFarAsItsJointLimitsLet) {
  Bench b;
  const std::unique_ptr<ArmController> owned = armAboveTheTable(b, 20.0);
  ArmController& arm = *owned;
  const double table_z = b.scene.def.table.top.xyz.z();
  const double reach = arm.def().limits.press_reach;
  Eigen::Isometry3d start = arm.tipPose();
  start.translation().z() = table_z + 0.010;
  ASSERT_TRUE(test::ok(arm.run({arm.planMove("approach", start, 0.05).value()})));
  while (arm.busy() && arm.time() < 20) arm.tick();
  Eigen::Isometry3d end = start;
  end.translation().x() += 0.08;
  motion::Motion along = arm.planMove("scoop", end, 0.03).value();
  along.compliant = true;
  const Eigen::VectorXd q0 = arm.jointPositions();
  // Joint positions at the start and the end of the path lowered by dz.
  auto ends = [&](double dz) {
    motion::Motion down = arm.planMove("down", start, 0.03).value();
    Eigen::Isometry3d low = start;
    low.translation().z() -= dz;
    down.path = motion::linePath(start, low);
    motion::Motion lowered = along;
    lowered.path = motion::loweredPath(along.path, dz);
    const Eigen::VectorXd qs = arm.follow({down}, q0).value(), qe = arm.follow({lowered}, q0).value();
    return std::pair{qs, qe};
  };
  const auto [s0, e0] = ends(0.0);
  const auto [s1, e1] = ends(reach);
  int joint = -1;
  double most = 0.0;
  for (int j = 0; j < s0.size(); ++j) {
    const double ds = s1[j] - s0[j], de = e1[j] - e0[j];
    if (ds * de > 0.0 && std::min(std::abs(ds), std::abs(de)) > most) {
      most = std::min(std::abs(ds), std::abs(de));
      joint = j;
    }
  }
  ASSERT_GE(joint, 0);
  ASSERT_GT(most, 0.02) << "lowering the tip by press_reach turns a joint by this much (rad)";
  const bool up = e1[joint] > e0[joint];
  const double planned = up ? std::max(s0[joint], e0[joint]) : std::min(s0[joint], e0[joint]);
  const double lowered = up ? std::max(s1[joint], e1[joint]) : std::min(s1[joint], e1[joint]);
  Joint& jt = b.scene.arm.joints[static_cast<size_t>(b.scene.arm.actuatedJoints()[static_cast<size_t>(joint)])];
  const Joint saved = jt;
  jt.limited = true;
  jt.lower = up ? -10.0 : 0.5 * (planned + lowered);
  jt.upper = up ? 0.5 * (planned + lowered) : 10.0;
  ASSERT_TRUE(test::ok(arm.run({along})));
  double lowest = 1.0, peak = 0.0;
  while (arm.busy() && arm.time() < 60) {
    arm.tick();
    lowest = std::min(lowest, arm.tipPose().translation().z() - start.translation().z());
    peak = std::max(peak, arm.traceRow().wrench.force.norm());
  }
  std::printf("%s limited halfway to the lowered path's %.3f rad: lowest %.1f mm under the plan, peak %.1f N, stop '%s'\n",
              jt.name.c_str(), lowered - planned, -1000 * lowest, peak, arm.stopReason().value_or("").c_str());
  EXPECT_EQ(arm.stopReason().value_or(""), "") << "it ends";
  EXPECT_NEAR(arm.tipPose().translation().x(), end.translation().x(), 0.002);
  EXPECT_GT(lowest, -0.5 * reach - 0.001) << "it reached down half or a quarter of press_reach (m under its plan)";
  EXPECT_LT(lowest, -0.25 * reach + 0.001) << "and at least that far";
  EXPECT_LT(peak, 1.0) << "10 mm up, it never got to the table (N)";
  // With compliance off (press_reach 0) a compliant motion out of reach is refused, as any other.
  jt = saved;
  ControllerDef rigid = controllerDef(b.scene.def);
  rigid.limits.press_reach = 0.0;
  ArmController off(b.world, b.bodies.robot, b.scene.arm, b.scene.def.arm.mount.transform(), rigid);
  Eigen::Isometry3d far = off.tipPose();
  far.translation() = Eigen::Vector3d(1.4, 0.3, 0.76);
  motion::Motion out_of_reach = off.planMove("scoop", far, 0.03).value();
  out_of_reach.compliant = true;
  const Status refused = off.run({out_of_reach});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("out of reach"), std::string::npos) << refused.error().message;
}

// The arm's own limits holding the tip back (issue 16's sweep: on the way to the mouth joint 3
// inside its position limit's margin, then joints 2 and 6 at their velocity limits, the tip 10 mm
// behind at 13.5 cm/s): the reference waits for the tip rather than the motion ending on its
// tracking error. Here the tip sweeps round the base near the speed limit with joint 1 given a
// position limit just past the path's end, inside joint_limit_margin, or a low velocity limit.
TEST(Motion, AMotionTheArmsOwnLimitsHoldBackWaitsForTheTip) {
  enum class Held { Room, Speed };
  auto sweep = [](Held held, double value) {
    Bench b;
    Joint& j1 = b.scene.arm.joints[static_cast<size_t>(b.scene.arm.actuatedJoints()[0])];
    Eigen::Isometry3d end = b.tipTo({0.45, -0.25, 0.90});
    end.translation() = Eigen::Vector3d(0.45, 0.25, 0.90);
    const motion::Motion move = b.arm.planMove("move", end, 0.14).value();
    const double q0 = b.arm.jointPositions()[0], q1 = b.arm.follow({move}, b.arm.jointPositions()).value()[0];
    if (held == Held::Room) {  // the model's limit `value` rad past the path's end
      j1.limited = true;
      j1.lower = std::min(q0, q1) - (q1 < q0 ? value : 1.0);
      j1.upper = std::max(q0, q1) + (q1 > q0 ? value : 1.0);
    } else {
      j1.velocity = value;
    }
    EXPECT_TRUE(test::ok(b.arm.run({move})));
    double worst = 0.0;
    std::string limit;
    while (b.arm.busy() && b.arm.time() < 60) {
      b.arm.tick();
      worst = std::max(worst, (b.arm.referencePose().translation() - b.arm.tipPose().translation()).norm());
      if (limit.empty() && b.arm.lastLimit().find(j1.name) != std::string::npos) limit = b.arm.lastLimit();
    }
    const double ended = b.arm.time();
    for (int k = 0; k < 100; ++k) b.arm.tick();  // and holds its end for a second
    const double left = (b.arm.tipPose().translation() - end.translation()).norm();
    std::printf("joint 1 %s %.2f: largest lag %.1f mm, %s, stop '%s', %.1f mm from the end, %.1f s\n",
                held == Held::Room ? "room" : "speed", value, 1000 * worst, limit.c_str(),
                b.arm.stopReason().value_or("").c_str(), 1000 * left, ended);
    EXPECT_FALSE(limit.empty()) << "joint 1 held the tip back";
    EXPECT_EQ(b.arm.stopReason().value_or(""), "") << value;
    EXPECT_LT(worst, 0.8 * b.arm.def().max_tracking_error + 0.001) << value;
    EXPECT_LT(left, 0.001) << value << ": a second after its end (m)";
  };
  for (double room : {0.03, 0.02}) sweep(Held::Room, room);
  for (double speed : {0.3, 0.12}) sweep(Held::Speed, speed);
}

// A path that needs a joint at its position limit is refused before anything moves: inside
// joint_limit_margin the controller slows a command towards the limit to a crawl. A motion the
// arm stops following anyway (here its model's limit moved after the check) ends after a second,
// saying why, rather than waiting for ever or pushing on.
TEST(Motion, APathToAJointsPositionLimitIsRefusedAndAStalledMotionStops) {
  Bench b;
  Eigen::Isometry3d end = b.tipTo({0.45, -0.10, 0.90});
  end.translation() = Eigen::Vector3d(0.45, 0.15, 0.90);
  const motion::Motion move = b.arm.planMove("move", end, 0.10).value();
  auto q_end = b.arm.follow({move}, b.arm.jointPositions());
  ASSERT_TRUE(q_end) << q_end.error().message;
  // Joint 1's limit just past where the path needs it.
  Joint& j1 = b.scene.arm.joints[static_cast<size_t>(b.scene.arm.actuatedJoints()[0])];
  const double q0 = b.arm.jointPositions()[0], q1 = q_end.value()[0];
  ASSERT_GT(std::abs(q1 - q0), 0.2);
  const Joint saved = j1;
  j1.limited = true;
  j1.lower = std::min(q0, q1) - 0.002;
  j1.upper = std::max(q0, q1) + 0.002;
  const Status refused = b.arm.run({move});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find(j1.name + " would be at its position limit"), std::string::npos) << refused.error().message;
  EXPECT_FALSE(b.arm.busy());
  // Accepted with the limit away, then the limit moved to halfway: held there, it stops.
  j1 = saved;
  ASSERT_TRUE(test::ok(b.arm.run({move})));
  j1.limited = true;
  j1.lower = -10.0;
  j1.upper = 10.0;
  (q1 > q0 ? j1.upper : j1.lower) = 0.5 * (q0 + q1);
  const double t0 = b.arm.time();
  while (b.arm.busy() && b.arm.time() < t0 + 20) b.arm.tick();
  const std::string stop = b.arm.stopReason().value_or("");
  EXPECT_NE(stop.find("'move' cannot follow its path"), std::string::npos) << stop;
  EXPECT_NE(stop.find(j1.name + " at its position limit"), std::string::npos) << stop;
  EXPECT_LT(b.arm.time() - t0, 10.0) << "it stopped soon after it stalled (s)";
  std::printf("stalled after %.1f s: %s\n", b.arm.time() - t0, stop.c_str());
}

// A jog held back (here by the table) leaves its reference max_tracking_error ahead of the tip:
// once the keys change the reference starts again from the tip, so that neither holding still
// nor the next jog goes on pushing the way the blocked jog pushed.
TEST(Motion, AJogHeldBackDoesNotPushOnOnceItsKeysChange) {
  Bench b;
  b.world.trackContacts(true);  // sensor-style forces
  const double table_z = b.scene.def.table.top.xyz.z();
  Eigen::Isometry3d above = b.arm.tipPose();
  above.translation() = Eigen::Vector3d(0.50, -0.24, table_z + 0.02);  // beside the plate
  ASSERT_TRUE(test::ok(b.arm.run({b.arm.planMove("approach", above, 0.10).value()})));
  while (b.arm.busy() && b.arm.time() < 20) b.arm.tick();
  const Twist down{Eigen::Vector3d(0, 0, -0.05), Eigen::Vector3d::Zero()};
  bool blocked = false;
  for (int k = 0; k < 300; ++k) {
    b.arm.commandTwist(down, TwistFrame::World);
    b.arm.tick();
    blocked = blocked || b.arm.lastLimit().find("jog blocked") != std::string::npos;
  }
  ASSERT_TRUE(blocked) << "the table holds the jog back: " << b.arm.lastLimit();
  // the keys released: after a second the arm rests on the table without pressing on it
  for (int k = 0; k < 100; ++k) {
    b.arm.commandTwist(Twist{}, TwistFrame::World);
    b.arm.tick();
  }
  double after = 0.0;
  for (int k = 0; k < 50; ++k) {
    b.arm.commandTwist(Twist{}, TwistFrame::World);
    b.arm.tick();
    after = std::max(after, b.arm.traceRow().wrench.force.norm());
  }
  EXPECT_LT(after, 2.0) << "released, the arm no longer pushes on the table (largest wrist force, N)";
  EXPECT_LT((b.arm.referencePose().translation() - b.arm.tipPose().translation()).norm(), 0.002) << "it holds where the tip is";
  // pushed down again until blocked, then jogged sideways: the sideways jog runs at its speed
  for (int k = 0; k < 300; ++k) {
    b.arm.commandTwist(down, TwistFrame::World);
    b.arm.tick();
  }
  ASSERT_NE(b.arm.lastLimit().find("jog blocked"), std::string::npos) << b.arm.lastLimit();
  const Twist up{Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d::Zero()};
  for (int k = 0; k < 100; ++k) {
    b.arm.commandTwist(up, TwistFrame::World);
    b.arm.tick();
  }
  const Eigen::Vector3d p0 = b.arm.tipPose().translation();
  for (int k = 0; k < 50; ++k) {
    b.arm.commandTwist(up, TwistFrame::World);
    b.arm.tick();
  }
  EXPECT_NEAR((b.arm.tipPose().translation() - p0).z() / 0.5, 0.05, 0.005) << "the jog back up at its speed; " << b.arm.lastLimit();
}

TEST(Motion, JoggingIntoAJointLimitSlowsAndStopsThere) {
  // Joint 3 0.15 rad from its lower limit; jog the tip with the twist that turns joint 3 alone
  // towards that limit (J e3, in the world frame).
  Bench b;
  // A pose from which joint 3 can fold all the way to its limit (from the scene's home the arm
  // stalls about 0.04 rad short of it).
  Eigen::VectorXd q0(6);
  q0 << 3.1828, 4.2148, 2.0757, 3.7895, 2.8264, 4.3473;
  const Joint& j3 = b.scene.arm.joints[static_cast<size_t>(b.scene.arm.actuatedJoints()[2])];
  q0[2] = j3.lower + 0.15;
  b.world.setJointPositions(b.bodies.robot, q0);
  ArmController arm(b.world, b.bodies.robot, b.scene.arm, b.scene.def.arm.mount.transform());
  KinematicsData kin;
  const Eigen::Matrix3d R = b.scene.def.arm.mount.transform().linear();
  // The twist is recomputed every tick (J e3 at the current q), so that it keeps asking joint 3
  // alone to move; a fixed twist would soon be done by the other joints instead.
  auto push = [&] {
    forwardKinematics(b.scene.arm, b.world.jointPositions(b.bodies.robot), kin);
    const Eigen::MatrixXd J = jacobian(b.scene.arm, kin, b.scene.arm.linkIndex("spoon_tip"));
    const Eigen::Matrix<double, 6, 1> x = J.col(2) * -0.2;  // joint 3 at -0.2 rad/s
    arm.commandTwist({R * x.head<3>(), R * x.tail<3>()}, TwistFrame::World);
    arm.tick();
  };
  std::string limit;
  for (int k = 0; k < 300 && limit.empty(); ++k) {
    push();
    if (arm.lastLimit().find("position limit") != std::string::npos) limit = arm.lastLimit();
  }
  ASSERT_FALSE(limit.empty()) << "no joint limit reached";
  EXPECT_NE(limit.find(j3.name), std::string::npos) << limit;
  for (int k = 0; k < 200; ++k) push();  // keep pushing
  const Eigen::VectorXd q = b.world.jointPositions(b.bodies.robot);
  for (int j : b.scene.arm.actuatedJoints()) {
    const Joint& J = b.scene.arm.joints[static_cast<size_t>(j)];
    if (!J.limited) continue;
    EXPECT_GE(q[J.q_index], J.lower - 2e-3) << J.name << " (" << limit << ")";
    EXPECT_LE(q[J.q_index], J.upper + 2e-3) << J.name << " (" << limit << ")";
  }
  // It slowed from 0.2 rad/s to a crawl right at the limit (the command scales with the room left).
  EXPECT_LT(q[2] - j3.lower, 0.01);
  EXPECT_LT(std::abs(b.world.jointVelocities(b.bodies.robot)[2]), 0.05);
}

TEST(Motion, JoggingTowardsASingularitySlowsAndStopsWithAReason) {
  // Jog the tip straight out, away from the base, until the arm is stretched: the command slows
  // down as the smallest singular value falls and stops with the reason, without a jump.
  Bench b;
  Eigen::Vector3d out = b.arm.tipPose().translation() - b.base();
  out.z() = 0.0;
  b.arm.commandTwist({0.08 * out.normalized(), Eigen::Vector3d::Zero()}, TwistFrame::World);
  std::string reason;
  double last_speed = 0.0, biggest_step = 0.0;
  Eigen::Vector3d prev = b.arm.tipPose().translation();
  for (int k = 0; k < 2000; ++k) {
    b.arm.tick();
    const Eigen::Vector3d p = b.arm.tipPose().translation();
    biggest_step = std::max(biggest_step, (p - prev).norm());
    last_speed = (p - prev).norm() / b.arm.def().control_dt;
    prev = p;
    if (b.arm.lastLimit().find("singularity") != std::string::npos) reason = b.arm.lastLimit();
  }
  EXPECT_NE(reason.find("near a singularity (smallest singular value"), std::string::npos) << b.arm.lastLimit();
  EXPECT_LT(last_speed, 0.005) << "it has come to a stop (m/s)";
  // the tip tracks a reference moving at 0.08 m/s: its feedback may add a few per cent, no more
  EXPECT_LE(biggest_step, 0.08 * b.arm.def().control_dt * 1.05) << "no jump";
  EXPECT_GT(b.arm.smallestSingularValue(), 0.9 * b.arm.def().limits.singular_stop) << "stopped before the singularity";
}

// Stopped at a singularity, the arm does not stay caught: a jog that leads away from it (the
// smallest singular value grows) runs at its speed, while jogging on into it stays stopped.
TEST(Motion, JoggingAwayFromASingularityIsNotSlowed) {
  Bench b;
  Eigen::Vector3d out = b.arm.tipPose().translation() - b.base();
  out.z() = 0.0;
  out.normalize();
  b.arm.commandTwist({0.08 * out, Eigen::Vector3d::Zero()}, TwistFrame::World);
  for (int k = 0; k < 2000; ++k) b.arm.tick();
  ASSERT_NE(b.arm.lastLimit().find("near a singularity"), std::string::npos) << b.arm.lastLimit();
  const Eigen::Vector3d stuck = b.arm.tipPose().translation();
  const double s_stuck = b.arm.smallestSingularValue();
  for (int k = 0; k < 100; ++k) b.arm.tick();
  EXPECT_LT((b.arm.tipPose().translation() - stuck).norm(), 0.002) << "jogging on into it stays stopped";
  b.arm.commandTwist({-0.08 * out, Eigen::Vector3d::Zero()}, TwistFrame::World);
  for (int k = 0; k < 100; ++k) b.arm.tick();  // 1 s (at first the joint velocity limits hold it back)
  const Eigen::Vector3d back = b.arm.tipPose().translation() - stuck;
  EXPECT_GT(-back.dot(out), 0.02) << "it backs out (m in 1 s)";
  EXPECT_GT(b.arm.smallestSingularValue(), s_stuck);
  const Eigen::Vector3d p0 = b.arm.tipPose().translation();
  for (int k = 0; k < 50; ++k) b.arm.tick();
  EXPECT_NEAR((b.arm.tipPose().translation() - p0).norm() / 0.5, 0.08, 0.01) << "then at the jog's speed; " << b.arm.lastLimit();
}

TEST(Motion, LimitsAndControllerSettingsAreValidatedByName) {
  ControllerDef d;
  EXPECT_TRUE(test::ok(validate(d)));
  d.limits.linear_speed = 0.25;
  auto s = validate(d);
  ASSERT_FALSE(test::ok(s));
  EXPECT_NE(s.error().message.find("controller.limits.linear_speed must be in [0.04, 0.2] (got 0.25)"), std::string::npos)
      << s.error().message;
  d = ControllerDef{};
  d.limits.linear_accel = 0.9;
  ASSERT_FALSE(test::ok(validate(d)));
  EXPECT_NE(validate(d).error().message.find("controller.limits.linear_accel"), std::string::npos);
  d = ControllerDef{};
  d.control_dt = 0.0115;
  ASSERT_FALSE(test::ok(validate(d)));
  EXPECT_NE(validate(d).error().message.find("must be a multiple of"), std::string::npos);
}

TEST(MotionCli, ScoopWritesTheTraceAndOutOfReachExitsNonZero) {
  const std::string dir = test::tempDir();
  auto r = test::run("feedsim", "motion --scoop --trace " + dir + "/s.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = test::readFile(dir + "/s.csv");
  EXPECT_EQ(csv.rfind("t,state,q1,q2,q3,q4,q5,q6,tip_x,tip_y,tip_z,tip_qx,tip_qy,tip_qz,tip_qw,tool,", 0), 0u);
  for (const char* state : {",approach,", ",scoop,", ",lift,", ",hold,"}) EXPECT_NE(csv.find(state), std::string::npos) << state;
  // The plot of the same trace reports its deviation from eq. 9.
  r = test::run("feedsim", "plot scoop --svg " + dir + "/s.svg --trace " + dir + "/s.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const size_t at = r.out.find("max deviation from y(z) ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_LT(std::stod(r.out.substr(at + 24)), 1.0) << r.out;  // mm

  // Deterministic: the same command writes the same trace, byte for byte.
  ASSERT_EQ(test::run("feedsim", "motion --scoop --trace " + dir + "/s2.csv").exit_code, 0);
  EXPECT_TRUE(test::readFile(dir + "/s2.csv") == csv) << "traces differ between identical runs";

  r = test::run("feedsim", "motion --scoop --at 1.4,0.3,0.76 --trace " + dir + "/far.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("refused: out of reach"), std::string::npos) << r.err;
  EXPECT_TRUE(test::readFile(dir + "/far.csv").empty()) << "no trace of a motion that did not happen";

  r = test::run("feedsim", "motion --regroup --radius 0.07 --direction right --trace " + dir + "/r.csv");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(test::readFile(dir + "/r.csv").find(",regroup,"), std::string::npos);
  EXPECT_EQ(test::run("feedsim", "motion --regroup").exit_code, 2);
  EXPECT_EQ(test::run("feedsim", "motion --scoop --regroup --radius 0.07").exit_code, 2);
  r = test::run("feedsim", "motion --regroup --radius 0.07 --direction up");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--direction: expected left or right"), std::string::npos);
  r = test::run("feedsim", "motion --scoop --speed 0.5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("scoop.speed must be"), std::string::npos) << r.err;
}

// `feedsim motion --scoop` follows the scene's curve: user.scoop_depth and user.scoop_length
// (eq. 9's 5 mm and 2 cm) set how far the spoon tip goes down and forward on the scoop.
TEST(MotionCli, TheScoopFollowsTheScenesCurve) {
  const std::string dir = test::tempDir();
  std::string scene = test::readFile(FEEDSIM_SOURCE_DIR "/assets/scenes/default.lua");
  const std::string mode = "    mode = \"hold\",";
  ASSERT_NE(scene.find(mode), std::string::npos);
  scene.replace(scene.find(mode), mode.size(), mode + " scoop_depth = 0.004, scoop_length = 0.012,");
  test::writeFile(dir + "/short.lua", scene);
  for (const auto& [file, forward, down] : {std::tuple{std::string(""), 0.020, 0.005}, std::tuple{dir + "/short.lua", 0.012, 0.004}}) {
    const auto r = test::run("feedsim", "motion " + file + " --scoop --trace " + dir + "/s.csv");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream csv(test::readFile(dir + "/s.csv"));
    std::string line;
    std::getline(csv, line);
    Eigen::Vector3d first = Eigen::Vector3d::Constant(NAN), last = first;
    while (std::getline(csv, line)) {
      std::vector<std::string> cell;
      std::stringstream row(line);
      for (std::string c; std::getline(row, c, ',');) cell.push_back(c);
      if (cell.size() < 11 || cell[1] != "scoop") continue;
      last = Eigen::Vector3d(std::stod(cell[8]), std::stod(cell[9]), std::stod(cell[10]));
      if (!first.allFinite()) first = last;
    }
    ASSERT_TRUE(first.allFinite()) << file;
    EXPECT_NEAR((last - first).head<2>().norm(), forward, 0.0015) << file << ": forward (m)";
    EXPECT_NEAR(first.z() - last.z(), down, 0.0008) << file << ": down (m)";
  }
}

}  // namespace
}  // namespace feedsim
