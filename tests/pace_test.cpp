// The pace of a meal (feedsim/pace.hpp, MealStats::pace): the windowed maximum on synthetic bite
// times, the regrouping cut out of the timeline, the meal's start and finish.
#include <gtest/gtest.h>

#include "feedsim/meal_recorder.hpp"
#include "feedsim/pace.hpp"

namespace feedsim {
namespace {

TEST(Pace, WindowedMaximumCountsTheBusiestMinute) {
  // Bites every 15 s, then a burst of five in 40 s, then every 20 s.
  const std::vector<double> t = {0, 15, 30, 45, 100, 110, 120, 130, 140, 160, 180, 200};
  const WindowMax m = maxInWindow(t, 60.0);
  EXPECT_EQ(m.count, 5);  // [100, 160): 100, 110, 120, 130, 140; 160 is the next window's
  EXPECT_DOUBLE_EQ(m.start, 100.0);
}

TEST(Pace, TheWindowIsHalfOpenAndTheEarliestWindowWinsATie) {
  EXPECT_EQ(maxInWindow({0, 60, 120}, 60.0).count, 1);  // a bite exactly 60 s later is the next window's
  EXPECT_EQ(maxInWindow({0, 59.999, 120}, 60.0).count, 2);
  const WindowMax tie = maxInWindow({10, 20, 200, 210}, 60.0);
  EXPECT_EQ(tie.count, 2);
  EXPECT_DOUBLE_EQ(tie.start, 10.0);
}

TEST(Pace, NoBitesAndFewerThanAWindow) {
  const WindowMax none = maxInWindow({}, 60.0);
  EXPECT_EQ(none.count, 0);
  EXPECT_LT(none.start, 0.0);
  EXPECT_EQ(maxInWindow({5}, 60.0).count, 1);
  EXPECT_EQ(maxInWindow({1, 2, 3}, 60.0).count, 3);  // a meal shorter than the window counts all
}

TEST(Pace, CuttingSpansShiftsTheLaterTimes) {
  const std::vector<TimeSpan> cut = {{10, 30}, {50, 55}};
  const std::vector<double> out = cutOut({5, 10, 20, 30, 40, 52, 60}, cut);
  const std::vector<double> want = {5, 10, 10, 10, 20, 30, 35};  // inside a span: its start
  ASSERT_EQ(out.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_DOUBLE_EQ(out[i], want[i]) << i;
  EXPECT_EQ(cutOut({1, 2}, {}), (std::vector<double>{1, 2}));
}

MealStats mealWithBites(const std::vector<double>& times) {
  MealStats m;
  for (double t : times) m.mouth_bites.push_back({t, 10});
  return m;
}

TEST(Pace, RegroupingTimeTakenOutRaisesTheMaximum) {
  // Four bites 12 s apart, a 65 s regroup, four more: no minute holds more than four bites, but
  // with the regroup's time cut out the bites after it come 9 s after the last before it.
  MealStats m = mealWithBites({20, 32, 44, 56, 130, 142, 154, 166});
  m.first_eat_t = 10.0;
  m.regrouping.stepStarted(60, "go_back");
  m.regrouping.stepStarted(70, "to_bottom");
  m.regrouping.stepStarted(90, "regroup");
  m.regrouping.stepStarted(125, "to_plate");
  m.t = 200.0;
  const Pace p = m.pace();
  EXPECT_EQ(p.max.count, 4);
  EXPECT_DOUBLE_EQ(p.max.start, 20.0);
  EXPECT_DOUBLE_EQ(p.regrouping_s, 65.0);
  EXPECT_EQ(p.max_excluding_regrouping.count, 6);  // cut times 20, 32, 44, 56, 65, 77 in [20, 80)
  EXPECT_DOUBLE_EQ(p.max_excluding_regrouping.start, 20.0);
  EXPECT_DOUBLE_EQ(p.mean_per_min, 8.0 / ((166.0 - 10.0) / 60.0));
  EXPECT_DOUBLE_EQ(p.mean_excluding_regrouping, 8.0 / ((166.0 - 65.0 - 10.0) / 60.0));
  EXPECT_EQ(p.bite_particles, (std::vector<int>(8, 10)));
}

TEST(Pace, AnOpenRegroupingEndsNowAndTheStartFallsBackToTheFirstKey) {
  MealStats m = mealWithBites({30, 40});
  m.first_key_t = 5.0;  // no Eat press: a manual-control meal
  m.regrouping.stepStarted(50, "to_bottom");
  m.t = 80.0;
  m.finish_t = 45.0;
  const Pace p = m.pace();
  EXPECT_DOUBLE_EQ(p.start, 5.0);
  ASSERT_EQ(p.regrouping.size(), 1u);
  EXPECT_DOUBLE_EQ(p.regrouping[0].end, 80.0);
  EXPECT_DOUBLE_EQ(p.finish, 40.0);
  EXPECT_DOUBLE_EQ(p.max_excluding_regrouping.start, 30.0);

  const Pace none = MealStats{}.pace();
  EXPECT_LT(none.start, 0.0);
  EXPECT_EQ(none.mean_per_min, 0.0);
  EXPECT_LT(none.finish, 0.0);
  EXPECT_LT(none.max.start, 0.0);
}

TEST(Pace, AGoBackAloneIsNotRegrouping) {
  // An empty scoop retried (Gather once: go_back, then Eat) is not regrouping; go_back, to_bottom
  // and regroup with the waits between them are, up to the next other step; steps that start
  // at one time leave no span.
  RegroupingClock c;
  c.stepStarted(10, "to_plate");
  c.stepStarted(20, "go_back");
  c.stepStarted(25, "to_plate");  // retried
  c.stepStarted(40, "go_back");
  c.stepStarted(44, "to_bottom");
  c.stepStarted(52, "regroup");
  c.stepStarted(80, "to_plate");
  c.stepStarted(90, "go_back");
  c.stepStarted(90, "to_plate");
  c.stepStarted(100, "to_bottom");  // open at the end
  const std::vector<TimeSpan> s = c.spans(130);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].start, 40.0);
  EXPECT_DOUBLE_EQ(s[0].end, 80.0);
  EXPECT_DOUBLE_EQ(s[1].start, 100.0);
  EXPECT_DOUBLE_EQ(s[1].end, 130.0);
  EXPECT_TRUE(RegroupingClock{}.spans(10).empty());
}

}  // namespace
}  // namespace feedsim
