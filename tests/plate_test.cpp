// Tests for feedsim/plate.hpp: validation messages, the floor/wall/rim regions and the cavity.
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "test_util.hpp"

#include "feedsim/plate.hpp"

namespace {

using feedsim::PlateDef;
using feedsim::geom::TriMesh;
using Eigen::Vector3d;

const TriMesh* region(const std::vector<TriMesh>& regions, const std::string& name) {
  for (const auto& r : regions)
    if (r.name == name) return &r;
  return nullptr;
}

// All regions in one mesh with vertices welded by exact position (the regions share rings).
TriMesh welded(const std::vector<TriMesh>& regions) {
  TriMesh out;
  std::map<std::array<double, 3>, int> index;
  for (const auto& r : regions) {
    for (const auto& t : r.triangles) {
      std::array<int, 3> w{};
      for (size_t i = 0; i < 3; ++i) {
        const Vector3d& v = r.vertices[static_cast<size_t>(t[i])];
        const auto [it, fresh] = index.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(out.vertices.size()));
        if (fresh) out.vertices.push_back(v);
        w[i] = it->second;
      }
      out.triangles.push_back(w);
    }
  }
  return out;
}


Vector3d normalOf(const TriMesh& m, const std::array<int, 3>& t) {
  const Vector3d& a = m.vertices[static_cast<size_t>(t[0])];
  return (m.vertices[static_cast<size_t>(t[1])] - a).cross(m.vertices[static_cast<size_t>(t[2])] - a);
}

// Distance from p to triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
double pointTriangleDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

// Nearest hit of the ray o + t d (t > 0) with the mesh: {t, triangle normal}; t = inf if none.
std::pair<double, Vector3d> castRay(const TriMesh& m, const Vector3d& o, const Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  Vector3d normal = Vector3d::Zero();
  for (const auto& t : m.triangles) {
    const Vector3d& a = m.vertices[static_cast<size_t>(t[0])];
    const Vector3d e1 = m.vertices[static_cast<size_t>(t[1])] - a, e2 = m.vertices[static_cast<size_t>(t[2])] - a;
    const Vector3d pv = d.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-18) continue;
    const Vector3d tv = o - a;
    const double u = tv.dot(pv) / det;
    if (u < 0 || u > 1) continue;
    const Vector3d qv = tv.cross(e1);
    const double v = d.dot(qv) / det;
    if (v < 0 || u + v > 1) continue;
    const double dist = e2.dot(qv) / det;
    if (dist > 1e-12 && dist < best) {
      best = dist;
      normal = e1.cross(e2);
    }
  }
  return {best, normal};
}

TEST(Plate, DefaultsAreValid) { EXPECT_TRUE(feedsim::test::ok(feedsim::validate(PlateDef{}))); }

TEST(Plate, ValidationNamesEachField) {
  struct Case {
    const char* field;
    void (*spoil)(PlateDef&);
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"inner_radius", [](PlateDef& d) { d.inner_radius = -0.01; }, "plate.inner_radius must be > 0 (got -0.01)"},
      {"rim_height", [](PlateDef& d) { d.rim_height = 0; }, "plate.rim_height must be > 0 (got 0)"},
      {"wall_slope_deg", [](PlateDef& d) { d.wall_slope_deg = 60; },
       "plate.wall_slope_deg must be in [0, 60) (got 60)"},
      {"wall_slope_deg", [](PlateDef& d) { d.wall_slope_deg = -1; },
       "plate.wall_slope_deg must be in [0, 60) (got -1)"},
      {"thickness", [](PlateDef& d) { d.thickness = 0; }, "plate.thickness must be > 0 (got 0)"},
      {"rim_width", [](PlateDef& d) { d.rim_width = -0.001; }, "plate.rim_width must be >= 0 (got -0.001)"},
      {"segments", [](PlateDef& d) { d.segments = 8; }, "plate.segments must be >= 16 (got 8)"},
  };
  for (const auto& c : cases) {
    PlateDef d;
    c.spoil(d);
    const feedsim::Status s = feedsim::validate(d);
    ASSERT_FALSE(feedsim::test::ok(s)) << c.field;
    EXPECT_EQ(s.error().message, c.expected);
    EXPECT_TRUE(feedsim::makePlate(d).empty()) << c.field;
    const feedsim::Status named = feedsim::validate(d, "scene.plates[2]");
    ASSERT_FALSE(feedsim::test::ok(named));
    EXPECT_EQ(named.error().message.rfind(std::string("scene.plates[2].") + c.field + " ", 0), 0u) << named.error().message;
  }
}

TEST(Plate, ValidationRejectsNonFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  PlateDef d;
  d.rim_height = nan;
  ASSERT_FALSE(feedsim::test::ok(feedsim::validate(d)));
  EXPECT_EQ(feedsim::validate(d).error().message, "plate.rim_height must be finite (got nan)");
  d = PlateDef{};
  d.thickness = inf;
  ASSERT_FALSE(feedsim::test::ok(feedsim::validate(d)));
  EXPECT_EQ(feedsim::validate(d).error().message, "plate.thickness must be finite (got inf)");
  d = PlateDef{};
  d.rim_width = inf;  // ">= 0" alone would accept it
  ASSERT_FALSE(feedsim::test::ok(feedsim::validate(d)));
  EXPECT_NE(feedsim::validate(d).error().message.find("plate.rim_width must be finite"), std::string::npos);
}

