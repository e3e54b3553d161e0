// The Bullet world built from our model: the arm holds its pose (gravity compensation and
// velocity motors, as on the real arm), and the spoon's concave bowl really holds food-sized
// spheres (while a sphere dropped beside it falls).
#include <algorithm>
#include <cstdio>
#include <type_traits>

#include <gtest/gtest.h>

#include "feedsim/kinematics.hpp"
#include "feedsim/physics.hpp"
#include "feedsim/plate.hpp"
#include "feedsim/safety_monitor.hpp"
#include "feedsim/urdf.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

struct SpoonWorld : ::testing::Test {
  // `split_impulse_depth` (m): PhysicsDef's by default.
  explicit SpoonWorld(double split_impulse_depth = PhysicsDef{}.split_impulse_depth) : def(splitAt(split_impulse_depth)) {}
  static PhysicsDef splitAt(double depth) {
    PhysicsDef d;
    d.split_impulse_depth = depth;
    return d;
  }
  RobotModel model = loadUrdfFile(test::kOurUrdf).value();
  PhysicsDef def;
  PhysicsWorld world{def};
  RobotId robot = world.addRobot(model, Eigen::Isometry3d::Identity()).value();
  int spoon = model.linkIndex("spoon"), tip = model.linkIndex("spoon_tip");

  // Spoon level, bowl opening straight up, tip at p.
  Eigen::VectorXd levelSpoonAt(const Eigen::Vector3d& p) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() << Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0);  // x, y (up), z (forward)
    T.translation() = p;
    Eigen::VectorXd q0(6);
    q0 << 4.80, 2.92, 1.00, 4.19, 1.44, 1.31;
    auto q = solveIkMultiStart(model, tip, T, q0);
    EXPECT_TRUE(q) << q.error().message;
    return q ? q.value() : q0;
  }
  // Drives the tip at v_world (m/s, no turning): joint velocity targets from the Jacobian at the
  // current configuration.
  void driveTip(const Eigen::Vector3d& v_world) {
    KinematicsData kin;
    forwardKinematics(model, world.jointPositions(robot), kin);
    Eigen::Matrix<double, 6, 1> x;
    x << v_world, Eigen::Vector3d::Zero();
    world.setJointVelocityTargets(robot, jacobian(model, kin, tip).completeOrthogonalDecomposition().solve(x));
  }
  // The wrist sensor on the tool's links, in the end effector frame.
  void addToolSensor() {
    std::vector<int> tool;
    for (const char* name : {"j2n6s300_end_effector", "tool_holder", "spoon", "spoon_tip", "pusher", "pusher_tip"})
      tool.push_back(model.linkIndex(name));
    world.addWrenchSensor(robot, model.linkIndex("j2n6s300_end_effector"), tool);
  }
  // Steps at 1 kHz with every joint's velocity target at 0.
  static void run(PhysicsWorld& w, double seconds, double dt = 0.001) {
    for (int k = 0; k < static_cast<int>(seconds / dt + 0.5); ++k) w.step(dt);
  }
  void run(double seconds) { run(world, seconds); }
};

TEST_F(SpoonWorld, ArmHoldsItsPoseAgainstGravity) {
  const Eigen::VectorXd q = levelSpoonAt({0.5, 0.0, 0.1});
  world.setJointPositions(robot, q);
  const Eigen::Vector3d before = world.linkPose(robot, tip).translation();
  run(1.0);
  // Gravity compensation plus zero-velocity motors: the tip does not move.
  EXPECT_LT((world.linkPose(robot, tip).translation() - before).norm(), 1e-4);
  EXPECT_LT(world.jointVelocities(robot).norm(), 1e-4);

  // Without gravity compensation the motors alone let the wrist sag (the solver's 10
  // iterations do not converge on the light wrist joints): the check above can fail.
  PhysicsDef weak;
  weak.gravity_compensation = false;
  PhysicsWorld sagging(weak);
  const RobotId r2 = sagging.addRobot(model, Eigen::Isometry3d::Identity()).value();
  sagging.setJointPositions(r2, q);
  run(sagging, 1.0);
  EXPECT_GT((sagging.linkPose(r2, tip).translation() - before).norm(), 5e-4);
}

