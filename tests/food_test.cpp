// The food model (food.hpp) and its state in a world (food_state.hpp): particle volume, count and
// mass, the starting heap, the scene's food checks, freezing, cohesion, fates and sleeping.
#include <gtest/gtest.h>

#include "test_util.hpp"

#include <cmath>

#include "feedsim/food.hpp"
#include "feedsim/food_state.hpp"
#include "feedsim/scene.hpp"
#include "feedsim/scene_model.hpp"

namespace feedsim {
namespace {

FoodDef papersMeal() {
  FoodDef d;
  d.volume_ml = 350;  // 1.5 cups
  return d;
}

TEST(FoodModel, ThePapersOneAndAHalfCupsAre1857Particles) {
  const FoodDef d = papersMeal();
  EXPECT_EQ(FoodDef{}.volume_ml, 0.0);  // no food unless the scene asks
  EXPECT_NEAR(foodParticleVolume(d), M_PI / 6 * 0.006 * 0.006 * 0.006 / 0.6, 1e-15);
  EXPECT_NEAR(foodParticleVolume(d) * 1e9, 188.5, 0.1);  // mm^3
  EXPECT_EQ(foodParticleCount(d), 1857);
  EXPECT_NEAR(foodParticleMass(d) * 1e3, 0.198, 0.001);  // g
  FoodDef none;
  none.volume_ml = 0;
  EXPECT_EQ(foodParticleCount(none), 0);
}

TEST(FoodModel, TheParticleCountIsLimited) {
  FoodDef d;
  d.volume_ml = 5000;
  d.diameter = 0.002;  // both in range, but 1.1 million particles
  ASSERT_FALSE(feedsim::test::ok(validate(d)));
  EXPECT_EQ(validate(d).error().message.rfind("food: ", 0), 0u) << validate(d).error().message;
  EXPECT_NE(validate(d).error().message.find("particles (volume_ml 5000, diameter 0.002) are over the limit of 20000"), std::string::npos)
      << validate(d).error().message;
}

TEST(FoodModel, ValidateNamesTheField) {
  FoodDef d;
  d.diameter = 0;
  ASSERT_FALSE(feedsim::test::ok(validate(d)));
  EXPECT_EQ(validate(d).error().message, "food.diameter must be in [0.002, 0.02] m (got 0)");
  d = FoodDef{};
  d.cohesion = -1;
  EXPECT_NE(validate(d).error().message.find("food.cohesion"), std::string::npos);
  d = FoodDef{};
  d.volume_ml = -5;
  EXPECT_NE(validate(d).error().message.find("food.volume_ml"), std::string::npos);
  EXPECT_TRUE(feedsim::test::ok(validate(FoodDef{})));
}

TEST(FoodModel, LayoutIsADeterministicHeapWithoutOverlaps) {
  const FoodDef d = papersMeal();
  const PlateDef plate;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.5, -0.05, 0.746);
  const auto a = foodLayout(d, plate, T, 1), b = foodLayout(d, plate, T, 1), c = foodLayout(d, plate, T, 2);
  ASSERT_EQ(a.size(), 1857u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double top = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector3d q = T.inverse() * a[i];
    EXPECT_GE(q.z(), d.diameter / 2);  // on or above the floor
    EXPECT_LE(std::hypot(q.x(), q.y()), d.spread * plate.inner_radius);
    top = std::max(top, q.z());
    for (size_t j = i + 1; j < a.size(); ++j) ASSERT_GE((a[i] - a[j]).norm(), d.diameter) << i << " " << j;
  }
  EXPECT_LT(top, 0.03);  // a mound, not a tower
}

TEST(FoodScene, FieldsAreReadAndChecked) {
  auto s = loadSceneFile(defaultScenePath(), {{"food.volume_ml", 20.0}, {"food.cohesion", 0.0}});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s.value().food.volume_ml, 20.0);
  EXPECT_EQ(s.value().food.cohesion, 0.0);
  auto bad = loadSceneFile(defaultScenePath(), {{"food.diameter", 0.5}});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("food.diameter must be in [0.002, 0.02] m (got 0.5)"), std::string::npos)
      << bad.error().message;
  auto unknown = loadSceneFile(defaultScenePath(), {{"food.amount", 1.0}});
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("food.amount"), std::string::npos) << unknown.error().message;
}

SphereDef particle(double cohesion_weights = 0) {
  SphereDef s;
  s.radius = 0.003;
  s.mass = 2e-4;
  s.contact_group = "food";
  s.cohesion_n = cohesion_weights * s.mass * 9.81;
  return s;
}

void run(PhysicsWorld& w, double seconds) {
  for (int k = 0; k < static_cast<int>(seconds * 1000 + 0.5); ++k) w.step(0.001);
}

TEST(FoodPhysics, AFrozenBodyHoldsStillAndThawsToFall) {
  PhysicsWorld w;
  const BodyId b = w.addDynamicSphere("food/0", particle(), Eigen::Vector3d(0, 0, 1));
  w.freezeBody(b);
  EXPECT_TRUE(w.bodyFrozen(b));
  run(w, 0.2);
  EXPECT_EQ(w.bodyPose(b).translation().z(), 1.0);
  w.thawBody(b);
  EXPECT_FALSE(w.bodyFrozen(b));
  run(w, 0.2);
  EXPECT_NEAR(w.bodyPose(b).translation().z(), 1.0 - 0.5 * 9.81 * 0.2 * 0.2, 0.005);
}

