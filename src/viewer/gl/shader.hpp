// A linked GLSL 3.30 program from vertex and fragment source, with its uniforms looked up by name.
#pragma once

#include <string>

#include <Eigen/Core>

#include "feedsim/error.hpp"
#include "viewer/gl/gl.hpp"

namespace feedsim::viewer::gl {

class Program {
 public:
  Program() = default;
  ~Program();
  Program(Program&& o) noexcept : id_(o.id_) { o.id_ = 0; }
  Program& operator=(Program&& o) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  // Compiles and links; errors carry `name` and the driver's log ("lit shader: 0:12(3): error ...").
  static Result<Program> build(const std::string& name, const char* vertex, const char* fragment);
  void use() const { glUseProgram(id_); }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }
  void set(const char* name, const Eigen::Matrix4f& m) const;
  void set(const char* name, const Eigen::Matrix3f& m) const;
  void set(const char* name, const Eigen::Vector3f& v) const;
  void set(const char* name, int v) const;

 private:
  GLuint id_ = 0;
};

}  // namespace feedsim::viewer::gl
