// The within-tick force stop's test (motion/contact_push.hpp): a command leading into the force
// the contacts exert pushes into them; riding a surface, the horizontal force its sliding friction
// explains does not count.
#include <gtest/gtest.h>

#include "motion/contact_push.hpp"

namespace feedsim {
namespace {

TEST(ContactPush, ACommandIntoTheForcePushesAndOneAwayFromItDoesNot) {
  const Eigen::Vector3d wall(-10.0, 0.0, 0.0);  // a wall ahead of a tool moving along +x
  EXPECT_TRUE(pushesInto(wall, {0.03, 0.0, 0.0}, false, 0.5));
  EXPECT_FALSE(pushesInto(wall, {-0.03, 0.0, 0.0}, false, 0.5));
  EXPECT_FALSE(pushesInto(wall, {0.0, 0.03, 0.0}, false, 0.5)) << "along the wall";
  EXPECT_TRUE(pushesInto({0.0, 0.0, 11.0}, {0.03, 0.0, -0.001}, true, 0.5)) << "down into the floor it rides";
}

// Issue 16's sweep: a regroup riding the plate floor at 11 N (a particle pinched under the pusher),
// its friction 2.3 N against the way: stopped within every tick as a push, the pusher stood still
// and the arc ended on its tracking error.
TEST(ContactPush, RidingASurfaceItsSlidingFrictionIsNotAPush) {
  const Eigen::Vector3d riding(-1.6, -1.6, 11.0);
  const Eigen::Vector3d along(0.03, 0.04, 0.0);
  EXPECT_FALSE(pushesInto(riding, along, true, 0.5));
  EXPECT_TRUE(pushesInto(riding, along, false, 0.5)) << "not riding: the whole force counts";
  EXPECT_TRUE(pushesInto(riding, along, true, 0.0)) << "no friction allowed";
  // More horizontal force than friction explains (the plate's wall ahead) still counts.
  EXPECT_TRUE(pushesInto({-8.0, -6.0, 4.0}, along, true, 0.5));
  // A surface pulling down explains no friction.
  EXPECT_TRUE(pushesInto({-1.6, -1.6, -1.0}, along, true, 0.5));
}

}  // namespace
}  // namespace feedsim