TEST(FoodPhysics, CohesionHoldsAParticleUnderAnotherAndWeakCohesionDoesNot) {
  for (const double weights : {6.0, 0.5}) {
    PhysicsWorld w;
    const BodyId top = w.addDynamicSphere("food/0", particle(weights), Eigen::Vector3d(0, 0, 1));
    // Bullet reports sphere-sphere contacts only while they overlap: start 0.05 mm into it
    const BodyId hanging = w.addDynamicSphere("food/1", particle(weights), Eigen::Vector3d(0, 0, 1 - 0.00595));
    w.freezeBody(top);  // a fixed lump of food; the other one touches it from below
    run(w, 0.5);
    const double drop = 1 - 0.00595 - w.bodyPose(hanging).translation().z();
    if (weights > 1) EXPECT_LT(drop, 0.001) << "cohesion " << weights;
    else EXPECT_GT(drop, 0.1) << "cohesion " << weights;
  }
}

TEST(FoodPhysics, ContactsNameTheGroupAndLeaveOutPairsWithinIt) {
  PhysicsWorld w;
  w.addStaticBox("table", Eigen::Vector3d(1, 1, 0.02), Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.01)));
  w.addDynamicSphere("food/0", particle(), Eigen::Vector3d(0, 0, 0.003));
  w.addDynamicSphere("food/1", particle(), Eigen::Vector3d(0.006, 0, 0.003));
  run(w, 0.05);
  const auto c = w.contacts();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].a, "food");
  EXPECT_EQ(c[0].b, "table");
  EXPECT_NEAR(c[0].force, 2 * 2e-4 * 9.81, 2e-4);  // both particles' weight
  const auto g = w.groupContacts("food");
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].second, "table");
}

struct SceneFood : ::testing::Test {
  SceneModel scene = compileScene(loadSceneFile(defaultScenePath(), {{"food.volume_ml", 30.0}}).value()).value();
  PhysicsWorld world;
  SceneBodies bodies = populateWorld(scene, world).value();
  FoodState food{scene.def.food, scene.def.plate.shape, scene.def.plate.pose.transform(), 1, world};

  FoodView view() const {
    FoodView v;
    v.T_world_spoon_tip = world.linkPose(bodies.robot, scene.arm.linkIndex("spoon_tip"));
    v.mouth = scene.def.mouthPose().translation();
    return v;
  }
  void run(double seconds, const FoodView& v) {
    for (int t = 0; t < static_cast<int>(seconds * 100 + 0.5); ++t) {
      for (int k = 0; k < 10; ++k) world.step(0.001);
      food.update(world, v, 0.01);
    }
  }
};

TEST_F(SceneFood, TheHeapSettlesOnThePlateAndSleeps) {
  ASSERT_EQ(food.bodies().size(), 159u);
  run(1.0, view());
  const FoodCounts c = food.counts();
  EXPECT_EQ(c.initial, 159);
  EXPECT_EQ(c.on_plate, 159);
  EXPECT_EQ(food.awake(world), 0);
  EXPECT_GT(food.centralShare(world), 0.1);
}

TEST_F(SceneFood, AnArmBoxNearTheFoodThawsOnlyTheFoodNearIt) {
  run(0.5, view());
  ASSERT_EQ(food.awake(world), 0);
  // a pretend link over the middle of the heap: the particles under it thaw
  FoodView v = view();
  const Eigen::Vector3d c = scene.def.plate.pose.xyz + Eigen::Vector3d(0, 0, 0.01);
  FoodView::Link link{c - Eigen::Vector3d(0.01, 0.01, 0.01), c + Eigen::Vector3d(0.01, 0.01, 0.01), {}};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = c;
  link.boxes.emplace_back(T, Eigen::Vector3d(0.01, 0.01, 0.01));
  v.links.push_back(link);
  food.update(world, v, 0.01);
  EXPECT_GT(food.awake(world), 0);
  EXPECT_LT(food.awake(world), 80);
}

TEST_F(SceneFood, TheCountsFollowEveryChangeOfFate) {
  run(0.3, view());
  auto recount = [&] {
    FoodCounts c;
    c.initial = static_cast<int>(food.bodies().size());
    for (size_t i = 0; i < food.bodies().size(); ++i) switch (food.fate(i)) {
        case FoodFate::OnPlate: ++c.on_plate; break;
        case FoodFate::OnSpoon: ++c.on_spoon; break;
        case FoodFate::Delivered: ++c.delivered; break;
        case FoodFate::Spilled: ++c.spilled; break;
        case FoodFate::OnFace: ++c.on_face; break;
      }
    return c;
  };
  auto expectSame = [](const FoodCounts& a, const FoodCounts& b) {
    EXPECT_EQ(a.initial, b.initial);
    EXPECT_EQ(a.on_plate, b.on_plate);
    EXPECT_EQ(a.on_spoon, b.on_spoon);
    EXPECT_EQ(a.delivered, b.delivered);
    EXPECT_EQ(a.spilled, b.spilled);
    EXPECT_EQ(a.on_face, b.on_face);
  };
  // a pretend bowl over half of the heap (its fates turn on_spoon), then the mouth there too
  // (delivered), then the bowl away (the rest on the plate again)
  FoodView v = view();
  v.T_world_spoon_tip = Eigen::Isometry3d(Eigen::Translation3d(scene.def.plate.pose.xyz + Eigen::Vector3d(0, 0, 0.02)));
  food.update(world, v, 0.01);
  expectSame(food.counts(), recount());
  EXPECT_GT(food.counts().on_spoon, 0);
  v.mouth = v.T_world_spoon_tip.translation() + Eigen::Vector3d(0, 0.005, -0.01);
  food.update(world, v, 0.01);
  expectSame(food.counts(), recount());
  EXPECT_GT(food.counts().delivered, 0);
  run(0.2, view());
  expectSame(food.counts(), recount());
  EXPECT_EQ(food.counts().on_spoon, 0);
}

}  // namespace
}  // namespace feedsim