TEST_F(SpoonWorld, VelocityTargetsAreClampedToTheUrdfLimits) {
  world.setJointPositions(robot, levelSpoonAt({0.5, 0.0, 0.1}));
  world.setJointVelocityTargets(robot, Eigen::VectorXd::Constant(6, 5.0));  // rad/s, far over the limits
  run(0.05);
  const Eigen::VectorXd qd = world.jointVelocities(robot);
  for (int k = 0; k < 6; ++k) {
    const double limit = k < 3 ? 0.6283185307179586 : 0.8377580409572781;  // Kinova's, rad/s
    EXPECT_LE(std::abs(qd[k]), limit * 1.001) << "joint " << k + 1;
    EXPECT_GT(std::abs(qd[k]), limit * 0.9) << "joint " << k + 1 << " reaches its limit";
  }
}

TEST_F(SpoonWorld, BowlHoldsFoodSizedSpheresAndASphereBesideItFalls) {
  world.setJointPositions(robot, levelSpoonAt({0.5, 0.0, 0.1}));
  run(0.2);
  // In the spoon_tip frame (the bowl's axes: z forward, y its opening): the cavity's rim plane is
  // 12 mm above the tip and the bowl's centre 17.45 mm behind it (tools/assetgen/tool_geometry.hpp).
  const double rim_y = 0.012, centre_z = -0.01745;
  const Eigen::Isometry3d T_tip = world.linkPose(robot, tip);
  const double r = 0.00275, mass = 1000.0 * 4.0 / 3.0 * M_PI * r * r * r;  // 5.5 mm, density of water
  std::vector<BodyId> in_bowl;
  const double offsets[][2] = {{0, 0}, {0.006, 0.008}, {-0.006, -0.008}, {0.006, -0.01}, {-0.006, 0.01}};
  for (const auto& o : offsets)  // dropped from 15 mm above the rim
    in_bowl.push_back(world.addDynamicSphere("food", r, mass, T_tip * Eigen::Vector3d(o[0], rim_y + 0.015, centre_z + o[1])));
  const BodyId beside = world.addDynamicSphere("food", r, mass, T_tip * Eigen::Vector3d(0.05, rim_y + 0.015, centre_z));
  run(1.5);
  const Eigen::Isometry3d T_now = world.linkPose(robot, tip);
  for (BodyId b : in_bowl) {
    const Eigen::Vector3d p = T_now.inverse() * world.bodyPose(b).translation();  // in the spoon_tip frame
    EXPECT_LT(std::abs(p.x()), 0.016) << "sphere " << b;
    EXPECT_LT(std::abs(p.z() - centre_z), 0.0235) << "sphere " << b;
    EXPECT_GT(p.y(), 0.0) << "sphere " << b;                // above the bowl's underside: in the cavity
    EXPECT_LT(p.y(), rim_y + 2 * r) << "sphere " << b;      // not perched on the rim
  }
  EXPECT_LT(world.bodyPose(beside).translation().z(), T_now.translation().z() - 0.05) << "the control sphere fell";
}

