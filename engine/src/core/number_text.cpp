#include "feedsim/number_text.hpp"

#include <charconv>

namespace feedsim {

std::string shortestNumber(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

void appendNumber(std::string& out, double v) {
  if (v == 0.0) {  // also folds -0
    out += '0';
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace feedsim
