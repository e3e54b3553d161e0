// Wavefront OBJ text writer declared in feedsim/geom.hpp (toObj). Locale-independent and
// byte-stable: numbers go through std::to_chars with 6 fixed decimals; "-0.000000" becomes
// "0.000000" so that tiny negative noise does not change the bytes.
#include <cctype>
#include <charconv>
#include <string_view>

#include "feedsim/geom.hpp"

namespace feedsim::geom {
namespace {

void appendFixed(std::string& out, double v) {
  char buf[512];  // enough for any finite double in fixed notation (<= 309 digits + 7)
  const auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, 6);
  std::string_view s = "nan";
  if (res.ec == std::errc()) s = std::string_view(buf, static_cast<size_t>(res.ptr - buf));
  if (s == "-0.000000") s = "0.000000";
  out += s;
}

void appendInt(std::string& out, long long v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, static_cast<size_t>(res.ptr - buf));
}

// One OBJ token: whitespace and control characters become '_'; empty becomes "mesh".
std::string objectName(const std::string& name) {
  if (name.empty()) return "mesh";
  std::string s = name;
  for (char& c : s)
    if (std::isspace(static_cast<unsigned char>(c)) || std::iscntrl(static_cast<unsigned char>(c))) c = '_';
  return s;
}

// Writes one header string as comment lines (one "# " line per '\n'-separated part).
void appendComment(std::string& out, const std::string& text) {
  size_t start = 0;
  while (true) {
    const size_t end = text.find('\n', start);
    const size_t count = end == std::string::npos ? std::string::npos : end - start;
    const std::string_view line = std::string_view(text).substr(start, count);
    out += line.empty() ? "#" : "# ";
    out += line;
    out += '\n';
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

}  // namespace

std::string toObj(const std::vector<TriMesh>& meshes, const std::vector<std::string>& header) {
  std::string out;
  for (const auto& h : header) appendComment(out, h);
  long long base = 1;  // OBJ indices are 1-based and global across objects
  for (const auto& m : meshes) {
    out += "o ";
    out += objectName(m.name);
    out += '\n';
    for (const auto& v : m.vertices) {
      out += "v ";
      appendFixed(out, v.x());
      out += ' ';
      appendFixed(out, v.y());
      out += ' ';
      appendFixed(out, v.z());
      out += '\n';
    }
    for (const auto& t : m.triangles) {
      out += 'f';
      for (int i : t) {
        out += ' ';
        appendInt(out, base + i);
      }
      out += '\n';
    }
    base += static_cast<long long>(m.vertices.size());
  }
  return out;
}

}  // namespace feedsim::geom