// PhysicsDef::merge_fixed_links: the six fixed frames and tools ride on link 6's Bullet body.
// Every URDF link keeps its pose, its collider and its contacts' name, and the merged arm moves
// as the arm with a Bullet link per URDF link does, to rounding (the same joints and masses, and
// the same solver rows in the same order: fewer links for each row to walk).
TEST_F(SpoonWorld, MergedFixedLinksMoveAsTheUnmergedArm) {
  PhysicsDef unmerged_def;
  unmerged_def.merge_fixed_links = false;
  PhysicsWorld unmerged(unmerged_def);
  const RobotId r2 = unmerged.addRobot(model, Eigen::Isometry3d::Identity()).value();
  EXPECT_EQ(world.robotInfo(robot).bullet_links, 6);
  EXPECT_EQ(unmerged.robotInfo(r2).bullet_links, static_cast<int>(model.links.size()) - 1);
  EXPECT_EQ(world.robotInfo(robot).collision_shapes, unmerged.robotInfo(r2).collision_shapes);

  const Eigen::VectorXd q = levelSpoonAt({0.5, 0.0, 0.1});
  world.setJointPositions(robot, q);
  unmerged.setJointPositions(r2, q);
  KinematicsData kin;
  forwardKinematics(model, q, kin);
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l) {  // every link where the model puts it
    EXPECT_LT((world.linkPose(robot, l).matrix() - kin.T_root_link[static_cast<size_t>(l)].matrix()).norm(), 1e-9) << model.links[l].name;
    Eigen::Vector3d lo, hi, lo2, hi2;
    ASSERT_EQ(world.linkAabb(robot, l, lo, hi), unmerged.linkAabb(r2, l, lo2, hi2)) << model.links[l].name;
    if (world.linkAabb(robot, l, lo, hi)) {
      EXPECT_LT((lo - lo2).norm() + (hi - hi2).norm(), 1e-9) << model.links[l].name;
    }
  }

  // The tip driven along the same path for a second, then held: the same motion.
  for (int k = 0; k < 1000; ++k) {
    for (auto [w, r] : {std::pair{&world, robot}, std::pair{&unmerged, r2}}) {
      KinematicsData kk;
      forwardKinematics(model, w->jointPositions(r), kk);
      Eigen::Matrix<double, 6, 1> x;
      x << (k < 600 ? Eigen::Vector3d(0.0, 0.05, -0.03) : Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero();
      w->setJointVelocityTargets(r, jacobian(model, kk, tip).completeOrthogonalDecomposition().solve(x));
      w->step(0.001);
    }
  }
  const Eigen::Vector3d p = world.linkPose(robot, tip).translation(), p2 = unmerged.linkPose(r2, tip).translation();
  EXPECT_GT((p - kin.T_root_link[static_cast<size_t>(tip)].translation()).norm(), 0.03);  // it moved ~3.5 cm
  EXPECT_LT((p - p2).norm(), 1e-9) << "merged " << p.transpose() << ", unmerged " << p2.transpose();

  // The spoon keeps its collider and its name: food in its bowl touches "spoon", on link 6's body.
  const BodyId food = world.addDynamicSphere("food", 0.00275, 9e-5, world.linkPose(robot, tip) * Eigen::Vector3d(0, 0.015, -0.01745));
  run(0.5);
  const std::vector<Contact> c = world.contacts();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE((c[0].a == "spoon" && c[0].b == "food") || (c[0].a == "food" && c[0].b == "spoon")) << c[0].a << " / " << c[0].b;
  EXPECT_LT((c[0].point - world.bodyPose(food).translation()).norm(), 0.004);
}

// SphereDef::proxy_links: food touches the spoon only through a rigid body welded to it. The
// bowl still holds the food while the arm moves, the contacts still name the spoon, the proxy
// is a body of its own (created before the group's first), and the wrist sensor feels the food.
// The proxies are rigid bodies, so Bullet's split impulse pushes them as it pushes the food (the
// arm's own contacts push the food alone); measured, and meant, with Bullet's depth (0.04 m).
struct ProxySpoonWorld : SpoonWorld {
  ProxySpoonWorld() : SpoonWorld(0.04) {}
};

