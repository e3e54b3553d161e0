// Tests for feedsim/geom.hpp: primitive volumes, watertightness and winding, mesh utilities, OBJ text.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

#include "test_util.hpp"

#include "feedsim/geom.hpp"

namespace {

using feedsim::geom::TriMesh;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;


// For a convex mesh around `inside`: every triangle's normal points away from `inside`.
bool facesOutward(const TriMesh& m, const Vector3d& inside) {
  for (const auto& t : m.triangles) {
    const Vector3d& a = m.vertices[static_cast<size_t>(t[0])];
    const Vector3d& b = m.vertices[static_cast<size_t>(t[1])];
    const Vector3d& c = m.vertices[static_cast<size_t>(t[2])];
    if ((b - a).cross(c - a).dot((a + b + c) / 3.0 - inside) <= 0.0) return false;
  }
  return true;
}

// Area of a regular n-gon of circumradius r (the cross-section of a faceted round shape).
double polygonArea(int n, double r) { return 0.5 * n * r * r * std::sin(2.0 * kPi / n); }

Eigen::Isometry3d somePose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Vector3d(0.3, -0.2, 0.5);
  return T;
}

TEST(Geom, CylinderVolumeIsThePrismOfItsPolygon) {
  const Vector3d a(0.1, 0.2, 0.3), b(0.4, -0.1, 0.7);
  for (int n : {3, 8, 24, 64}) {
    const TriMesh m = feedsim::geom::cylinder(a, b, 0.05, n);
    EXPECT_NEAR(feedsim::geom::volume(m), polygonArea(n, 0.05) * (b - a).norm(), 1e-15) << n;
    std::string why;
    EXPECT_TRUE(feedsim::test::watertight(m, &why)) << why;
    EXPECT_TRUE(facesOutward(m, 0.5 * (a + b)));
  }
  const double analytic = kPi * 0.05 * 0.05 * (b - a).norm();
  EXPECT_NEAR(feedsim::geom::volume(feedsim::geom::cylinder(a, b, 0.05, 256)), analytic, analytic * 1e-3);
}

TEST(Geom, BoxVolumeIsExact) {
  const TriMesh m = feedsim::geom::box({0.1, 0.2, 0.3}, somePose());
  EXPECT_NEAR(feedsim::geom::volume(m), 8 * 0.1 * 0.2 * 0.3, 1e-15);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_TRUE(feedsim::test::watertight(m));
  EXPECT_TRUE(facesOutward(m, somePose().translation()));
}

TEST(Geom, SphereVolumeConvergesToAnalytic) {
  const Vector3d c(0.01, 0.02, -0.03);
  const double r = 0.04, analytic = 4.0 / 3.0 * kPi * r * r * r;
  const TriMesh coarse = feedsim::geom::sphere(c, r);
  const TriMesh fine = feedsim::geom::sphere(c, r, 256, 128);
  EXPECT_NEAR(feedsim::geom::volume(coarse), analytic, analytic * 0.03);  // inscribed: a few % low
  EXPECT_LT(feedsim::geom::volume(coarse), analytic);
  EXPECT_NEAR(feedsim::geom::volume(fine), analytic, analytic * 4e-4);
  for (const TriMesh* m : {&coarse, &fine}) {
    EXPECT_TRUE(feedsim::test::watertight(*m));
    EXPECT_TRUE(facesOutward(*m, c));
    for (const auto& v : m->vertices) EXPECT_NEAR((v - c).norm(), r, 1e-15);
  }
}

TEST(Geom, CapsuleVolumeIsCylinderPlusSphere) {
  const Vector3d a(0, 0, 0), b(0.1, 0.05, -0.02);
  const double r = 0.03;
  const double analytic = kPi * r * r * (b - a).norm() + 4.0 / 3.0 * kPi * r * r * r;
  const TriMesh coarse = feedsim::geom::capsule(a, b, r);
  const TriMesh fine = feedsim::geom::capsule(a, b, r, 256, 64);
  EXPECT_NEAR(feedsim::geom::volume(coarse), analytic, analytic * 0.03);
  EXPECT_NEAR(feedsim::geom::volume(fine), analytic, analytic * 4e-4);
  EXPECT_TRUE(feedsim::test::watertight(coarse));
  EXPECT_TRUE(facesOutward(coarse, 0.5 * (a + b)));
  const auto bb = feedsim::geom::bounds(feedsim::geom::capsule({0, 0, 0}, {0, 0, 0.2}, r));
  EXPECT_NEAR(bb[0].z(), -r, 1e-15);
  EXPECT_NEAR(bb[1].z(), 0.2 + r, 1e-15);
}

