#include "physics/shapes.hpp"

#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <LinearMath/btConvexHullComputer.h>

namespace feedsim::physics {

btTransform toBt(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  btMatrix3x3 b(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  return btTransform(b, btVector3(T.translation().x(), T.translation().y(), T.translation().z()));
}

Eigen::Isometry3d fromBt(const btTransform& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& b = T.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = b[r][c];
  out.translation() = Eigen::Vector3d(T.getOrigin().x(), T.getOrigin().y(), T.getOrigin().z());
  return out;
}

btCollisionShape* makeConvexShape(const Geometry& g, const RobotModel& model, double margin,
                                  int max_hull_vertices, ShapeStore& store, int& hull_vertices) {
  btCollisionShape* s = nullptr;
  switch (g.type) {
    case ShapeType::Box: {
      const btVector3 half(g.size.x() / 2, g.size.y() / 2, g.size.z() / 2);
      s = store.keep(new btBoxShape(half));
      margin = marginInside(half, margin);
      break;
    }
    case ShapeType::Sphere: s = store.keep(new btSphereShape(g.radius)); break;
    case ShapeType::Cylinder: {
      const btVector3 half(g.radius, g.radius, g.length / 2);
      s = store.keep(new btCylinderShapeZ(half));
      margin = marginInside(half, margin);
      break;
    }
    case ShapeType::Mesh: {
      if (g.mesh < 0) return nullptr;  // meshes not loaded
      const geom::TriMesh& m = model.meshes[static_cast<size_t>(g.mesh)].mesh;
      std::vector<btScalar> pts;
      pts.reserve(m.vertices.size() * 3);
      for (const auto& v : m.vertices) {
        pts.push_back(v.x() * g.scale.x());
        pts.push_back(v.y() * g.scale.y());
        pts.push_back(v.z() * g.scale.z());
      }
      btConvexHullComputer hull;
      hull.compute(pts.data(), 3 * sizeof(btScalar), static_cast<int>(m.vertices.size()), 0.0, 0.0);
      auto* shape = new btConvexHullShape();
      for (int i = 0; i < hull.vertices.size(); ++i) shape->addPoint(hull.vertices[i], false);
      shape->recalcLocalAabb();
      shape->setMargin(margin);
      if (shape->getNumPoints() > max_hull_vertices) {
        btShapeHull reducer(shape);
        reducer.buildHull(margin);
        auto* reduced = new btConvexHullShape();
        for (int i = 0; i < reducer.numVertices(); ++i) reduced->addPoint(reducer.getVertexPointer()[i], false);
        reduced->recalcLocalAabb();
        delete shape;
        shape = reduced;
      }
      shape->setMargin(margin);
      shape->recalcLocalAabb();  // the cached AABB includes the margin: recompute after setting it
      shape->initializePolyhedralFeatures();
      hull_vertices += shape->getNumPoints();
      s = store.keep(shape);
      break;
    }
  }
  s->setMargin(g.type == ShapeType::Sphere ? g.radius : margin);
  return s;
}

btCollisionShape* makeStaticMeshShape(const geom::TriMesh& mesh, double margin, ShapeStore& store) {
  auto& verts = store.vertex_data.emplace_back();
  auto& idx = store.index_data.emplace_back();
  for (const auto& v : mesh.vertices) {
    verts.push_back(v.x());
    verts.push_back(v.y());
    verts.push_back(v.z());
  }
  for (const auto& t : mesh.triangles) idx.insert(idx.end(), t.begin(), t.end());
  btIndexedMesh im;
  im.m_numTriangles = static_cast<int>(mesh.triangles.size());
  im.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(idx.data());
  im.m_triangleIndexStride = 3 * sizeof(int);
  im.m_numVertices = static_cast<int>(mesh.vertices.size());
  im.m_vertexBase = reinterpret_cast<const unsigned char*>(verts.data());
  im.m_vertexStride = 3 * sizeof(btScalar);
  im.m_indexType = PHY_INTEGER;
  im.m_vertexType = PHY_DOUBLE;
  auto* array = new btTriangleIndexVertexArray();
  array->addIndexedMesh(im, PHY_INTEGER);
  store.arrays.emplace_back(array);
  auto* shape = new btBvhTriangleMeshShape(array, true, true);
  shape->setMargin(margin);
  return store.keep(shape);
}

}  // namespace feedsim::physics
