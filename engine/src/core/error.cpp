#include "feedsim/error.hpp"

#include <cmath>

#include "feedsim/number_text.hpp"

namespace feedsim {

Error fail(const std::string& file, int line, const std::string& what) {
  std::string m = file;
  m.append(":").append(std::to_string(line)).append(": ").append(what);
  return Error{m};
}

Error fail(const std::string& file, const std::string& what) {
  std::string m = file;
  m.append(": ").append(what);
  return Error{m};
}

Error fieldError(const std::string& prefix, const std::string& field, const std::string& rule, const std::string& got) {
  return Error{prefix + "." + field + " " + rule + " (got " + got + ")"};
}

Status checkReal(const std::string& prefix, const std::string& field, double v, bool ok, const std::string& rule) {
  if (!std::isfinite(v)) return fieldError(prefix, field, "must be finite", shortestNumber(v));
  if (!ok) return fieldError(prefix, field, rule, shortestNumber(v));
  return {};
}

Status checkRange(const std::string& field, double v, double lo, double hi, bool lo_open) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (ok) return {};
  return Error{field + " must be in " + (lo_open ? "(" : "[") + shortestNumber(lo) + ", " + shortestNumber(hi) + "] (got " +
               shortestNumber(v) + ")"};
}

}  // namespace feedsim