TEST(Geom, EllipsoidVolumeAndPose) {
  const Vector3d radii(0.09, 0.075, 0.115);
  const double analytic = 4.0 / 3.0 * kPi * radii.prod();
  const TriMesh m = feedsim::geom::ellipsoid(radii, somePose(), 256, 128);
  EXPECT_NEAR(feedsim::geom::volume(m), analytic, analytic * 4e-4);
  EXPECT_TRUE(feedsim::test::watertight(feedsim::geom::ellipsoid(radii, somePose())));
  EXPECT_TRUE(facesOutward(feedsim::geom::ellipsoid(radii, somePose()), somePose().translation()));
  for (const auto& v : m.vertices) {
    const Vector3d l = somePose().inverse() * v;
    EXPECT_NEAR(l.cwiseQuotient(radii).norm(), 1.0, 1e-12);
  }
}

TEST(Geom, TransformedKeepsVolumeAndMapsVertices) {
  const TriMesh m = feedsim::geom::capsule({0, 0, 0}, {0, 0, 0.1}, 0.02);
  const TriMesh t = feedsim::geom::transformed(m, somePose());
  ASSERT_EQ(t.vertices.size(), m.vertices.size());
  EXPECT_EQ(t.triangles, m.triangles);
  EXPECT_NEAR(feedsim::geom::volume(t), feedsim::geom::volume(m), 1e-15);
  for (size_t i = 0; i < m.vertices.size(); ++i)
    EXPECT_TRUE(t.vertices[i].isApprox(somePose() * m.vertices[i], 1e-14));
}

TEST(Geom, BoundsOfAPosedBox) {
  const TriMesh m = feedsim::geom::box({0.1, 0.2, 0.3}, Eigen::Isometry3d(Eigen::Translation3d(1, 2, 3)));
  const auto bb = feedsim::geom::bounds(m);
  EXPECT_TRUE(bb[0].isApprox(Vector3d(0.9, 1.8, 2.7)));
  EXPECT_TRUE(bb[1].isApprox(Vector3d(1.1, 2.2, 3.3)));
  const auto empty = feedsim::geom::bounds(TriMesh{});
  EXPECT_EQ(empty[0], Vector3d::Zero());
  EXPECT_EQ(empty[1], Vector3d::Zero());
}

TEST(Geom, AppendRebasesIndicesAndKeepsName) {
  TriMesh a = feedsim::geom::box({0.1, 0.1, 0.1});
  a.name = "first";
  TriMesh b = feedsim::geom::box({0.1, 0.1, 0.1}, Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0)));
  b.name = "second";
  feedsim::geom::append(a, b);
  EXPECT_EQ(a.name, "first");
  EXPECT_EQ(a.vertices.size(), 16u);
  ASSERT_EQ(a.triangles.size(), 24u);
  for (size_t i = 0; i < 12; ++i)
    for (size_t k = 0; k < 3; ++k) EXPECT_EQ(a.triangles[12 + i][k], b.triangles[i][k] + 8);
  EXPECT_TRUE(feedsim::test::watertight(a));
  EXPECT_NEAR(feedsim::geom::volume(a), 2 * 0.008, 1e-15);
}

TEST(Geom, ToObjFormat) {
  TriMesh tri;
  tri.vertices = {{0, 0, 0}, {1.5, -0.0000001, 0}, {0, 2, -3.25}};
  tri.triangles = {{0, 1, 2}};
  TriMesh named = tri;
  named.name = "face";
  const std::string obj = feedsim::geom::toObj({tri, named}, {"made by test", "second line\nthird", ""});
  const std::string expected =
      "# made by test\n"
      "# second line\n"
      "# third\n"
      "#\n"
      "o mesh\n"
      "v 0.000000 0.000000 0.000000\n"
      "v 1.500000 0.000000 0.000000\n"
      "v 0.000000 2.000000 -3.250000\n"
      "f 1 2 3\n"
      "o face\n"
      "v 0.000000 0.000000 0.000000\n"
      "v 1.500000 0.000000 0.000000\n"
      "v 0.000000 2.000000 -3.250000\n"
      "f 4 5 6\n";
  EXPECT_EQ(obj, expected);
}