TEST(Plate, TopRadius) {
  PlateDef d;
  EXPECT_NEAR(feedsim::plateTopRadius(d), 0.105 + 0.035 * std::tan(15.0 * std::numbers::pi / 180.0), 1e-15);
  d.wall_slope_deg = 0;
  EXPECT_DOUBLE_EQ(feedsim::plateTopRadius(d), d.inner_radius);
}

TEST(Plate, ThreeRegionsFormOneClosedSolid) {
  for (double slope : {0.0, 15.0, 45.0}) {
    PlateDef d;
    d.wall_slope_deg = slope;
    const auto regions = feedsim::makePlate(d);
    ASSERT_EQ(regions.size(), 3u);
    for (const char* name : {"floor", "wall", "rim"}) {
      ASSERT_NE(region(regions, name), nullptr) << name;
      EXPECT_FALSE(region(regions, name)->triangles.empty()) << name;
    }
    const TriMesh solid = welded(regions);
    EXPECT_TRUE(feedsim::test::watertight(solid)) << slope;
    const double v = feedsim::geom::volume(solid);
    const double floor_disc = std::numbers::pi * d.inner_radius * d.inner_radius * d.thickness;
    const auto bb = feedsim::geom::bounds(solid);
    const double r_max = bb[1].x();
    EXPECT_GT(v, floor_disc * 0.99);
    EXPECT_LT(v, std::numbers::pi * r_max * r_max * (d.rim_height + d.thickness));
    EXPECT_NEAR(bb[0].z(), -d.thickness, 1e-15);
    EXPECT_NEAR(bb[1].z(), d.rim_height, 1e-15);
  }
}

TEST(Plate, FloorTopIsAtZeroFacingUpAndMeetsTheWallAtInnerRadius) {
  const PlateDef d;
  const auto regions = feedsim::makePlate(d);
  const TriMesh& floor = *region(regions, "floor");
  const TriMesh& wall = *region(regions, "wall");
  double top_area = 0.0;
  for (const auto& t : floor.triangles) {
    const Vector3d n = normalOf(floor, t);
    const double zmax = std::max({floor.vertices[static_cast<size_t>(t[0])].z(),
                                  floor.vertices[static_cast<size_t>(t[1])].z(),
                                  floor.vertices[static_cast<size_t>(t[2])].z()});
    EXPECT_LE(zmax, 0.0);
    if (zmax == 0.0) {  // floor top: faces +z
      EXPECT_GT(n.z(), 0.0);
      EXPECT_NEAR(n.normalized().z(), 1.0, 1e-12);
      top_area += 0.5 * n.norm();
    } else {  // underside: faces -z
      EXPECT_LT(n.z(), 0.0);
    }
  }
  const double polygon =
      0.5 * d.segments * d.inner_radius * d.inner_radius * std::sin(2 * std::numbers::pi / d.segments);
  EXPECT_NEAR(top_area, polygon, 1e-12);
  // The wall's lowest ring is the floor top's outer ring: radius inner_radius at z = 0.
  int at_floor = 0;
  for (const auto& v : wall.vertices) {
    EXPECT_GE(v.z(), -1e-15);
    if (std::abs(v.z()) < 1e-15) {
      ++at_floor;
      EXPECT_NEAR(std::hypot(v.x(), v.y()), d.inner_radius, 1e-12);
    }
    if (std::abs(v.z() - d.rim_height) < 1e-15) {
      EXPECT_NEAR(std::hypot(v.x(), v.y()), feedsim::plateTopRadius(d), 1e-12);
    }
  }
  EXPECT_EQ(at_floor, d.segments);
  // Wall triangles face the plate's axis (and up, for a wall leaning out).
  for (const auto& t : wall.triangles) {
    const Vector3d& a = wall.vertices[static_cast<size_t>(t[0])];
    const Vector3d n = normalOf(wall, t);
    EXPECT_LT(n.x() * a.x() + n.y() * a.y(), 0.0);
    EXPECT_GT(n.z(), 0.0);
  }
}

TEST(Plate, SmallSphereNearTheWallIsInsideTheCavity) {
  for (double slope : {0.0, 15.0, 30.0}) {
    PlateDef d;
    d.wall_slope_deg = slope;
    const auto regions = feedsim::makePlate(d);
    const TriMesh solid = welded(regions);
    const double r = 0.003;
    for (double ang : {0.0, 0.3, 2.0}) {
      const double rho = d.inner_radius - 0.004;
      const Vector3d c(rho * std::cos(ang), rho * std::sin(ang), 0.003);
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& t : solid.triangles)
        nearest = std::min(nearest, pointTriangleDistance(c, solid.vertices[static_cast<size_t>(t[0])],
                                                          solid.vertices[static_cast<size_t>(t[1])],
                                                          solid.vertices[static_cast<size_t>(t[2])]));
      EXPECT_GE(nearest, r - 1e-12) << "slope " << slope << " angle " << ang;  // rests on the floor at most
      // In the open cavity, not inside the solid: nothing above, the floor top (facing up) below,
      // the wall (facing inwards) outwards.
      EXPECT_TRUE(std::isinf(castRay(solid, c, Vector3d::UnitZ()).first));
      const auto down = castRay(solid, c, -Vector3d::UnitZ());
      EXPECT_NEAR(down.first, 0.003, 1e-12);
      EXPECT_GT(down.second.z(), 0.0);
      const Vector3d out(std::cos(ang), std::sin(ang), 0.0);
      const auto side = castRay(solid, c, out);
      EXPECT_GE(side.first, 0.004 - d.inner_radius * (1 - std::cos(std::numbers::pi / d.segments)) - 1e-12);
      EXPECT_LT(side.second.dot(out), 0.0);
    }
  }
}

}  // namespace
