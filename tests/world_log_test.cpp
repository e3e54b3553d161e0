// The world log (world_log.hpp, PhysicsWorld::setLog): what is done to a world and its steps,
// replayed into a world built the same way, end in the same state bit for bit (worldDigest),
// whole or in pieces; a world that differs is refused before anything is applied; a session
// records its world from when it is built to its end.
#include <gtest/gtest.h>

#include "feedsim/run.hpp"
#include "feedsim/scene_model.hpp"
#include "feedsim/world_log.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

// The default scene's world with a small heap of spheres on the plate, some frozen.
struct Built {
  SceneModel scene = compileScene(loadSceneFile(defaultScenePath()).value()).value();
  PhysicsWorld world;
  std::vector<BodyId> spheres;
  explicit Built(int n = 12) {
    EXPECT_TRUE(populateWorld(scene, world).ok());
    const Eigen::Vector3d plate = scene.def.plate.pose.transform().translation();
    for (int i = 0; i < n; ++i)
      spheres.push_back(world.addDynamicSphere("s" + std::to_string(i), 0.003, 2e-4,
                                               plate + Eigen::Vector3d(0.007 * (i % 4), 0.007 * (i / 4), 0.0035 + 0.001 * i)));
    for (int i = 0; i < n; i += 3) world.freezeBody(spheres[static_cast<size_t>(i)]);
  }
};

// Moves the arm, sets a sphere's velocity, freezes, thaws and removes spheres, with steps between: the recorded session.
void drive(Built& b) {
  const int nq = b.scene.arm.nq;
  for (int k = 0; k < 30; ++k) {
    b.world.setJointVelocityTargets(b.world.robotAt(0), Eigen::VectorXd::Constant(nq, 0.2 * std::sin(0.3 * k)));
    if (k == 5) b.world.thawBody(b.spheres[0]);
    if (k == 9) b.world.freezeBody(b.spheres[1]);
    if (k == 11) b.world.setBodyVelocity(b.spheres[4], {0.05, 0.0, 0.1}, {0.0, 0.0, 20.0});
    if (k == 14) b.world.removeBody(b.spheres[2]);
    if (k == 20) b.world.setJointPositions(b.world.robotAt(0), b.scene.home);
    for (int s = 0; s < 3; ++s) b.world.step(0.001);
  }
}

// drive() in a fresh world, recorded into `log`.
void record(WorldLog& log) {
  Built a;
  a.world.setLog(&log);
  drive(a);
  a.world.setLog(nullptr);
}

TEST(WorldLog, ReplayEndsInTheRecordedStateBitForBit) {
  WorldLog log;
  std::string recorded;
  {
    Built a;
    a.world.setLog(&log);
    drive(a);
    recorded = worldDigest(a.world);
  }  // the world's end closes the log
  EXPECT_EQ(log.endDigest(), recorded);
  EXPECT_EQ(log.steps(), 90);
  EXPECT_NEAR(log.simTime(), 0.09, 1e-12);
  Built b;
  EXPECT_EQ(worldDigest(b.world), log.startDigest());
  ASSERT_TRUE(feedsim::test::ok(log.replay(b.world)));
  EXPECT_EQ(worldDigest(b.world), recorded);
}

TEST(WorldLog, ReplayInPiecesIsTheWholeReplay) {
  WorldLog log;
  record(log);
  long long seen = 0;
  Built b;
  ASSERT_TRUE(feedsim::test::ok(log.replay(b.world, 0, 40, [&](long long i) { EXPECT_EQ(i, seen++); })));
  EXPECT_EQ(seen, 40);
  EXPECT_NE(worldDigest(b.world), log.endDigest());
  ASSERT_TRUE(feedsim::test::ok(log.replay(b.world, 40, 41)));
  ASSERT_TRUE(feedsim::test::ok(log.replay(b.world, 41)));
  EXPECT_EQ(worldDigest(b.world), log.endDigest());
}

TEST(WorldLog, WithoutTheChangesTheReplayDiverges) {
  // The digest sees the changes: the same steps without them end elsewhere.
  WorldLog log;
  record(log);
  Built b;
  for (long long i = 0; i < log.steps(); ++i) b.world.step(0.001);
  EXPECT_NE(worldDigest(b.world), log.endDigest());
}

TEST(WorldLog, ADifferentWorldIsRefused) {
  WorldLog log;
  record(log);
  Built fewer(11);
  const Status s = log.replay(fewer.world);
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_NE(s.error().message.find("the world has"), std::string::npos) << s.error().message;
  EXPECT_EQ(fewer.world.time(), 0.0);  // nothing applied
  Built moved;
  moved.world.step(0.001);
  const Status t = log.replay(moved.world);
  ASSERT_FALSE(feedsim::test::ok(t));
  EXPECT_NE(t.error().message.find("state differs"), std::string::npos) << t.error().message;
}

TEST(WorldLog, ASessionRecordsItsWorldToTheEnd) {
  const std::string dir = test::tempDir();
  const std::string scenario = test::writeFile(dir + "/hold.lua", "set_scene('food.volume_ml', 5)\nwait(0.3)\n");
  WorldLog log;
  RunOptions o;
  o.world_log = &log;
  int ticks = 0;
  o.after_tick = [&](const Session&) { return ++ticks < 20; };  // ends the run after 20 ticks
  const RunResult r = runScenario(scenario, o);
  ASSERT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(ticks, 20);
  EXPECT_NEAR(r.sim_time, 0.2, 1e-9);
  EXPECT_GT(r.setup_time, 0.0);
  EXPECT_LT(r.setup_time, r.wall_time);
  EXPECT_EQ(log.steps(), 20 * std::lround(ControllerDef{}.control_dt / ControllerDef{}.physics_dt));
  EXPECT_FALSE(log.endDigest().empty());
  FoodDef food;
  food.volume_ml = 5;
  EXPECT_EQ(log.bodyCount(), 4 + foodParticleCount(food));  // table, plate floor, plate, head, the food
}

}  // namespace
}  // namespace feedsim
