// Closed shape generators declared in feedsim/geom.hpp: cylinder, capsule, box, sphere, ellipsoid.
// All round shapes are surfaces of revolution ("lathe") of a profile in the (r, z) half-plane.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "feedsim/geom.hpp"

namespace feedsim::geom {

TriMesh lathe(const std::vector<LatheRing>& profile, int segments) {
  TriMesh m;
  const int n = static_cast<int>(profile.size());
  const int seg = std::max(3, segments);
  if (n < 3) return m;
  std::vector<double> cs(static_cast<size_t>(seg)), sn(static_cast<size_t>(seg));
  for (int j = 0; j < seg; ++j) {
    const double a = 2.0 * std::numbers::pi * j / seg;
    cs[static_cast<size_t>(j)] = std::cos(a);
    sn[static_cast<size_t>(j)] = std::sin(a);
  }
  m.vertices.emplace_back(0.0, 0.0, profile.front().z);  // south pole: index 0
  for (int k = 1; k < n - 1; ++k) {
    const LatheRing& p = profile[static_cast<size_t>(k)];
    for (int j = 0; j < seg; ++j)
      m.vertices.emplace_back(p.rx * cs[static_cast<size_t>(j)], p.ry * sn[static_cast<size_t>(j)], p.z);
  }
  const int north = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, profile.back().z);
  auto ring = [seg](int k, int j) { return 1 + (k - 1) * seg + (j % seg); };
  for (int j = 0; j < seg; ++j) m.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
  for (int k = 1; k < n - 2; ++k) {
    for (int j = 0; j < seg; ++j) {
      const int a = ring(k, j), b = ring(k, j + 1), c = ring(k + 1, j + 1), d = ring(k + 1, j);
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  }
  for (int j = 0; j < seg; ++j) m.triangles.push_back({north, ring(n - 2, j), ring(n - 2, j + 1)});
  return m;
}

namespace {

// Right-handed frame with origin a and +z along b - a (+z of the world if a == b).
Eigen::Isometry3d axisFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double len = d.norm();
  const Eigen::Vector3d z = len > 0.0 ? Eigen::Vector3d(d / len) : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = (helper - helper.dot(z) * z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = a;
  return T;
}

// Profile of a sphere of radius r centred at height zc, `rings` bands from pole to pole.
std::vector<LatheRing> sphereProfile(double r, double zc, int rings) {
  std::vector<LatheRing> p;
  p.push_back({0.0, 0.0, zc - r});
  for (int k = 1; k < rings; ++k) {
    const double phi = -0.5 * std::numbers::pi + std::numbers::pi * k / rings;
    const double rr = r * std::cos(phi);
    p.push_back({rr, rr, zc + r * std::sin(phi)});
  }
  p.push_back({0.0, 0.0, zc + r});
  return p;
}

}  // namespace

TriMesh cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int segments) {
  const double len = (b - a).norm();
  const double r = std::abs(radius);
  return transformed(lathe({{0.0, 0.0, 0.0}, {r, r, 0.0}, {r, r, len}, {0.0, 0.0, len}}, segments), axisFrame(a, b));
}

TriMesh capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int segments,
                int rings) {
  const double len = (b - a).norm();
  const double r = std::abs(radius);
  const int nr = std::max(1, rings);  // bands per hemisphere
  std::vector<LatheRing> p;
  p.push_back({0.0, 0.0, -r});
  for (int k = 1; k <= nr; ++k) {  // lower hemisphere up to its equator at z = 0
    const double phi = -0.5 * std::numbers::pi + 0.5 * std::numbers::pi * k / nr;
    const double rr = r * std::cos(phi);
    p.push_back({rr, rr, r * std::sin(phi)});
  }
  for (int k = 0; k < nr; ++k) {  // upper hemisphere from its equator at z = len
    const double phi = 0.5 * std::numbers::pi * k / nr;
    const double rr = r * std::cos(phi);
    p.push_back({rr, rr, len + r * std::sin(phi)});
  }
  p.push_back({0.0, 0.0, len + r});
  return transformed(lathe(p, segments), axisFrame(a, b));
}

TriMesh box(const Eigen::Vector3d& half, const Eigen::Isometry3d& pose) {
  TriMesh m;
  const Eigen::Vector3d h = half.cwiseAbs();
  // Corner i has x = +h.x if bit 0 is set, y = +h.y if bit 1, z = +h.z if bit 2.
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  // Each face as a quad CCW seen from outside.
  static constexpr std::array<std::array<int, 4>, 6> kFaces = {{
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
      {0, 1, 5, 4},  // -y
      {2, 6, 7, 3},  // +y
      {0, 2, 3, 1},  // -z
      {4, 5, 7, 6},  // +z
  }};
  for (const auto& f : kFaces) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return transformed(m, pose);
}

TriMesh sphere(const Eigen::Vector3d& c, double r, int segments, int rings) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = c;
  return transformed(lathe(sphereProfile(std::abs(r), 0.0, std::max(2, rings)), segments), T);
}

TriMesh ellipsoid(const Eigen::Vector3d& radii, const Eigen::Isometry3d& pose, int segments, int rings) {
  TriMesh m = lathe(sphereProfile(1.0, 0.0, std::max(2, rings)), segments);
  const Eigen::Vector3d s = radii.cwiseAbs();  // positive scaling keeps the winding outward
  for (auto& v : m.vertices) v = pose * Eigen::Vector3d(v.cwiseProduct(s));
  return m;
}

}  // namespace feedsim::geom
