// Triangle meshes and the shape generators used for our own assets (arm links, utensils, plates,
// head, table). Pure geometry: no Bullet, no assimp. Units: metres; right-handed; CCW triangles
// seen from outside (outward normals).
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace feedsim::geom {

// An indexed triangle mesh, optionally named (the name becomes an OBJ object/group: a region).
struct TriMesh {
  std::string name;                                // region name, e.g. "face", "mouth", "floor"
  std::vector<Eigen::Vector3d> vertices;           // positions in the mesh frame (m)
  std::vector<std::array<int, 3>> triangles;       // vertex indices, CCW seen from outside
};

// Appends `src` to `dst` (indices re-based); dst keeps its name.
void append(TriMesh& dst, const TriMesh& src);
// Returns `m` with every vertex mapped by T (m_frame -> new frame).
TriMesh transformed(const TriMesh& m, const Eigen::Isometry3d& T);
// Axis-aligned bounding box of all vertices: {min, max} (m). Empty mesh: both zero.
std::array<Eigen::Vector3d, 2> bounds(const TriMesh& m);
// Signed volume enclosed by a closed mesh (m^3); positive for outward-facing triangles.
double volume(const TriMesh& m);

// One ring of a surface of revolution: an ellipse with semi-axes rx (along x) and ry (along y)
// at height z (m); a circle when rx == ry.
struct LatheRing {
  double rx, ry, z;
};
// Closed surface swept by `rings` about +z with `segments` facets (>= 3). The first and last
// rings are the poles (rx = ry = 0); the profile runs counter-clockwise in the (r, z) plane
// (solid on its left), which makes every triangle CCW seen from outside.
TriMesh lathe(const std::vector<LatheRing>& rings, int segments);

// Closed cylinder between points a and b (m), `segments` around (>= 3).
TriMesh cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int segments = 24);
// Closed capsule (cylinder with hemispherical ends) between the centres a and b (m).
TriMesh capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int segments = 24,
                int rings = 6);
// Closed box with half extents `half` (m), centred on `pose`'s origin, axes along pose's axes.
TriMesh box(const Eigen::Vector3d& half, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
// Closed UV sphere of radius r (m) at centre c.
TriMesh sphere(const Eigen::Vector3d& c, double r, int segments = 24, int rings = 12);
// Closed ellipsoid with semi-axes `radii` (m) about `pose`.
TriMesh ellipsoid(const Eigen::Vector3d& radii, const Eigen::Isometry3d& pose, int segments = 32,
                  int rings = 16);

// A mesh's surface prepared for distance queries: the triangles with their bounding boxes, in
// the mesh's frame (transform the mesh first for another).
class SurfaceDistance {
 public:
  explicit SurfaceDistance(const TriMesh& m);
  // Unsigned distance (m) from p to the closest point of any triangle, or `cap` when none is
  // nearer than it (the triangles farther away are skipped by their boxes); +inf for no triangles.
  double operator()(const Eigen::Vector3d& p, double cap = std::numeric_limits<double>::infinity()) const;
  bool empty() const { return tris_.empty(); }

 private:
  struct Tri {
    Eigen::Vector3d a, b, c, lo, hi;
  };
  std::vector<Tri> tris_;
};
// The point of triangle (a, b, c) closest to p (its inside, an edge or a corner).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

// Writes meshes as one Wavefront OBJ text, one `o NAME` object per mesh (its region name);
// `header` lines are written as `# ` comments first. Numbers printed with fixed precision (1e-6 m)
// so the output is byte-stable across runs.
std::string toObj(const std::vector<TriMesh>& meshes, const std::vector<std::string>& header = {});

}  // namespace feedsim::geom
