#include "feedsim/number_text.hpp"

#include <charconv>

namespace feedsim {

std::string shortestNumber(double v) {
  if (v == 0.0) return "0";  // also folds -0
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace feedsim