TEST_F(ProxySpoonWorld, FoodTouchesTheSpoonThroughItsProxy) {
  world.trackContacts(true);
  world.setJointPositions(robot, levelSpoonAt({0.5, 0.0, 0.1}));
  addToolSensor();
  run(0.1);
  const Eigen::Isometry3d T_tip = world.linkPose(robot, tip);
  SphereDef s;
  s.radius = 0.00275;
  s.mass = 1e-3;
  s.contact_group = "food";
  s.proxy_links = {"spoon", "pusher"};
  const int bodies = world.bodyCount();
  std::vector<BodyId> food;
  const double offsets[][2] = {{0, 0}, {0.006, 0.008}, {-0.006, -0.008}};
  for (const auto& o : offsets) food.push_back(world.addDynamicSphere("food", s, T_tip * Eigen::Vector3d(o[0], 0.012, -0.01745 + o[1])));
  EXPECT_EQ(world.bodyCount(), bodies + 2 + 3) << "a proxy for the spoon and one for the pusher, then the food";
  EXPECT_EQ(food.front(), world.bodyAt(bodies + 2));
  EXPECT_EQ(world.bodyName(world.bodyAt(bodies)), "spoon");
  // The proxy's origin, which it turns about, is amid the spoon's shape, not at the wrist body's
  // centre of mass that the merged spoon's collider shares (15 cm off, where food pushing the
  // bowl would swing it like a light lever).
  Eigen::Vector3d lo, hi;
  ASSERT_TRUE(world.linkAabb(robot, spoon, lo, hi));
  const Eigen::Vector3d origin = world.bodyPosition(world.bodyAt(bodies));
  EXPECT_TRUE((origin.array() > lo.array()).all() && (origin.array() < hi.array()).all())
      << "proxy origin " << origin.transpose() << " outside the spoon's box " << lo.transpose() << " .. " << hi.transpose();
  run(0.5);
  bool named = false;
  for (const Contact& c : world.contacts()) named = named || (c.a == "food" && c.b == "spoon");
  EXPECT_TRUE(named) << "food / spoon";
  const Eigen::Vector3d up = world.linkPose(robot, model.linkIndex("j2n6s300_end_effector")).linear() * world.sensedWrench(robot).force;
  EXPECT_NEAR(up.z(), -3 * s.mass * 9.81, 0.3 * 3 * s.mass * 9.81) << "the food's weight presses the tool down";
  // Carry it: 3 cm/s sideways for half a second.
  const Eigen::Vector3d proxy0 = world.bodyPosition(world.bodyAt(bodies)), link0 = world.linkPose(robot, spoon).translation();
  driveTip({0, 0.03, 0});
  run(0.5);
  world.setJointVelocityTargets(robot, Eigen::VectorXd::Zero(model.nq));
  run(0.2);
  const Eigen::Isometry3d T_now = world.linkPose(robot, tip);
  EXPECT_GT((T_now.translation() - T_tip.translation()).norm(), 0.01) << "the spoon moved";
  for (BodyId b : food) {
    const Eigen::Vector3d p = T_now.inverse() * world.bodyPose(b).translation();
    EXPECT_LT(std::abs(p.x()), 0.016) << "sphere " << b << " in the bowl";
    EXPECT_LT(std::abs(p.z() + 0.01745), 0.0235) << "sphere " << b;
    EXPECT_GT(p.y(), 0.0) << "sphere " << b;
    EXPECT_LT(p.y(), 0.012 + 2 * s.radius) << "sphere " << b;
  }
  EXPECT_LT(((world.bodyPosition(world.bodyAt(bodies)) - proxy0) - (world.linkPose(robot, spoon).translation() - link0)).norm(), 0.0005)
      << "the proxy moved with its link";
}

TEST_F(SpoonWorld, FoodSpinsFreelyInTheBowlButNotOnASlab) {
  // physics::contactMaterial: a sphere with spinning resistance loses it against a robot
  // link only, also after being frozen and thawed (the food's sleeping re-adds the body).
  world.setJointPositions(robot, levelSpoonAt({0.5, 0.0, 0.1}));
  run(0.2);
  const Eigen::Isometry3d T_tip = world.linkPose(robot, tip);
  world.addStaticBox("slab", {0.2, 0.2, 0.02}, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.6, 0.0)));  // top at z = 0.01
  SphereDef s;
  s.radius = 0.00275;
  s.mass = 9e-5;
  s.rolling_friction = 1e-5;   // m: Bullet adds the spinning row only with rolling resistance
  s.spinning_friction = 1e-3;  // m: stops a 30 rad/s spin in ~10 ms where it applies
  const BodyId in_bowl = world.addDynamicSphere("in_bowl", s, T_tip * Eigen::Vector3d(0, 0.004, -0.01745));
  const BodyId on_slab = world.addDynamicSphere("on_slab", s, {0.0, 0.6, 0.01 + s.radius + 0.001});
  run(0.3);
  world.freezeBody(in_bowl);
  world.thawBody(in_bowl);
  ASSERT_FALSE(world.contacts().empty());
  run(0.05);
  const Eigen::Vector3d up = T_tip.linear().col(1);  // the bowl's opening: its contact normal
  for (BodyId b : {in_bowl, on_slab}) world.setBodyVelocity(b, Eigen::Vector3d::Zero(), 30.0 * up);
  run(0.1);
  EXPECT_GT(world.bodyAngularVelocity(in_bowl).dot(up), 20.0) << "spinning resistance against the spoon";
  EXPECT_LT(std::abs(world.bodyAngularVelocity(on_slab).dot(up)), 1.0) << "no spinning resistance on the slab";
  const Eigen::Vector3d p = world.linkPose(robot, tip).inverse() * world.bodyPose(in_bowl).translation();
  EXPECT_LT(std::abs(p.z() + 0.01745), 0.01) << "the sphere stayed in the bowl";
}

