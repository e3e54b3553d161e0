// Tests for feedsim/circle_fit.hpp: exact and noisy plate edges, tilted planes, refusals.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "feedsim/circle_fit.hpp"

namespace {

using Eigen::Vector3d;
using feedsim::fitCircle;

// `n` points on the circle (centre c, radius r, plane through c spanned by the first two columns
// of R) at angles from a0 to a1 (rad), evenly spaced.
std::vector<Vector3d> arc(const Vector3d& c, double r, int n, double a0, double a1,
                          const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  std::vector<Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const double a = n == 1 ? a0 : a0 + (a1 - a0) * i / (n - 1);
    pts.push_back(c + r * (std::cos(a) * R.col(0) + std::sin(a) * R.col(1)));
  }
  return pts;
}

constexpr double kPi = std::numbers::pi;

TEST(CircleFit, ExactPointsOnPlateSizedCircles) {
  const Vector3d centre(0.42, -0.17, 0.73);
  for (double r : {0.08, 0.105, 0.13}) {
    for (int n : {3, 4, 5, 8, 12}) {
      for (const auto& [a0, a1] : {std::pair{0.0, kPi / 2}, std::pair{0.3, 2.0}, std::pair{-1.0, 4.0}}) {
        const auto fit = fitCircle(arc(centre, r, n, a0, a1));
        ASSERT_TRUE(fit) << fit.error().message;
        EXPECT_LT((fit->centre - centre).norm(), 1e-9) << "r " << r << " n " << n;
        EXPECT_NEAR(fit->radius, r, 1e-9);
        EXPECT_NEAR(fit->normal.z(), 1.0, 1e-12);
        EXPECT_LT(fit->rms_error, 1e-9);
      }
    }
  }
}

TEST(CircleFit, TiltedPlane) {
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, Vector3d::UnitZ()) * Eigen::AngleAxisd(0.4, Vector3d(1, 1, 0).normalized())).toRotationMatrix();
  const Vector3d centre(-0.3, 0.5, 0.8);
  for (int n : {3, 4, 8}) {
    const auto fit = fitCircle(arc(centre, 0.105, n, 0.2, 0.2 + kPi));
    ASSERT_TRUE(fit);
    const auto tilted = fitCircle(arc(centre, 0.105, n, 0.2, 0.2 + kPi, R));
    ASSERT_TRUE(tilted) << tilted.error().message;
    EXPECT_LT((tilted->centre - centre).norm(), 1e-9);
    EXPECT_NEAR(tilted->radius, 0.105, 1e-9);
    EXPECT_NEAR(std::abs(tilted->normal.dot(R.col(2))), 1.0, 1e-12);
    EXPECT_GE(tilted->normal.z(), 0.0);
    EXPECT_NEAR(tilted->normal.norm(), 1.0, 1e-12);
  }
  // A plane tilted past vertical still gets an upward normal.
  const Eigen::Matrix3d flip = Eigen::AngleAxisd(2.5, Vector3d::UnitX()).toRotationMatrix();
  const auto fit = fitCircle(arc(centre, 0.08, 5, 0.0, 2.0, flip));
  ASSERT_TRUE(fit);
  EXPECT_GE(fit->normal.z(), 0.0);
  EXPECT_NEAR(std::abs(fit->normal.dot(flip.col(2))), 1.0, 1e-12);
}

// Points with uniform noise of +-`noise` (m) in every coordinate; `trials` random start angles.
// Returns the worst of the centre and radius errors (m).
double worstError(double r, int n, double span, double noise, int trials, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-noise, noise);
  const Vector3d centre(0.5, 0.1, 0.75);
  double worst = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    const double a0 = std::uniform_real_distribution<double>(0.0, 2 * kPi)(rng);
    auto pts = arc(centre, r, n, a0, a0 + span);
    for (auto& p : pts) p += Vector3d(u(rng), u(rng), u(rng));
    const auto fit = fitCircle(pts);
    EXPECT_TRUE(fit) << fit.error().message;
    if (!fit) return 1.0;
    EXPECT_LT(fit->rms_error, 2 * noise);
    worst = std::max({worst, (fit->centre - centre).norm(), std::abs(fit->radius - r)});
  }
  return worst;
}

// +-1 mm noise, 3, 4 and 8 points spread around the plate (evenly, or over 240 degrees): the
// centre and radius are within 2 mm (50000 random trials per case peak at 1.8 mm).
TEST(CircleFit, NoisyPointsAroundThePlateWithinTwoMillimetres) {
  std::mt19937 rng(7);
  for (double r : {0.08, 0.105, 0.13})
    for (int n : {3, 4, 8})
      for (double span : {4 * kPi / 3, 2 * kPi * (n - 1) / n})
        EXPECT_LT(worstError(r, n, span, 0.001, 200, rng), 0.002) << "r " << r << " n " << n << " span " << span;
}

