// Tests for tools/assetgen/tool_geometry.hpp: the spoon bowl holds food, frames, tips, inertia.
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "test_util.hpp"

#include "tool_geometry.hpp"

namespace {

using feedsim::assetgen::BoxPiece;
using feedsim::assetgen::PartGeometry;
using feedsim::assetgen::ToolDims;
using feedsim::assetgen::ToolGeometry;
using Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Vector3d> corners(const BoxPiece& b) {
  std::vector<Vector3d> out;
  for (int i = 0; i < 8; ++i)
    out.push_back(b.pose * Vector3d((i & 1) ? b.half.x() : -b.half.x(), (i & 2) ? b.half.y() : -b.half.y(),
                                    (i & 4) ? b.half.z() : -b.half.z()));
  return out;
}

std::vector<Vector3d> allCorners(const PartGeometry& p) {
  std::vector<Vector3d> out;
  for (const auto& b : p.collision)
    for (const auto& c : corners(b)) out.push_back(c);
  return out;
}

double distanceToBox(const BoxPiece& b, const Vector3d& p) {
  const Vector3d l = b.pose.inverse() * p;
  return (l - l.cwiseMax(-b.half).cwiseMin(b.half)).norm();
}

// Entry parameter t >= 0 of the ray o + t d into the box (0 if o is inside), or inf if missed.
double rayBox(const BoxPiece& b, const Vector3d& o, const Vector3d& d) {
  const Vector3d lo = b.pose.inverse() * o, ld = b.pose.linear().transpose() * d;
  double t0 = 0.0, t1 = kInf;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(ld[i]) < 1e-15) {
      if (std::abs(lo[i]) > b.half[i]) return kInf;
      continue;
    }
    double a = (-b.half[i] - lo[i]) / ld[i], c = (b.half[i] - lo[i]) / ld[i];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return kInf;
  }
  return t0;
}


// A point in the bowl cavity, in the bowl's straight frame (before the neck bend): on the axis,
// `height` above the cavity floor.
Vector3d inBowl(double height) {
  const ToolDims d;
  return {0.0, d.bowl_rim_y - d.bowl_depth + height, d.bowl_centre_z};
}

// The spoon's bowl pieces mapped back through the neck bend into the straight frame the bowl
// was built in (ToolDims' bowl numbers hold there); the shaft (the first box) is left out.
PartGeometry unbentBowl(const PartGeometry& spoon) {
  const Eigen::Isometry3d Ninv = feedsim::assetgen::spoonNeck(ToolDims{}).inverse();
  PartGeometry out = spoon;
  out.collision.erase(out.collision.begin());
  for (auto& b : out.collision) b.pose = Ninv * b.pose;
  return out;
}

TEST(ToolGeometry, FoodSphereFitsInTheBowlCavity) {
  const ToolGeometry tool = feedsim::assetgen::makeTool();
  const ToolDims d;
  const double r = 0.0055 / 2;
  const Vector3d c = inBowl(r + 1e-4);
  const PartGeometry bowl = unbentBowl(tool.spoon);
  for (const auto& b : bowl.collision) EXPECT_GT(distanceToBox(b, c), r);
  EXPECT_LT(c.y() + r, d.bowl_rim_y);  // below the top of the walls
  // It rests on the bottom plate: moved down by 2e-4 it would touch a box.
  double nearest = kInf;
  for (const auto& b : bowl.collision) nearest = std::min(nearest, distanceToBox(b, c - Vector3d(0, 2e-4, 0)));
  EXPECT_LT(nearest, r);
}