TEST_F(SpoonWorld, ContactsNameTheTouchingBodiesAndLinks) {
  world.setJointPositions(robot, levelSpoonAt({0.5, 0.0, 0.1}));
  EXPECT_TRUE(world.contacts().empty());
  // A sphere resting in the bowl touches the spoon; a box under the floor of the world touches nothing.
  const Eigen::Isometry3d T_tip = world.linkPose(robot, tip);
  world.addStaticBox("slab", {0.2, 0.2, 0.02}, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.6, -0.5)));
  const BodyId food = world.addDynamicSphere("food", 0.00275, 9e-5, T_tip * Eigen::Vector3d(0, 0.015, -0.01745));
  run(0.5);
  const std::vector<Contact> c = world.contacts();
  ASSERT_EQ(c.size(), 1u);
  const bool spoon_food = (c[0].a == "spoon" && c[0].b == "food") || (c[0].a == "food" && c[0].b == "spoon");
  EXPECT_TRUE(spoon_food) << c[0].a << " / " << c[0].b;
  EXPECT_LT((c[0].point - world.bodyPose(food).translation()).norm(), 0.004);
  EXPECT_LT(c[0].depth, 0.001);
}

TEST(Contacts, BeginEndForceAndRegionNames) {
  PhysicsWorld world;
  world.trackContacts(true);
  const BodyId plate = world.addStaticMesh("plate", makePlate(PlateDef{}), Eigen::Isometry3d::Identity());
  EXPECT_EQ(world.bodyName(plate), "plate");
  const double r = 0.003, mass = 1000.0 * 4.0 / 3.0 * M_PI * r * r * r;
  world.addDynamicSphere("food/0", r, mass, {0.0, 0.0, 0.02});     // falls onto the floor
  world.addDynamicSphere("food/1", r, mass, {0.25, 0.0, 0.02});    // falls beside the plate: nothing to touch
  for (int k = 0; k < 1000; ++k) world.step(0.001);
  EXPECT_NEAR(world.time(), 1.0, 1e-9);
  const std::vector<Contact> now = world.contacts();
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].a, "food/0");
  EXPECT_EQ(now[0].b, "plate/floor");
  EXPECT_NEAR(now[0].normal.z(), 1.0, 1e-6) << "from the floor towards the food";
  EXPECT_NEAR(now[0].force, mass * 9.81, 0.05 * mass * 9.81) << "resting: its weight";
  const auto& ev = world.contactEvents();
  ASSERT_GE(ev.size(), 1u);
  EXPECT_TRUE(ev[0].begin);
  EXPECT_EQ(ev[0].contact.b, "plate/floor");
  const auto summary = world.contactSummaries();
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0].a, "food/0");
  EXPECT_GT(summary[0].first_t, 0.02);  // it fell ~2 cm first
  EXPECT_NEAR(summary[0].last_t, 1.0, 1e-9);
  EXPECT_NEAR(summary[0].duration_s, 1.0 - summary[0].first_t + 0.001, 0.01 + (summary[0].count - 1) * 0.01);
  EXPECT_GE(summary[0].max_force_n, now[0].force);
  // patterns
  EXPECT_TRUE(nameMatches("plate", "plate/floor"));
  EXPECT_TRUE(nameMatches("plate/*", "plate/floor"));
  EXPECT_FALSE(nameMatches("plate/rim", "plate/floor"));
  EXPECT_TRUE(nameMatches("food/*", "food/12"));
  EXPECT_TRUE(nameMatches("j2n6s300_link_?", "j2n6s300_link_6"));
  EXPECT_FALSE(nameMatches("head", "headrest"));
  EXPECT_TRUE(nameMatches("*", "anything/at all"));
}

