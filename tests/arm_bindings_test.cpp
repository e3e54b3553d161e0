// The arm interface from Lua (scripts/feeding/arm.lua over engine/src/session/arm_bindings.cpp):
// motions run in the simulator, refusals come back as answers, bad arguments as errors with file:line.
#include <gtest/gtest.h>

#include "test_util.hpp"

#include "feedsim/arm_interface.hpp"
#include "feedsim/scene_model.hpp"
#include "session/arm_bindings.hpp"
#include "lua/lua_state.hpp"

namespace feedsim {
namespace {

struct LuaArm : ::testing::Test {
  SceneModel scene = compileScene(loadSceneFile(defaultScenePath()).value()).value();
  PhysicsWorld world;
  SceneBodies bodies = populateWorld(scene, world).value();
  ArmController controller{world, bodies.robot, scene.arm, scene.def.arm.mount.transform()};
  SimArm arm{controller};
  lua::LuaState lua;
  void SetUp() override { ASSERT_TRUE(feedsim::test::ok(lua::bindArm(lua, arm))); }
  // Runs `code` as chunk "test.lua" with the arm table as local `arm`; returns the error, if any.
  Status run(const std::string& code, int nresults = 0) {
    return lua.runString("local arm = require('feeding.arm')\n" + code, "test.lua", nresults);
  }
  void runToIdle() {
    for (int k = 0; k < 2000 && controller.busy(); ++k) controller.tick();
  }
};

TEST_F(LuaArm, ScoopFromLuaRunsInTheSimulator) {
  ASSERT_TRUE(feedsim::test::ok(run("local ok, why = arm.scoop{at = {0.50, -0.05, 0.754}, heading_deg = 21}\n"
                   "assert(ok, why)\n"
                   "assert(arm.busy() and arm.state() == 'approach')")));
  std::vector<std::string> states;
  while (controller.busy()) {
    if (states.empty() || states.back() != controller.state()) states.push_back(controller.state());
    controller.tick();
  }
  EXPECT_EQ(states, (std::vector<std::string>{"approach", "scoop", "lift"}));
  ASSERT_TRUE(feedsim::test::ok(run("local t = arm.tip('spoon')\n"
                   "assert(math.abs(t.xyz[3] - 0.799) < 0.002, 'lifted 5 cm: ' .. t.xyz[3])\n"
                   "assert(math.abs(t.forward[3]) < 0.02, 'level')\n"
                   "assert(not arm.busy() and arm.state() == 'hold')")));
}

// The scoop curve's depth and length (user.scoop_depth, user.scoop_length through the sequencer):
// the spoon tip goes `length` forward along the heading and `depth` down from where the curve
// starts to where it is level; a curve deeper than it is long is refused, naming the field.
TEST_F(LuaArm, TheScoopsDepthAndLengthComeFromItsFields) {
  ASSERT_TRUE(feedsim::test::ok(run("local ok, why = arm.scoop{at = {0.50, -0.05, 0.754}, heading_deg = 21, depth = 0.003, length = 0.014,\n"
                   "                              compliant = false}\n"
                   "assert(ok, why)")));
  Eigen::Vector3d first = Eigen::Vector3d::Constant(NAN), last = first;
  while (controller.busy()) {
    controller.tick();
    if (controller.state() == "scoop") {
      if (!first.allFinite()) first = controller.tipPose().translation();
      last = controller.tipPose().translation();
    }
  }
  ASSERT_TRUE(first.allFinite());
  const Eigen::Vector3d heading(std::cos(21 * M_PI / 180), std::sin(21 * M_PI / 180), 0.0);
  EXPECT_NEAR((last - first).dot(heading), 0.014, 0.001) << "forward along the heading (m)";
  EXPECT_NEAR(first.z() - last.z(), 0.003, 0.0005) << "down (m)";
  ASSERT_TRUE(feedsim::test::ok(run("local ok, why = arm.scoop{at = {0.50, -0.05, 0.754}, heading_deg = 21, depth = 0.03, length = 0.02}\n"
                   "assert(ok == false)\n"
                   "assert(why:find('scoop.depth', 1, true), why)")));
  EXPECT_FALSE(controller.busy());
}

TEST_F(LuaArm, RefusalsAreAnswersAndBadArgumentsAreErrors) {
  ASSERT_TRUE(feedsim::test::ok(run("local ok, why = arm.scoop{at = {1.4, 0.3, 0.76}, heading_deg = 0}\n"
                   "assert(ok == false)\n"
                   "assert(why:find('refused: out of reach'), why)")));
  EXPECT_FALSE(controller.busy());
  Status s = run("arm.scoop{at = {1, 2}, heading_deg = 0}");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_EQ(s.error().message.rfind("test.lua:2: arm.scoop: field 'at' must be {x, y, z} (3 finite numbers)", 0), 0u) << s.error().message;
  s = run("arm.regroup{centre = {0.5, 0, 0.75}, radius = 0.07, start_deg = 180, direction = 'left'}");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_NE(s.error().message.find("arm.regroup: field 'direction' must be \"ccw\" or \"cw\""), std::string::npos) << s.error().message;
  s = run("arm.move_to{tool = 'fork', xyz = {0.5, 0, 0.9}}");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_NE(s.error().message.find("unknown tool 'fork'"), std::string::npos) << s.error().message;
  s = run("arm.scoop('here')");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_NE(s.error().message.find("test.lua:2: arm.scoop: expected a table of fields"), std::string::npos) << s.error().message;
}

TEST_F(LuaArm, MovePauseResumeAndJog) {
  ASSERT_TRUE(feedsim::test::ok(run("local t = arm.tip('pusher')\n"
                   "local ok, why = arm.move_to{tool = 'pusher', xyz = {t.xyz[1], t.xyz[2] + 0.08, t.xyz[3]}, speed = 0.08}\n"
                   "assert(ok, why)")));
  for (int k = 0; k < 40; ++k) controller.tick();
  ASSERT_TRUE(feedsim::test::ok(run("arm.pause()\nassert(arm.paused())")));
  for (int k = 0; k < 60; ++k) controller.tick();
  const Eigen::Vector3d held = controller.tipPose().translation();
  controller.tick();
  EXPECT_LT((controller.tipPose().translation() - held).norm(), 1e-5) << "paused";
  ASSERT_TRUE(feedsim::test::ok(run("arm.resume()")));
  runToIdle();
  EXPECT_EQ(controller.tool(), "pusher");
  ASSERT_TRUE(feedsim::test::ok(run("arm.jog{v = {0, 0, 0.03}, frame = 'world'}")));
  const double z0 = controller.tipPose().translation().z();
  for (int k = 0; k < 100; ++k) controller.tick();
  EXPECT_GT(controller.tipPose().translation().z() - z0, 0.02) << "jogged up ~3 cm";
  ASSERT_TRUE(feedsim::test::ok(run("arm.jog{}")));  // zero twist: hold
}

// move_to's via (a first leg) and check_only: the two legs are checked together, and a
// check queues nothing; a second leg out of reach refuses the whole move before the first moves.
TEST_F(LuaArm, MoveToChecksItsLegsTogetherAndCheckOnlyQueuesNothing) {
  ASSERT_TRUE(feedsim::test::ok(run("local t = arm.tip('spoon')\n"
                   "local up = {t.xyz[1], t.xyz[2], t.xyz[3] + 0.05}\n"
                   "local ok, why = arm.move_to{xyz = {t.xyz[1], t.xyz[2] + 0.05, t.xyz[3] + 0.05}, via = {xyz = up}, check_only = true}\n"
                   "assert(ok, why)\n"
                   "assert(not arm.busy(), 'a check queues nothing')\n"
                   "ok, why = arm.move_to{xyz = {1.5, 0, 0.9}, via = {xyz = up}, check_only = true}\n"
                   "assert(ok == false and why:find('out of reach'), why)\n"
                   "ok, why = arm.move_to{xyz = {1.5, 0, 0.9}, via = {xyz = up, speed = 0.05}}\n"
                   "assert(ok == false and not arm.busy(), 'refused whole: the first leg does not run either')\n"
                   "ok, why = arm.move_to{xyz = {t.xyz[1], t.xyz[2] + 0.05, t.xyz[3] + 0.05}, via = {xyz = up, speed = 0.05}}\n"
                   "assert(ok, why)\n"
                   "assert(arm.busy())")));
  runToIdle();
  Status s = run("arm.move_to{xyz = {0.5, 0, 0.9}, via = {0.5, 0, 0.95}}");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_NE(s.error().message.find("arm.move_to: field 'via' must be {xyz = {x, y, z}, speed = m/s (optional)}"), std::string::npos)
      << s.error().message;
}

TEST_F(LuaArm, RecordClassifiesMouthPlateAndEdgeByConfiguration) {
  // Synthetic tips: a high spoon is the mouth; a pusher pointing down is the plate; else an edge.
  ASSERT_TRUE(feedsim::test::ok(run(
      "local record = require('feeding.record')\n"
      "local user = {mouth_height = 0.25, vertical_tolerance_deg = 20}\n"
      "local level = {0, 0, 1}\n"
      "local function tip(x, y, z, f) return {xyz = {x, y, z}, forward = f} end\n"
      "local k, p = record.classify(tip(0, 0, 1.15, level), tip(0, 0, 1.2, level), user, 0.746)\n"
      "assert(k == 'mouth' and p[3] == 1.15, k)\n"
      "local tilted = {math.sin(math.rad(15)), 0, -math.cos(math.rad(15))}\n"
      "k, p = record.classify(tip(0.5, 0, 0.80, level), tip(0.5, -0.05, 0.76, tilted), user, 0.746)\n"
      "assert(k == 'plate' and p[2] == -0.05, k)\n"
      "local steep = {math.sin(math.rad(25)), 0, -math.cos(math.rad(25))}\n"
      "k, p = record.classify(tip(0.6, 0, 0.75, level), tip(0.5, 0, 0.8, steep), user, 0.746)\n"
      "assert(k == 'edge' and p[1] == 0.6, k)")));
  // With the real arm at home: the tips classify (the home pose is over the plate, not at the mouth).
  ASSERT_TRUE(feedsim::test::ok(run("local record = require('feeding.record')\n"
                   "local k = record.classify(arm.tip('spoon'), arm.tip('pusher'),\n"
                   "                          {mouth_height = 0.25, vertical_tolerance_deg = 20}, 0.746)\n"
                   "assert(k ~= 'mouth', k)")));
}

}  // namespace
}  // namespace feedsim
