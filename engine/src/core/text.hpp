// Small text helpers shared by the engine's line-based readers (private to the engine).
#pragma once

#include <string_view>

namespace feedsim::text {

// Space, tab, CR, LF, VT, FF (as std::isspace in the C locale).
inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

// `s` without leading and trailing blanks.
inline std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace feedsim::text
