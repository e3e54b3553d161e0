// GLSL program building.
#include "viewer/gl/shader.hpp"

#include <vector>

namespace feedsim::viewer::gl {
namespace {

std::string infoLog(GLuint id, bool program) {
  GLint n = 0;
  program ? glGetProgramiv(id, GL_INFO_LOG_LENGTH, &n) : glGetShaderiv(id, GL_INFO_LOG_LENGTH, &n);
  std::vector<char> log(static_cast<std::size_t>(n > 0 ? n : 1), '\0');
  program ? glGetProgramInfoLog(id, n, nullptr, log.data()) : glGetShaderInfoLog(id, n, nullptr, log.data());
  return log.data();
}

Result<GLuint> compile(const std::string& name, GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(s, false);
    glDeleteShader(s);
    return Error{name + (type == GL_VERTEX_SHADER ? " vertex" : " fragment") + " shader: " + log};
  }
  return s;
}

}  // namespace

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = o.id_;
    o.id_ = 0;
  }
  return *this;
}

Result<Program> Program::build(const std::string& name, const char* vertex, const char* fragment) {
  auto vs = compile(name, GL_VERTEX_SHADER, vertex);
  if (!vs) return vs.error();
  auto fs = compile(name, GL_FRAGMENT_SHADER, fragment);
  if (!fs) {
    glDeleteShader(vs.value());
    return fs.error();
  }
  Program p;
  p.id_ = glCreateProgram();
  glAttachShader(p.id_, vs.value());
  glAttachShader(p.id_, fs.value());
  glLinkProgram(p.id_);
  glDeleteShader(vs.value());
  glDeleteShader(fs.value());
  GLint ok = 0;
  glGetProgramiv(p.id_, GL_LINK_STATUS, &ok);
  if (!ok) return Error{name + " shader: link: " + infoLog(p.id_, true)};
  return p;
}

void Program::set(const char* name, const Eigen::Matrix4f& m) const { glUniformMatrix4fv(uniform(name), 1, GL_FALSE, m.data()); }
void Program::set(const char* name, const Eigen::Matrix3f& m) const { glUniformMatrix3fv(uniform(name), 1, GL_FALSE, m.data()); }
void Program::set(const char* name, const Eigen::Vector3f& v) const { glUniform3f(uniform(name), v.x(), v.y(), v.z()); }
void Program::set(const char* name, int v) const { glUniform1i(uniform(name), v); }

}  // namespace feedsim::viewer::gl
