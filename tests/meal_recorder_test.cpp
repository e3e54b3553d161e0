// The meal recorder (feedsim/meal_recorder.hpp) on scripted ticks, without a world: a delivery is
// one bite at the mouth per visit of the spoon, whatever it takes; bites follow the scoops
// started; the meal is finished at <= 10 % left; the series is sampled once per period with the
// period's largest forces by kind; a regroup's share is taken at its start and its end; the
// first presses start the meal.
#include <gtest/gtest.h>

#include <cmath>

#include "feedsim/meal_recorder.hpp"

namespace feedsim {
namespace {

const Eigen::Vector3d kMouth(0.0, 0.3, 1.15);
constexpr double kReach = 0.03;  // m

MealRecorderDef def() {
  MealRecorderDef d;
  d.robot_links = {"link_1", "link_6", "spoon", "pusher", "spoon_tip"};
  d.mouth = kMouth;
  d.mouth_reach = kReach;
  d.control_dt = 0.01;
  return d;
}

FoodCounts counts(int delivered, int spilled = 0) {
  FoodCounts f;
  f.initial = 100;
  f.delivered = delivered;
  f.spilled = spilled;
  f.on_plate = 100 - delivered - spilled;
  return f;
}

// The spoon's tip `d` m from the mouth (along -y).
Eigen::Vector3d tipAt(double d) { return kMouth - Eigen::Vector3d(0.0, d, 0.0); }

MealRecorder withFood() {
  MealRecorder m(def());
  m.setFood(counts(0), [] { return 0.5; });
  return m;
}

Contact touch(const std::string& a, const std::string& b, double force) {
  Contact c;
  c.a = a;
  c.b = b;
  c.force = force;
  return c;
}

TEST(MealRecorder, ADeliveryIsOneBiteAtTheMouthPerVisit) {
  MealRecorder m = withFood();
  m.food(10.00, 3, tipAt(0.0), counts(3));
  m.food(10.01, 2, tipAt(0.01), counts(5));                 // the same visit
  m.food(10.02, 0, tipAt(kReach + 0.019), counts(5));       // still within reach + 2 cm
  m.food(10.03, 1, tipAt(0.0), counts(6));                  // still the same visit
  ASSERT_EQ(m.stats().mouth_bites.size(), 1u);
  EXPECT_EQ(m.stats().mouth_bites[0].t, 10.00);
  EXPECT_EQ(m.stats().mouth_bites[0].particles, 6);
  m.food(10.04, 0, tipAt(kReach + 0.021), counts(6));       // the spoon has left
  m.food(10.05, 0, tipAt(0.0), counts(6));                  // back, but nothing delivered yet
  EXPECT_EQ(m.stats().mouth_bites.size(), 1u);
  m.food(12.50, 4, tipAt(0.0), counts(10));
  ASSERT_EQ(m.stats().mouth_bites.size(), 2u);
  EXPECT_EQ(m.stats().mouth_bites[1].t, 12.50);
  EXPECT_EQ(m.stats().mouth_bites[1].particles, 4);
  EXPECT_EQ(m.stats().last_delivery_t, 12.50);
  EXPECT_EQ(m.stats().food.delivered, 10);
}

TEST(MealRecorder, BitesFollowTheScoopsStarted) {
  MealRecorder m = withFood();
  m.food(1.0, 2, tipAt(0.0), counts(2));  // delivered before any scoop: a bite of its own
  m.event(3.0, "start", "scoop");
  m.event(4.0, "start", "to_mouth");
  m.food(6.0, 5, tipAt(0.0), counts(7));
  m.event(8.0, "start", "scoop");
  ASSERT_EQ(m.stats().bites.size(), 3u);
  EXPECT_EQ(m.stats().bites[0].t, 1.0);
  EXPECT_EQ(m.stats().bites[0].delivered, 2);
  EXPECT_EQ(m.stats().bites[1].t, 3.0);
  EXPECT_EQ(m.stats().bites[1].delivered, 5);
  EXPECT_EQ(m.stats().bites[2].delivered, 0);
  EXPECT_EQ(m.stats().successfulBites(), 2);
}

TEST(MealRecorder, TheMealIsFinishedWithAtMostATenthLeft) {
  MealRecorder m = withFood();
  m.food(100.0, 0, tipAt(0.5), counts(80, 9));  // 11 % left
  EXPECT_EQ(m.stats().finish_t, -1.0);
  m.food(101.0, 1, tipAt(0.0), counts(81, 9));  // 10 % left
  EXPECT_EQ(m.stats().finish_t, 101.0);
  m.food(102.0, 5, tipAt(0.0), counts(86, 9));
  EXPECT_EQ(m.stats().finish_t, 101.0) << "the first time only";
}

TEST(MealRecorder, WithoutFoodOnlyBitesAndForcesAreKept) {
  MealRecorder m(def());
  m.event(1.0, "start", "scoop");
  m.event(2.0, "start", "regroup");
  m.event(3.0, "end", "regroup");
  for (int k = 1; k <= 100; ++k) m.tick(0.01 * k, {});
  EXPECT_EQ(m.stats().bites.size(), 1u);
  EXPECT_TRUE(m.stats().regroups.empty());
  EXPECT_EQ(m.stats().series.t.size(), 1u);
  EXPECT_TRUE(m.stats().series.food.empty());
  EXPECT_EQ(m.stats().food.initial, 0);
}

TEST(MealRecorder, TheSeriesIsSampledOncePerPeriod) {
  MealRecorder m = withFood();
  for (int k = 1; k <= 250; ++k) {
    const double t = 0.01 * k;
    std::vector<Contact> peaks;
    if (k == 50) peaks = {touch("plate/floor", "spoon", 2.0), touch("head/face", "link_6", 0.4)};
    if (k == 60) peaks = {touch("plate/wall", "spoon", 3.0), touch("link_1", "table", 7.0)};
    if (k == 70) peaks = {touch("link_6", "plate", 9.0),       // an arm link on the plate: not a utensil's
                          touch("link_1", "link_6", 9.0),      // within the robot
                          touch("food/12", "plate", 9.0)};     // nothing of the robot
    if (k == 150) peaks = {touch("pusher", "plate/rim", 1.5)};
    m.tick(t, peaks);
    EXPECT_EQ(m.stats().t, t);
  }
  const MealSeries& s = m.stats().series;
  ASSERT_EQ(s.t.size(), 2u) << "a sample at the end of each whole second";
  EXPECT_NEAR(s.t[0], 1.0, 1e-12);
  EXPECT_NEAR(s.t[1], 2.0, 1e-12);
  EXPECT_EQ(s.utensil_plate_n, (std::vector<double>{3.0, 1.5}));
  EXPECT_EQ(s.arm_head_n, (std::vector<double>{0.4, 0.0}));
  EXPECT_EQ(s.arm_table_n, (std::vector<double>{7.0, 0.0}));
  EXPECT_EQ(s.food.size(), 2u);
}

TEST(MealRecorder, ARegroupsShareIsTakenAtItsStartAndItsEnd) {
  double share = 0.25;
  MealRecorder m(def());
  m.setFood(counts(0), [&share] { return share; });
  m.event(2.0, "start", "regroup");
  share = 0.5;
  m.event(3.0, "end", "to_plate");  // another step's end does not close it
  share = 0.75;
  m.event(5.0, "end", "regroup");
  m.event(6.0, "start", "regroup");
  share = 0.125;
  m.event(7.0, "interrupted", "regroup");
  m.event(8.0, "stopped", "regroup");  // none running: nothing
  ASSERT_EQ(m.stats().regroups.size(), 2u);
  const RegroupShare& r = m.stats().regroups[0];
  EXPECT_EQ(r.t_start, 2.0);
  EXPECT_EQ(r.t_end, 5.0);
  EXPECT_EQ(r.central_before, 0.25);
  EXPECT_EQ(r.central_after, 0.75);
  EXPECT_EQ(m.stats().regroups[1].central_before, 0.75);
  EXPECT_EQ(m.stats().regroups[1].central_after, 0.125);
}

TEST(MealRecorder, TheFirstPressesStartTheMeal) {
  MealRecorder m(def());
  m.key({1.0, Key::Gather, false, 0});
  EXPECT_EQ(m.stats().first_key_t, -1.0) << "a release is no press";
  m.key({1.5, Key::Gather, true, 0});
  m.key({2.0, Key::Eat, false, 0});
  EXPECT_EQ(m.stats().first_key_t, 1.5);
  EXPECT_EQ(m.stats().first_eat_t, -1.0);
  m.key({3.0, Key::Eat, true, 0});
  m.key({4.0, Key::Eat, true, 0});
  EXPECT_EQ(m.stats().first_eat_t, 3.0);
  EXPECT_EQ(m.stats().first_key_t, 1.5);
  EXPECT_EQ(m.stats().pace().start, 3.0) << "the meal starts at the first Eat press";
}

}  // namespace
}  // namespace feedsim