TEST_F(SpoonWorld, AContactEndsWhenTheArmLeaves) {
  world.trackContacts(true);
  const Eigen::VectorXd down = levelSpoonAt({0.5, 0.0, 0.1});
  world.addStaticBox("slab", {0.3, 0.3, 0.02}, Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.0, 0.1 + 0.001 - 0.01)));  // top 1 mm above the bowl's underside
  world.setJointPositions(robot, down);
  driveTip({0, 0, -0.02});  // down into the slab at 2 cm/s
  run(0.05);
  auto now = world.contacts();
  bool spoon_on_slab = false;
  double force = 0.0;
  for (const Contact& c : now)
    if (c.a == "slab" && c.b == "spoon") {
      spoon_on_slab = true;
      force = c.force;
    }
  EXPECT_TRUE(spoon_on_slab) << "the bowl rests on the slab";
  EXPECT_GT(force, 1.0) << "the arm's motors drive the spoon into the slab: a normal force (N)";
  world.setJointVelocityTargets(robot, Eigen::VectorXd::Zero(model.nq));
  world.setJointPositions(robot, levelSpoonAt({0.5, 0.0, 0.2}));
  run(0.05);
  EXPECT_TRUE(world.contacts().empty());
  bool ended = false;
  for (const ContactEvent& e : world.contactEvents()) ended = ended || (!e.begin && e.contact.b == "spoon");
  EXPECT_TRUE(ended);
}

// Soft utensil contacts (PhysicsWorld::setSoftContacts, docs/motion.md §5.7): the spoon driven down
// onto a slab at 2 cm/s. Rigid, the slab stops the velocity-driven arm within a step; with the
// spoon's contacts with the slab soft, the load rises over the millimetres the spoon sinks in
// (9.4 N against 4.0 N in the first 5 ms of contact).
TEST_F(SpoonWorld, SoftUtensilContactsLoadOverMillimetres) {
  world.trackContacts(true);
  const Eigen::VectorXd above = levelSpoonAt({0.5, 0.0, 0.1});
  const BodyId rigid = world.addStaticBox("slab", {0.3, 0.3, 0.02}, Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.0, 0.1 - 0.003 - 0.01)));
  auto press = [&](int steps) {  // the spoon from 3 mm above the slab, driven down: the largest
    // normal force (N) in the first 5 ms after it meets the slab
    world.setJointPositions(robot, above);
    double peak = 0.0;
    int touched = -1;
    for (int k = 0; k < steps && (touched < 0 || k < touched + 5); ++k) {
      driveTip({0, 0, -0.02});
      world.step(0.001);
      for (const Contact& c : world.contacts())
        if (c.b == "spoon" || c.a == "spoon") {
          peak = std::max(peak, c.force);
          if (touched < 0) touched = k;
        }
    }
    world.setJointVelocityTargets(robot, Eigen::VectorXd::Zero(model.nq));
    return peak;
  };
  const double rigid_peak = press(250);
  ASSERT_TRUE(test::ok(world.setSoftContacts(robot, {"spoon"}, {rigid}, 5000.0, 100.0)));
  const double soft_peak = press(250);
  EXPECT_GT(rigid_peak, 5.0) << "rigid: the slab stops the arm within a step (N)";
  EXPECT_LT(soft_peak, 0.6 * rigid_peak) << "soft: the load rises over the spoon's travel (N)";
  EXPECT_FALSE(world.setSoftContacts(robot, {"no_such_link"}, {rigid}, 5000.0, 100.0).ok());
  EXPECT_FALSE(world.setSoftContacts(robot, {"spoon"}, {rigid}, 0.0, 100.0).ok());
  std::printf("spoon driven onto a slab at 2 cm/s, the first 5 ms of contact: rigid %.1f N, soft %.1f N\n", rigid_peak, soft_peak);
}