// A quarter circle is ill-conditioned: with 3 points the fit is their circumcircle, and +-1 mm of
// noise moves the centre by up to ~8 mm (the sagitta is only 3 cm). With +-0.1 mm it is within
// 2 mm, and at +-1 mm the fit is still the geometric least-squares optimum.
TEST(CircleFit, NoisyQuarterCircle) {
  std::mt19937 rng(11);
  for (double r : {0.08, 0.105, 0.13})
    for (int n : {3, 4, 8})
      EXPECT_LT(worstError(r, n, kPi / 2, 0.0001, 200, rng), 0.002) << "r " << r << " n " << n;

  std::uniform_real_distribution<double> u(-0.001, 0.001);
  for (int n : {3, 4, 8}) {
    auto pts = arc(Vector3d(0.2, 0.3, 0.7), 0.105, n, 0.4, 0.4 + kPi / 2);
    for (auto& p : pts) p += Vector3d(u(rng), u(rng), 0.0);  // keep the plane horizontal
    const auto fit = fitCircle(pts);
    ASSERT_TRUE(fit);
    auto cost = [&](const Vector3d& c, double radius) {
      double sum = 0.0;
      for (const auto& p : pts) sum += std::pow((p - c).head<2>().norm() - radius, 2);
      return sum;
    };
    const double best = cost(fit->centre, fit->radius);
    if (n == 3) {
      EXPECT_LT(best, 1e-24);  // through all three points
    }
    for (const Vector3d& d : {Vector3d(1e-6, 0, 0), Vector3d(-1e-6, 0, 0), Vector3d(0, 1e-6, 0), Vector3d(0, -1e-6, 0)})
      EXPECT_GE(cost(fit->centre + d, fit->radius), best);
    EXPECT_GE(cost(fit->centre, fit->radius + 1e-6), best);
    EXPECT_GE(cost(fit->centre, fit->radius - 1e-6), best);
  }
}

TEST(CircleFit, RmsErrorMeasuresDistanceToTheCircle) {
  // Four points on a circle of radius 0.1, then two pushed 1 mm outward radially: the fit lies
  // between, and the RMS error is positive and below 1 mm.
  auto pts = arc(Vector3d::Zero(), 0.1, 8, 0.0, 7 * kPi / 4);
  pts[0] *= 1.01;
  pts[4] *= 1.01;
  const auto fit = fitCircle(pts);
  ASSERT_TRUE(fit);
  EXPECT_GT(fit->rms_error, 0.0);
  EXPECT_LT(fit->rms_error, 0.001);
  EXPECT_GT(fit->radius, 0.1);
  EXPECT_LT(fit->radius, 0.101);
}

TEST(CircleFit, Deterministic) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.001, 0.001);
  auto pts = arc(Vector3d(0.1, 0.2, 0.3), 0.1, 6, 0.0, 3.0);
  for (auto& p : pts) p += Vector3d(noise(rng), noise(rng), noise(rng));
  const auto a = fitCircle(pts), b = fitCircle(pts);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->centre, b->centre);
  EXPECT_EQ(a->radius, b->radius);
  EXPECT_EQ(a->normal, b->normal);
  EXPECT_EQ(a->rms_error, b->rms_error);
}

TEST(CircleFit, RefusesTooFewPoints) {
  EXPECT_EQ(fitCircle({}).error().message, "3 edge points are needed to fit the plate (got 0)");
  EXPECT_EQ(fitCircle({Vector3d(0, 0, 0), Vector3d(0.1, 0, 0)}).error().message,
            "3 edge points are needed to fit the plate (got 2)");
}

TEST(CircleFit, RefusesCollinearPoints) {
  const std::string msg = "the edge points are nearly collinear: record points further apart around the plate";
  EXPECT_EQ(fitCircle({Vector3d(0, 0, 0), Vector3d(0.05, 0, 0), Vector3d(0.1, 0, 0)}).error().message, msg);
  EXPECT_EQ(fitCircle({Vector3d(0, 0, 0), Vector3d(0.05, 0.0001, 0), Vector3d(0.1, 0, 0.0002)}).error().message, msg);
  // A 10 degree arc is too flat; a 45 degree arc is fine.
  EXPECT_EQ(fitCircle(arc(Vector3d::Zero(), 0.1, 3, 0.0, 10 * kPi / 180)).error().message, msg);
  EXPECT_EQ(fitCircle(arc(Vector3d::Zero(), 0.1, 6, 0.0, 10 * kPi / 180)).error().message, msg);
  EXPECT_TRUE(fitCircle(arc(Vector3d::Zero(), 0.1, 3, 0.0, kPi / 4)));
  // Coincident points with no spread limit.
  EXPECT_EQ(fitCircle({Vector3d(1, 1, 1), Vector3d(1, 1, 1), Vector3d(1, 1, 1)}, 0.0).error().message, msg);
}

TEST(CircleFit, RefusesPointsTooCloseTogether) {
  const auto pts = arc(Vector3d(0.3, 0, 0.7), 0.004, 4, 0.0, kPi);  // a 4 mm circle: 8 mm across
  EXPECT_EQ(fitCircle(pts).error().message,
            "the edge points span only 8 mm (at least 10 mm needed): record points further apart around the plate");
  const auto ok = fitCircle(pts, 0.005);
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_NEAR(ok->radius, 0.004, 1e-12);
  EXPECT_EQ(fitCircle({Vector3d(1, 1, 1), Vector3d(1, 1, 1), Vector3d(1, 1, 1)}).error().message,
            "the edge points span only 0 mm (at least 10 mm needed): record points further apart around the plate");
}

TEST(CircleFit, RefusesBadInput) {
  const double nan = std::nan("");
  EXPECT_EQ(fitCircle({Vector3d(0, 0, 0), Vector3d(0.1, 0, 0), Vector3d(0, nan, 0)}).error().message,
            "edge point 3 is not a finite position");
  EXPECT_FALSE(fitCircle(arc(Vector3d::Zero(), 0.1, 4, 0.0, kPi), -1.0));
}

}  // namespace
