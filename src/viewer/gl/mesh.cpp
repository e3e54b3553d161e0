// GPU meshes and line batches.
#include "viewer/gl/mesh.hpp"

#include <utility>

namespace feedsim::viewer::gl {

Mesh::Mesh(const geom::TriMesh& mesh, const Eigen::Isometry3d& T, const Eigen::Vector3d& scale) {
  std::vector<float> v;
  v.reserve(mesh.triangles.size() * 18);
  for (const auto& tri : mesh.triangles) {
    Eigen::Vector3d p[3];
    for (int i = 0; i < 3; ++i) p[i] = T * mesh.vertices[static_cast<std::size_t>(tri[i])].cwiseProduct(scale);
    Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    if (n.norm() < 1e-15) continue;
    n.normalize();
    for (const auto& q : p)
      for (double x : {q.x(), q.y(), q.z(), n.x(), n.y(), n.z()}) v.push_back(static_cast<float>(x));
  }
  count_ = static_cast<GLsizei>(v.size() / 6);
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

Mesh::~Mesh() { release(); }

void Mesh::release() {
  if (instances_) glDeleteBuffers(1, &instances_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  vao_ = vbo_ = instances_ = 0;
  count_ = 0;
}

Mesh::Mesh(Mesh&& o) noexcept
    : vao_(std::exchange(o.vao_, 0)), vbo_(std::exchange(o.vbo_, 0)), instances_(std::exchange(o.instances_, 0)),
      count_(std::exchange(o.count_, 0)) {}

Mesh& Mesh::operator=(Mesh&& o) noexcept {
  if (this != &o) {
    release();
    vao_ = std::exchange(o.vao_, 0);
    vbo_ = std::exchange(o.vbo_, 0);
    instances_ = std::exchange(o.instances_, 0);
    count_ = std::exchange(o.count_, 0);
  }
  return *this;
}

void Mesh::draw() const {
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, count_);
}

void Mesh::drawInstanced(const std::vector<float>& instances) {
  if (instances.empty()) return;
  glBindVertexArray(vao_);
  if (!instances_) {
    glGenBuffers(1, &instances_);
    glBindBuffer(GL_ARRAY_BUFFER, instances_);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glVertexAttribDivisor(2, 1);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glVertexAttribDivisor(3, 1);
  }
  glBindBuffer(GL_ARRAY_BUFFER, instances_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(float)), instances.data(), GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLES, 0, count_, static_cast<GLsizei>(instances.size() / 6));
}

Lines::Lines() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

Lines::~Lines() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void Lines::add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3f& rgb) {
  for (const Eigen::Vector3d* p : {&a, &b})
    for (float x : {static_cast<float>(p->x()), static_cast<float>(p->y()), static_cast<float>(p->z()), rgb.x(), rgb.y(), rgb.z()})
      data_.push_back(x);
}

void Lines::strip(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3f& rgb) {
  for (std::size_t i = 1; i < points.size(); ++i) add(points[i - 1], points[i], rgb);
}

void Lines::draw() {
  if (data_.empty()) return;
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data_.size() * sizeof(float)), data_.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(data_.size() / 6));
}

}  // namespace feedsim::viewer::gl