// A force sensor's reading: the impulses over its period / the period. A sphere at rest weighs
// its weight at any step; an impact's peak does not depend on the step (the old per-step force,
// impulse / dt, doubled when the step halved).
TEST(Contacts, SensorStyleForcesDoNotDependOnTheStep) {
  const double r = 0.003, mass = 1000.0 * 4.0 / 3.0 * M_PI * r * r * r;
  std::vector<double> peak, impulse;
  for (double dt : {0.002, 0.001, 0.0005}) {
    PhysicsWorld world;
    world.trackContacts(true);
    world.addStaticBox("table", {0.2, 0.2, 0.02}, Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.01)));
    world.addDynamicSphere("ball", r, mass, {0.0, 0.0, 0.05});  // falls 4.7 cm: 0.96 m/s at impact
    for (int k = 0; k < static_cast<int>(0.5 / dt + 0.5); ++k) world.step(dt);
    const std::vector<Contact> now = world.contacts();
    ASSERT_EQ(now.size(), 1u) << dt;
    EXPECT_NEAR(now[0].force, mass * 9.81, 0.02 * mass * 9.81) << "at rest: its weight, dt " << dt;
    EXPECT_NEAR(now[0].impulse, mass * 9.81 * dt, 0.02 * mass * 9.81 * dt) << "one step's share of it";
    const auto summary = world.contactSummaries();
    ASSERT_EQ(summary.size(), 1u);
    peak.push_back(summary[0].max_force_n);
    impulse.push_back(summary[0].max_impulse_ns);
  }
  const double v = std::sqrt(2 * 9.81 * 0.047), expected = mass * v / 0.01;  // the impact's momentum over the 10 ms period
  for (double f : peak) EXPECT_NEAR(f, expected, 0.10 * expected) << "peak sensor-style force";
  EXPECT_NEAR(peak[0], peak[2], 0.10 * peak[2]) << "2 ms and 0.5 ms steps";
  for (double j : impulse) EXPECT_LE(j, 1.05 * mass * v) << "no step's impulse exceeds the impact's momentum";
}

// The safety monitor judges every physics step: a utensil struck against the head in a middle
// step of a tick and gone again before its end (nothing touches after the tick's last step) is
// still stopped for, at its sensor-style force.
TEST(Contacts, ASpikeInAMiddleStepOfATickIsJudged) {
  PhysicsDef def;
  def.gravity = Eigen::Vector3d::Zero();
  PhysicsWorld world(def);
  world.trackContacts(true);
  world.addStaticBox("head", {0.1, 0.1, 0.1}, Eigen::Isometry3d(Eigen::Translation3d(0.05, 0, 0)));
  const double r = 0.01, mass = 0.3, v = 2.0;
  const BodyId spoon = world.addDynamicSphere("spoon", r, mass, {-r - 0.009, 0, 0});  // 9 mm away at 2 m/s: 2 mm a step
  world.setBodyVelocity(spoon, {v, 0, 0}, Eigen::Vector3d::Zero());
  world.takeContactPeaks();
  int struck = -1;
  double dv = 0.0;  // the strike's change of velocity (m/s)
  for (int k = 0; k < 10; ++k) {  // one 10 ms tick of 1 ms steps
    const double before = world.bodyVelocity(spoon).x();
    world.step(0.001);
    if (struck < 0 && world.bodyVelocity(spoon).x() < 0.9 * v) {  // slowed by the head: send it back
      struck = k;
      dv = before - world.bodyVelocity(spoon).x();
      world.setBodyVelocity(spoon, {-v, 0, 0}, Eigen::Vector3d::Zero());
    }
  }
  ASSERT_GE(struck, 1) << "the strike is in a middle step";
  ASSERT_LE(struck, 8);
  EXPECT_TRUE(world.contacts().empty()) << "nothing touches after the tick's last step";
  const std::vector<Contact> peaks = world.takeContactPeaks();
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0].a, "head");
  EXPECT_EQ(peaks[0].b, "spoon");
  EXPECT_GT(dv, 0.25 * v);
  EXPECT_NEAR(peaks[0].force, mass * dv / 0.01, 0.02 * mass * dv / 0.01) << "the strike's momentum over the sensor's 10 ms";
  EXPECT_GT(peaks[0].force, 10.0) << "over the head's 10 N";
  EXPECT_TRUE(world.takeContactPeaks().empty()) << "taking the peaks resets them";
  SafetyMonitor monitor(SafetyDef{}, {});
  const std::vector<SafetyViolation> stops = monitor.judge(peaks);
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0].rule, "utensil presses the head");
  EXPECT_TRUE(monitor.judge(peaks).empty()) << "the same pressing is not judged again the next tick";
  EXPECT_EQ(monitor.judge({}).size(), 0u);
  EXPECT_EQ(monitor.judge(peaks).size(), 1u) << "a new pressing after a tick without one is";
}