TEST(Geom, ToObjPrintsNegativeZeroAsZeroAndRoundsToMicrometres) {
  TriMesh m;
  m.vertices = {{-0.0, -4e-7, 1e-7}, {0.1234565, -0.1234565, 1.0000004}, {-6e-7, 0, 0}};
  m.triangles = {{0, 1, 2}};
  const std::string obj = feedsim::geom::toObj({m});
  EXPECT_EQ(obj.find("-0.000000"), std::string::npos) << obj;
  EXPECT_NE(obj.find("v 0.000000 0.000000 0.000000\n"), std::string::npos) << obj;
  EXPECT_NE(obj.find("v -0.000001 0.000000 0.000000\n"), std::string::npos) << obj;
}

TEST(Geom, ToObjIsByteStable) {
  const std::vector<TriMesh> meshes = {feedsim::geom::sphere({0.1, 0.2, 0.3}, 0.05),
                                       feedsim::geom::capsule({0, 0, 0}, {0.1, 0, 0}, 0.01)};
  const std::string first = feedsim::geom::toObj(meshes, {"stable"});
  EXPECT_EQ(first, feedsim::geom::toObj(meshes, {"stable"}));
  const std::vector<TriMesh> rebuilt = {feedsim::geom::sphere({0.1, 0.2, 0.3}, 0.05),
                                        feedsim::geom::capsule({0, 0, 0}, {0.1, 0, 0}, 0.01)};
  EXPECT_EQ(first, feedsim::geom::toObj(rebuilt, {"stable"}));
  size_t faces = 0, verts = 0;
  for (size_t p = 0; (p = first.find('\n', p)) != std::string::npos; ++p) {
    if (first.compare(p + 1, 2, "v ") == 0) ++verts;
    if (first.compare(p + 1, 2, "f ") == 0) ++faces;
  }
  EXPECT_EQ(verts, meshes[0].vertices.size() + meshes[1].vertices.size());
  EXPECT_EQ(faces, meshes[0].triangles.size() + meshes[1].triangles.size());
}

}  // namespace

// The closest point of a triangle: inside (the foot of the perpendicular), beyond an edge (on the
// edge), beyond a corner (the corner); and the distance to a mesh is the nearest triangle's, the
// same as the brute force over every triangle without the boxes' culling.
TEST(Geom, ClosestPointOnATriangleAndDistanceToAMesh) {
  using namespace feedsim::geom;
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(closestPointOnTriangle({0.2, 0.3, 0.5}, a, b, c).isApprox(Eigen::Vector3d(0.2, 0.3, 0)));
  EXPECT_TRUE(closestPointOnTriangle({0.5, -2, 1}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_TRUE(closestPointOnTriangle({1, 1, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(closestPointOnTriangle({-1, 0.5, 0}, a, b, c).isApprox(Eigen::Vector3d(0, 0.5, 0)));
  EXPECT_TRUE(closestPointOnTriangle({-1, -1, 3}, a, b, c).isApprox(a));
  EXPECT_TRUE(closestPointOnTriangle({2, -0.5, 0}, a, b, c).isApprox(b));
  EXPECT_TRUE(closestPointOnTriangle({-0.5, 3, 0}, a, b, c).isApprox(c));
  // A degenerate triangle: its nearest corner.
  EXPECT_TRUE(closestPointOnTriangle({3, 0, 0}, a, b, b).isApprox(b));

  const TriMesh s = sphere(Eigen::Vector3d(0.1, 0.2, 0.3), 0.05);
  const SurfaceDistance d(s);
  EXPECT_FALSE(d.empty());
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.3, 0.2, 0.3), Eigen::Vector3d(0.12, 0.21, 0.33),
                                   Eigen::Vector3d(-1, 2, 0.5)}) {
    double brute = 1e9;
    for (const auto& t : s.triangles)
      brute = std::min(brute, (closestPointOnTriangle(p, s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]) - p).norm());
    EXPECT_DOUBLE_EQ(d(p), brute);
  }
  EXPECT_NEAR(d(Eigen::Vector3d(0.3, 0.2, 0.3)), 0.15, 1e-3) << "0.2 m from the centre of a 5 cm sphere";
  EXPECT_NEAR(d(Eigen::Vector3d(0.1, 0.2, 0.3)), 0.05, 2e-3) << "the centre: the radius, within the facets";
  EXPECT_TRUE(std::isinf(SurfaceDistance(TriMesh{})(Eigen::Vector3d::Zero())));
  // With a cap: the distance where it is nearer, else the cap.
  EXPECT_DOUBLE_EQ(d(Eigen::Vector3d(0.12, 0.21, 0.33), 1.0), d(Eigen::Vector3d(0.12, 0.21, 0.33)));
  EXPECT_DOUBLE_EQ(d(Eigen::Vector3d(0.3, 0.2, 0.3), 0.01), 0.01);
}

