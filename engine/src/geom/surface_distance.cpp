// Distance from a point to a triangle mesh (geom.hpp): the closest point of each triangle, by the
// region of the triangle's plane that p projects into (inside, beyond an edge, beyond a corner).
#include <algorithm>
#include <cmath>
#include <limits>

#include "feedsim/geom.hpp"

namespace feedsim::geom {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  // p's coordinates along the edges from each corner: the corner's region when both are <= 0.
  const double pa_ab = ab.dot(p - a), pa_ac = ac.dot(p - a);
  if (pa_ab <= 0.0 && pa_ac <= 0.0) return a;
  const double pb_ab = ab.dot(p - b), pb_ac = ac.dot(p - b);
  if (pb_ab >= 0.0 && pb_ac <= pb_ab) return b;
  const double pc_ab = ab.dot(p - c), pc_ac = ac.dot(p - c);
  if (pc_ac >= 0.0 && pc_ab <= pc_ac) return c;
  // The unnormalised barycentric weights of c, b and a (each twice a signed sub-area times |n|):
  // one <= 0 puts p beyond the opposite edge.
  const double wc = pa_ab * pb_ac - pb_ab * pa_ac;
  if (wc <= 0.0 && pa_ab >= 0.0 && pb_ab <= 0.0) return a + ab * (pa_ab / (pa_ab - pb_ab));
  const double wb = pc_ab * pa_ac - pa_ab * pc_ac;
  if (wb <= 0.0 && pa_ac >= 0.0 && pc_ac <= 0.0) return a + ac * (pa_ac / (pa_ac - pc_ac));
  const double wa = pb_ab * pc_ac - pc_ab * pb_ac;
  if (wa <= 0.0 && pb_ac - pb_ab >= 0.0 && pc_ab - pc_ac >= 0.0)
    return b + (c - b) * ((pb_ac - pb_ab) / ((pb_ac - pb_ab) + (pc_ab - pc_ac)));
  const double sum = wa + wb + wc;
  if (!(sum > 0.0)) {  // a degenerate triangle: the nearest corner
    const double da = (p - a).squaredNorm(), db = (p - b).squaredNorm(), dc = (p - c).squaredNorm();
    return da <= db && da <= dc ? a : (db <= dc ? b : c);
  }
  return a + ab * (wb / sum) + ac * (wc / sum);
}

SurfaceDistance::SurfaceDistance(const TriMesh& m) {
  tris_.reserve(m.triangles.size());
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<size_t>(t[0])];
    const Eigen::Vector3d& b = m.vertices[static_cast<size_t>(t[1])];
    const Eigen::Vector3d& c = m.vertices[static_cast<size_t>(t[2])];
    tris_.push_back({a, b, c, a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)});
  }
}

double SurfaceDistance::operator()(const Eigen::Vector3d& p, double cap) const {
  double best2 = cap * cap;
  for (const Tri& t : tris_) {
    // The box's distance bounds the triangle's from below: skip triangles that cannot be nearer.
    const Eigen::Vector3d out = (t.lo - p).cwiseMax(p - t.hi).cwiseMax(0.0);
    if (out.squaredNorm() >= best2) continue;
    best2 = std::min(best2, (closestPointOnTriangle(p, t.a, t.b, t.c) - p).squaredNorm());
  }
  return std::sqrt(best2);
}

}  // namespace feedsim::geom
