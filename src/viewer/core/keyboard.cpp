// Keyboard key names <-> codes.
#include "viewer/core/keyboard.hpp"

#include <cctype>
#include <utility>

namespace feedsim::viewer {
namespace {

// Every named key, in the order keyCodeNames() lists them.
const std::vector<std::pair<std::string, int>>& table() {
  static const std::vector<std::pair<std::string, int>> t = [] {
    std::vector<std::pair<std::string, int>> v;
    for (char c = 'A'; c <= 'Z'; ++c) v.emplace_back(std::string(1, c), c);
    for (char c = '0'; c <= '9'; ++c) v.emplace_back(std::string(1, c), c);
    using namespace keycode;
    for (auto [name, code] : {std::pair{"Space", Space}, std::pair{"Apostrophe", Apostrophe}, std::pair{"Comma", Comma},
                              std::pair{"Minus", Minus}, std::pair{"Period", Period}, std::pair{"Slash", Slash},
                              std::pair{"Semicolon", Semicolon}, std::pair{"Equal", Equal},
                              std::pair{"LeftBracket", LeftBracket}, std::pair{"Backslash", Backslash},
                              std::pair{"RightBracket", RightBracket}, std::pair{"Grave", Grave},
                              std::pair{"Escape", Escape}, std::pair{"Enter", Enter}, std::pair{"Tab", Tab},
                              std::pair{"Backspace", Backspace}, std::pair{"Insert", Insert}, std::pair{"Delete", Delete},
                              std::pair{"Right", Right}, std::pair{"Left", Left}, std::pair{"Down", Down},
                              std::pair{"Up", Up}, std::pair{"PageUp", PageUp}, std::pair{"PageDown", PageDown},
                              std::pair{"Home", Home}, std::pair{"End", End}, std::pair{"KPSubtract", KPSubtract},
                              std::pair{"KPAdd", KPAdd}})
      v.emplace_back(name, code);
    for (int i = 1; i <= 12; ++i) v.emplace_back("F" + std::to_string(i), F1 + i - 1);
    for (int i = 0; i <= 9; ++i) v.emplace_back("KP" + std::to_string(i), KP0 + i);
    return v;
  }();
  return t;
}

bool sameIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

}  // namespace

std::optional<int> keyCodeFromName(std::string_view name) {
  for (const auto& [n, code] : table())
    if (sameIgnoringCase(n, name)) return code;
  return std::nullopt;
}

std::string keyCodeName(int code) {
  for (const auto& [n, c] : table())
    if (c == code) return n;
  return "key " + std::to_string(code);
}

std::vector<std::string> keyCodeNames() {
  std::vector<std::string> names;
  for (const auto& [n, code] : table()) names.push_back(n);
  return names;
}

}  // namespace feedsim::viewer