TEST(ToolGeometry, BowlWallsLeaveNoGap) {
  // From inside the cavity every ray that would leave the bowl below its rim hits a box first.
  const ToolGeometry tool = feedsim::assetgen::makeTool();
  const ToolDims d;
  const Vector3d c = inBowl(0.003);
  const PartGeometry bowl = unbentBowl(tool.spoon);
  int checked = 0;
  for (int i = 0; i < 72; ++i) {
    for (int k = -17; k <= 17; ++k) {
      const double az = 2 * std::numbers::pi * i / 72, el = std::numbers::pi / 2 * k / 18;
      const Vector3d dir(std::cos(el) * std::cos(az), std::sin(el), std::cos(el) * std::sin(az));
      double t_rim = dir.y() > 0 ? (d.bowl_rim_y - 5e-4 - c.y()) / dir.y() : kInf;
      if (std::isfinite(t_rim)) {
        const Vector3d p = c + t_rim * dir;
        const double e = std::pow(p.x() / d.bowl_half_width, 2) + std::pow((p.z() - c.z()) / d.bowl_half_length, 2);
        if (e <= 1.0) continue;  // leaves through the opening
      } else {
        t_rim = 1.0;
      }
      double hit = kInf;
      for (const auto& b : bowl.collision) hit = std::min(hit, rayBox(b, c, dir));
      EXPECT_LT(hit, t_rim) << "azimuth " << az << " elevation " << el;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(ToolGeometry, BowlIsACompoundOfThinBoxes) {
  const ToolGeometry tool = feedsim::assetgen::makeTool();
  const ToolDims d;
  EXPECT_GE(d.bowl_slabs, 8);
  EXPECT_LE(d.bowl_slabs, 12);
  EXPECT_EQ(tool.spoon.collision.size(), static_cast<size_t>(2 + d.bowl_slabs));  // shaft, bottom, walls
  int tilted = 0;
  for (const auto& b : unbentBowl(tool.spoon).collision) {
    EXPECT_LE(b.half.minCoeff(), 0.002);  // thin
    if (b.pose.linear().col(2).y() < -0.1) ++tilted;  // wall normal leans outward-down
  }
  EXPECT_EQ(tilted, d.bowl_slabs);
}

TEST(ToolGeometry, InertiaIsPhysicallyValid) {
  const ToolGeometry tool = feedsim::assetgen::makeTool();
  const std::vector<std::pair<const PartGeometry*, double>> parts = {
      {&tool.holder, 0.06}, {&tool.spoon, 0.03}, {&tool.pusher, 0.02}};
  for (const auto& [p, mass] : parts) {
    EXPECT_DOUBLE_EQ(p->mass, mass);
    EXPECT_TRUE(p->inertia.isApprox(p->inertia.transpose(), 1e-15));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(p->inertia);
    const Vector3d ev = es.eigenvalues();
    EXPECT_GT(ev.minCoeff(), 0.0);
    EXPECT_LE(ev(2), ev(0) + ev(1));  // triangle inequality on the principal moments
    Vector3d lo = Vector3d::Constant(kInf), hi = -lo;
    for (const auto& c : allCorners(*p)) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    EXPECT_TRUE((p->com.array() > lo.array()).all() && (p->com.array() < hi.array()).all());
  }
  // The pusher recomputed independently with the textbook box formula m/12 (b^2 + c^2).
  double m_total = 0, vol = 0;
  for (const auto& b : tool.pusher.collision) vol += 8 * b.half.prod();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const auto& b : tool.pusher.collision) {
    const double m = 0.02 * 8 * b.half.prod() / vol;
    m_total += m;
    const Vector3d s = 2 * b.half;
    const Vector3d dd = b.pose.translation() - tool.pusher.com;
    const Vector3d s2 = s.cwiseProduct(s);
    I += (m / 12) * Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()).asDiagonal().toDenseMatrix();
    I += m * (dd.squaredNorm() * Eigen::Matrix3d::Identity() - dd * dd.transpose());
  }
  EXPECT_NEAR(m_total, 0.02, 1e-15);
  EXPECT_TRUE(I.isApprox(tool.pusher.inertia, 1e-12));
}

TEST(ToolGeometry, FramesAreAsSpecified) {
  const ToolGeometry tool = feedsim::assetgen::makeTool();
  EXPECT_TRUE(tool.T_ee_holder.isApprox(Eigen::Isometry3d::Identity()));
  // The spoon sticks out across the hand's axis (holder +y), its x along the hand's axis.
  const Eigen::Matrix3d S = tool.T_holder_spoon.linear();
  EXPECT_TRUE(S.col(2).isApprox(Vector3d::UnitY()));
  EXPECT_TRUE(S.col(0).isApprox(Vector3d::UnitZ()));
  EXPECT_NEAR(S.determinant(), 1.0, 1e-15);
  EXPECT_TRUE(tool.T_holder_spoon.translation().isApprox(Vector3d(0, 0.015, 0.06)));
  // The pusher sticks out along the hand's axis: the two utensils are orthogonal.
  EXPECT_TRUE(tool.T_holder_pusher.linear().isIdentity());
  EXPECT_TRUE(tool.T_holder_pusher.translation().isApprox(Vector3d(0, 0, 0.07)));
  EXPECT_NEAR(S.col(2).dot(tool.T_holder_pusher.linear().col(2)), 0.0, 1e-15);
  // The spoon tip takes the bowl's axes: turned by the neck angle about x, towards +y.
  EXPECT_TRUE(tool.T_spoon_tip.linear().isApprox(feedsim::assetgen::spoonNeck(ToolDims{}).linear()));
  EXPECT_NEAR(std::asin(tool.T_spoon_tip.linear()(1, 2)), ToolDims{}.neck_angle_deg * std::numbers::pi / 180, 1e-12);
  EXPECT_TRUE(tool.T_pusher_tip.linear().isIdentity());
}

TEST(ToolGeometry, SpoonTipIsTheBowlsFrontBottom) {
  const ToolGeometry tool = feedsim::assetgen::makeTool();
  // In the bowl's straight frame, with the shaft included (bent up and back, behind the bowl).
  const Eigen::Isometry3d Ninv = feedsim::assetgen::spoonNeck(ToolDims{}).inverse();
  PartGeometry spoon = tool.spoon;
  for (auto& b : spoon.collision) b.pose = Ninv * b.pose;
  const Vector3d tip = Ninv * tool.T_spoon_tip.translation();
  const auto pts = allCorners(spoon);
  double ymin = kInf;
  for (const auto& p : pts) ymin = std::min(ymin, p.y());
  double zfront = -kInf;
  for (const auto& p : pts)
    if (p.y() < ymin + 1e-12) zfront = std::max(zfront, p.z());
  EXPECT_NEAR(tip.x(), 0.0, 1e-15);
  EXPECT_NEAR(tip.y(), ymin, 1e-12);
  EXPECT_NEAR(tip.z(), zfront, 1e-12);
  double on_surface = kInf;
  for (const auto& b : spoon.collision) on_surface = std::min(on_surface, distanceToBox(b, tip));
  EXPECT_LT(on_surface, 1e-12);
  EXPECT_GT(tip.z(), ToolDims{}.bowl_centre_z);  // the front half of the bowl
  // Pitched nose-down by 0..55 deg (bowl opening up), the tip is the lowest point of the spoon.
  for (int deg = 0; deg <= 55; deg += 5) {
    const double a = deg * std::numbers::pi / 180;
    const Vector3d down(0, -std::cos(a), std::sin(a));
    for (const auto& p : pts) EXPECT_LE(p.dot(down), tip.dot(down) + 1e-12) << deg;
  }
}

TEST(ToolGeometry, WithTheBowlLevelOnTheFloorTheShaftClearsTheRim) {
  // Bowl level on a plate floor (spoon_tip frame: z forward horizontal, y up, origin on the
  // floor). Every point of the spoon, holder and pusher more than 9 cm behind the tip is above a 3.5 cm
  // rim, so a scoop at the plate's centre does not drag the shaft over the rim.
  const ToolGeometry tool = feedsim::assetgen::makeTool();
  const Eigen::Isometry3d T_tip_spoon = tool.T_spoon_tip.inverse();
  const Eigen::Isometry3d T_tip_holder = T_tip_spoon * tool.T_holder_spoon.inverse();
  const Eigen::Isometry3d T_tip_pusher = T_tip_holder * tool.T_holder_pusher;
  int behind = 0;
  for (const auto& [part, T] : {std::pair{&tool.spoon, T_tip_spoon}, std::pair{&tool.holder, T_tip_holder},
                                std::pair{&tool.pusher, T_tip_pusher}})
    for (const auto& b : part->collision)
      for (const auto& c : corners(b)) {
        const Vector3d p = T * c;
        EXPECT_GE(p.y(), -1e-12) << "nothing below the floor";
        if (p.z() < -0.09) {
          ++behind;
          EXPECT_GT(p.y(), 0.035) << "at " << -p.z() << " m behind the tip";
        }
      }
  EXPECT_GT(behind, 8);
}

TEST(ToolGeometry, PusherTipIsTheCentreOfTheBladeFarEdge) {
  const ToolGeometry tool = feedsim::assetgen::makeTool();
  const Vector3d tip = tool.T_pusher_tip.translation();
  double zmax = -kInf;
  for (const auto& p : allCorners(tool.pusher)) zmax = std::max(zmax, p.z());
  EXPECT_NEAR(tip.z(), zmax, 1e-12);
  EXPECT_NEAR(tip.x(), 0.0, 1e-15);
  EXPECT_NEAR(tip.y(), 0.0, 1e-15);
  const BoxPiece* blade = nullptr;
  for (const auto& b : tool.pusher.collision)
    if (distanceToBox(b, tip) < 1e-12) blade = &b;
  ASSERT_NE(blade, nullptr);
  EXPECT_TRUE(blade->pose.linear().isIdentity());
  EXPECT_NEAR(2 * blade->half.x(), 0.002, 1e-15);  // thin along the blade normal (x)
  EXPECT_NEAR(2 * blade->half.y(), 0.05, 1e-15);
  EXPECT_NEAR(2 * blade->half.z(), 0.03, 1e-15);
  // In the holder frame: on the hand's axis, 8 cm beyond the adapter.
  const Vector3d h = tool.T_holder_pusher * tip;
  EXPECT_NEAR(h.x(), 0.0, 1e-15);
  EXPECT_NEAR(h.y(), 0.0, 1e-15);
  EXPECT_NEAR(h.z(), 0.15, 1e-12);
}

TEST(ToolGeometry, UtensilHeadsFitUnderThePlateRim) {
  const ToolGeometry tool = feedsim::assetgen::makeTool();
  const double rim = 0.035;
  double ylo = kInf, yhi = -kInf;  // spoon head height: along the bowl opening (bowl y)
  for (const auto& p : allCorners(unbentBowl(tool.spoon))) {
    ylo = std::min(ylo, p.y());
    yhi = std::max(yhi, p.y());
  }
  EXPECT_LE(yhi - ylo, rim);
  EXPECT_NEAR(yhi - ylo, 0.012, 1e-12);
  // Pusher head height: the part within reach of the floor along pusher z, i.e. the blade.
  const double tip_z = tool.T_pusher_tip.translation().z();
  double zlo = kInf;
  for (const auto& b : tool.pusher.collision)
    if (b.half.x() * 2 <= 0.002 + 1e-12)
      for (const auto& p : corners(b)) zlo = std::min(zlo, p.z());
  EXPECT_LE(tip_z - zlo, rim);
}

TEST(ToolGeometry, VisualMeshesMatchTheCollisionBoxes) {
  const ToolGeometry tool = feedsim::assetgen::makeTool();
  for (const PartGeometry* p : {&tool.holder, &tool.spoon, &tool.pusher}) {
    EXPECT_FALSE(p->visual.name.empty());
    EXPECT_TRUE(feedsim::test::watertight(p->visual)) << p->visual.name;
    EXPECT_GT(feedsim::geom::volume(p->visual), 0.0) << p->visual.name;
    const auto bb = feedsim::geom::bounds(p->visual);
    Vector3d lo = Vector3d::Constant(kInf), hi = -lo;
    for (const auto& c : allCorners(*p)) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    EXPECT_LT((bb[0] - lo).cwiseAbs().maxCoeff(), 0.002) << p->visual.name;
    EXPECT_LT((bb[1] - hi).cwiseAbs().maxCoeff(), 0.002) << p->visual.name;
  }
}

}  // namespace
