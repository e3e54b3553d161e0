// Mesh utilities declared in feedsim/geom.hpp: append, transformed, bounds, volume.
#include "feedsim/geom.hpp"

namespace feedsim::geom {

void append(TriMesh& dst, const TriMesh& src) {
  const int base = static_cast<int>(dst.vertices.size());
  dst.vertices.insert(dst.vertices.end(), src.vertices.begin(), src.vertices.end());
  dst.triangles.reserve(dst.triangles.size() + src.triangles.size());
  for (const auto& t : src.triangles) dst.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

TriMesh transformed(const TriMesh& m, const Eigen::Isometry3d& T) {
  TriMesh out = m;
  for (auto& v : out.vertices) v = T * v;
  return out;
}

std::array<Eigen::Vector3d, 2> bounds(const TriMesh& m) {
  if (m.vertices.empty()) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d lo = m.vertices.front(), hi = m.vertices.front();
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

double volume(const TriMesh& m) {
  // Divergence theorem: sum of signed tetrahedra (origin, a, b, c).
  double six_v = 0.0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<size_t>(t[0])];
    const Eigen::Vector3d& b = m.vertices[static_cast<size_t>(t[1])];
    const Eigen::Vector3d& c = m.vertices[static_cast<size_t>(t[2])];
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

}  // namespace feedsim::geom
