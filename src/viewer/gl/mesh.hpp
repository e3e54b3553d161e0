// Geometry on the GPU: flat-shaded triangle meshes (one normal per triangle; attribute 0
// position, 1 normal, in the mesh frame, m), optionally drawn instanced (attribute 2 an offset
// in the world, 3 a colour, per instance), and batches of coloured lines (0 position, 3 colour).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "feedsim/geom.hpp"
#include "viewer/gl/gl.hpp"

namespace feedsim::viewer::gl {

class Mesh {
 public:
  Mesh() = default;
  // Uploads `mesh` with each vertex mapped by T * diag(scale) (the mesh frame -> the drawn frame).
  explicit Mesh(const geom::TriMesh& mesh, const Eigen::Isometry3d& T = Eigen::Isometry3d::Identity(),
                const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());
  ~Mesh();
  Mesh(Mesh&& o) noexcept;
  Mesh& operator=(Mesh&& o) noexcept;
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;

  void draw() const;
  // Per-instance {offset x, y, z, colour r, g, b}, 6 floats each; then draws that many copies.
  void drawInstanced(const std::vector<float>& instances);
  bool empty() const { return count_ == 0; }

 private:
  void release();
  GLuint vao_ = 0, vbo_ = 0, instances_ = 0;
  GLsizei count_ = 0;
};

class Lines {
 public:
  Lines();
  ~Lines();
  Lines(const Lines&) = delete;
  Lines& operator=(const Lines&) = delete;
  // A segment from a to b (world, m) in colour rgb (0..1).
  void add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3f& rgb);
  // A polyline through `points`.
  void strip(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3f& rgb);
  void clear() { data_.clear(); }
  // Uploads and draws the segments added since clear().
  void draw();

 private:
  GLuint vao_ = 0, vbo_ = 0;
  std::vector<float> data_;
};

}  // namespace feedsim::viewer::gl
