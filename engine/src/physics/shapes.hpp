// Geometry -> Bullet collision shapes (private to the engine).
#pragma once

#include <algorithm>
#include <memory>
#include <vector>

#include <btBulletCollisionCommon.h>

#include "feedsim/geom.hpp"
#include "feedsim/model.hpp"

namespace feedsim::physics {

// Owns Bullet shapes and the vertex/index storage that triangle meshes point into.
struct ShapeStore {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> arrays;
  std::vector<std::vector<btScalar>> vertex_data;
  std::vector<std::vector<int>> index_data;
  // Keeps `s` alive as long as the store and returns it.
  template <typename T>
  T* keep(T* s) {
    shapes.emplace_back(s);
    return s;
  }
};

// The collision margin (m) for a box or cylinder of half extents `half` (m): `margin`, or its
// thinnest half extent if that is less. Bullet keeps these shapes' margin inside their extents; a
// larger one turns the core inside out (the spoon's 1.5 mm plates against a 1 mm margin: GJK puts
// one face 0.25 mm out, its normal tilted by ~2 deg; docs/performance.md §4).
inline double marginInside(const btVector3& half, double margin) { return std::min(margin, half[half.minAxis()]); }

// A convex shape for one collision element of a link (primitive, or simplified hull of a mesh).
// `hull_vertices` is increased by the vertex count of a mesh hull.
btCollisionShape* makeConvexShape(const Geometry& g, const RobotModel& model, double margin,
                                  int max_hull_vertices, ShapeStore& store, int& hull_vertices);

// A static triangle-mesh shape (BVH) for a concave body.
btCollisionShape* makeStaticMeshShape(const geom::TriMesh& mesh, double margin, ShapeStore& store);

btTransform toBt(const Eigen::Isometry3d& T);
Eigen::Isometry3d fromBt(const btTransform& T);
inline btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline btQuaternion btQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

}  // namespace feedsim::physics
