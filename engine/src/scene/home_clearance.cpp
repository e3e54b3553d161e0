// The load-time check that the scene's static bodies leave the arm free in its home pose: the
// head, the plate and the table must not overlap the boxes of the arm's collision shapes.
#include <cmath>

#include "feedsim/kinematics.hpp"
#include "feedsim/number_text.hpp"
#include "feedsim/scene_model.hpp"

namespace feedsim {
namespace {

constexpr double kTolerance = 0.002;  // m: link boxes are shrunk by this much (shapes touching are fine)

// An oriented box: pose of its centre and half extents (m).
struct Box {
  Eigen::Isometry3d T_world_box;
  Eigen::Vector3d half;
  bool contains(const Eigen::Vector3d& p_world) const {
    const Eigen::Vector3d p = T_world_box.inverse() * p_world;
    return (p.cwiseAbs() - half).maxCoeff() < 0.0;
  }
};

// True if two oriented boxes overlap (the separating axis test: 3 + 3 face normals, 9 edge pairs).
bool overlap(const Box& a, const Box& b) {
  const Eigen::Matrix3d A = a.T_world_box.linear(), B = b.T_world_box.linear();
  const Eigen::Vector3d t = b.T_world_box.translation() - a.T_world_box.translation();
  auto separates = [&](const Eigen::Vector3d& axis) {
    if (axis.squaredNorm() < 1e-18) return false;  // parallel edges: covered by the face normals
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) ra += a.half[i] * std::abs(A.col(i).dot(axis)), rb += b.half[i] * std::abs(B.col(i).dot(axis));
    return std::abs(t.dot(axis)) > ra + rb;
  };
  for (int i = 0; i < 3; ++i)
    if (separates(A.col(i)) || separates(B.col(i))) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (separates(A.col(i).cross(B.col(j)))) return false;
  return true;
}

// The local bounding box of one collision geometry, in the link frame.
Box geometryBox(const RobotModel& model, const Geometry& g) {
  Box b{g.T_link_geom, Eigen::Vector3d::Zero()};
  switch (g.type) {
    case ShapeType::Box: b.half = g.size / 2; break;
    case ShapeType::Sphere: b.half.setConstant(g.radius); break;
    case ShapeType::Cylinder: b.half = Eigen::Vector3d(g.radius, g.radius, g.length / 2); break;
    case ShapeType::Mesh: {
      if (g.mesh < 0) break;
      const auto box = geom::bounds(model.meshes[static_cast<size_t>(g.mesh)].mesh);
      b.T_world_box.translate((box[0] + box[1]).cwiseProduct(g.scale) / 2);
      b.half = (box[1] - box[0]).cwiseProduct(g.scale) / 2;
      break;
    }
  }
  return b;
}

// True if p is inside the closed mesh `m` (in world coordinates through T): a ray along +x
// crosses its surface an odd number of times.
bool inside(const geom::TriMesh& m, const Eigen::Isometry3d& T, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = T.inverse() * p_world;
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<size_t>(t[0])];
    const Eigen::Vector3d e1 = m.vertices[static_cast<size_t>(t[1])] - a, e2 = m.vertices[static_cast<size_t>(t[2])] - a;
    const Eigen::Vector3d dir = Eigen::Vector3d::UnitX(), h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(h) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = dir.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

std::string at(const Eigen::Vector3d& p) {
  return "(" + shortestNumber(std::round(p.x() * 1000) / 1000) + ", " + shortestNumber(std::round(p.y() * 1000) / 1000) +
         ", " + shortestNumber(std::round(p.z() * 1000) / 1000) + ")";
}

}  // namespace

Status checkHomeClearance(const SceneModel& s) {
  KinematicsData kin;
  forwardKinematics(s.arm, s.home, kin);
  const Eigen::Isometry3d T_mount = s.def.arm.mount.transform();
  struct Static {
    const char* name;
    const std::vector<geom::TriMesh>* regions;
    Eigen::Isometry3d T;
  };
  const Static bodies[] = {{"head", &s.head_regions, s.def.head.pose.transform()},
                           {"plate", &s.plate_regions, s.def.plate.pose.transform()}};
  Eigen::Isometry3d T_table = s.def.table.top.transform();
  T_table.translate(Eigen::Vector3d(0, 0, -s.def.table.size.z() / 2));
  const Box table{T_table, s.def.table.size / 2 - Eigen::Vector3d::Constant(kTolerance)};
  for (size_t l = 0; l < s.arm.links.size(); ++l) {
    const Link& link = s.arm.links[l];
    for (const Geometry& g : link.collisions) {
      Box b = geometryBox(s.arm, g);
      b.T_world_box = T_mount * kin.T_root_link[l] * b.T_world_box;
      b.half -= Eigen::Vector3d::Constant(kTolerance);
      if (b.half.minCoeff() <= 0.0) continue;
      auto refuse = [&](const char* body, const Eigen::Vector3d& p) {
        return fail(s.def.source, std::string(body) + " overlaps the arm's link '" + link.name + "' in the home pose (at " +
                                      at(p) + " m); move the " + body + " or the arm's mount");
      };
      const Eigen::Vector3d c = b.T_world_box.translation();
      for (const Static& st : bodies)
        for (const geom::TriMesh& m : *st.regions) {
          for (const Eigen::Vector3d& v : m.vertices)
            if (b.contains(st.T * v)) return refuse(st.name, st.T * v);
          if (inside(m, st.T, c)) return refuse(st.name, c);
        }
      if (l != 0 && overlap(b, table)) return refuse("table", c);  // the base may stand on the table
    }
  }
  return {};
}

}  // namespace feedsim