// The wrist sensor: the spoon pressed onto a slab reads the slab's push on the tool, in the end
// effector's frame, and the torque of that push about the frame's origin.
TEST_F(SpoonWorld, TheWristSensorReadsTheToolsContacts) {
  world.trackContacts(true);
  const Eigen::VectorXd down = levelSpoonAt({0.5, 0.0, 0.1});
  world.addStaticBox("slab", {0.3, 0.3, 0.02}, Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.0, 0.1 + 0.001 - 0.01)));
  world.setJointPositions(robot, down);
  const int ee = model.linkIndex("j2n6s300_end_effector");
  addToolSensor();
  EXPECT_EQ(world.sensedWrench(robot).force.norm(), 0.0);
  driveTip({0, 0, -0.02});
  run(0.05);
  double normal = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (const Contact& c : world.contacts())
    if (c.a == "slab" && c.b == "spoon") {
      normal = c.force;
      point = c.point;
    }
  ASSERT_GT(normal, 1.0);
  const Eigen::Isometry3d T_world_ee = world.linkPose(robot, ee);
  const Wrench w = world.sensedWrench(robot);
  const Eigen::Vector3d f_world = T_world_ee.linear() * w.force;
  EXPECT_GT(f_world.z(), 0.8 * normal) << "the slab pushes the tool up";
  EXPECT_LT(f_world.z(), 1.2 * normal);
  const Eigen::Vector3d lever = T_world_ee.linear().transpose() * (point - T_world_ee.translation());
  const Eigen::Vector3d tau = lever.cross(w.force);
  EXPECT_NEAR(w.torque.dot(tau.normalized()), tau.norm(), 0.25 * tau.norm()) << "the push's torque about the sensor";
}


// world_id.hpp: a body id is not a robot id and neither is an int (it does not compile), and an
// id used with a world that did not make it is refused with what it is, not read out of range.
static_assert(!std::is_convertible_v<int, BodyId> && !std::is_constructible_v<BodyId, int>);
static_assert(!std::is_convertible_v<BodyId, int> && !std::is_convertible_v<BodyId, RobotId>);
static_assert(!std::is_invocable_v<Eigen::Isometry3d (PhysicsWorld::*)(BodyId) const, const PhysicsWorld&, RobotId>);
static_assert(!std::is_invocable_v<Eigen::Isometry3d (PhysicsWorld::*)(RobotId, int) const, const PhysicsWorld&, BodyId, int>);

TEST(WorldIds, AnIdOfAnotherWorldOrNoneIsAnErrorNotARead) {
  PhysicsWorld a, b;
  const BodyId box = a.addStaticBox("box", {0.1, 0.1, 0.1}, Eigen::Isometry3d::Identity());
  b.addStaticBox("other", {0.1, 0.1, 0.1}, Eigen::Isometry3d::Identity());
  EXPECT_EQ(box.index(), 0);
  EXPECT_EQ(a.bodyAt(0), box);
  EXPECT_NE(b.bodyAt(0), box) << "the same index in another world is another id";
  EXPECT_EQ(a.bodyName(box), "box");
  auto message = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const StaleIdError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_EQ(message([&] { b.bodyName(box); }), "PhysicsWorld::bodyName: body 0 is of another world");
  EXPECT_EQ(message([&] { a.bodyPose(BodyId()); }), "PhysicsWorld::bodyPose: no body (a default id)");
  EXPECT_EQ(message([&] { a.bodyAt(1); }), "PhysicsWorld::bodyAt: body 1 does not exist (the world has 1)");
  EXPECT_EQ(message([&] { a.robotAt(0); }), "PhysicsWorld::robotAt: robot 0 does not exist (the world has 0)");
  EXPECT_EQ(message([&] { a.jointPositions(RobotId()); }), "PhysicsWorld::jointPositions: no robot (a default id)");
  EXPECT_EQ(message([&] { b.removeBody(box); }), "PhysicsWorld::removeBody: body 0 is of another world");
  EXPECT_TRUE(b.bodyInWorld(b.bodyAt(0))) << "a refused call changes nothing";
}

}  // namespace
}  // namespace feedsim
