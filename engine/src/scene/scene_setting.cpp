// Scene settings as text ("user.mode = \"toggle\""): written into key logs, read back by replay.
#include <cctype>
#include <cstdio>

#include "core/text.hpp"
#include "feedsim/number_text.hpp"
#include "feedsim/scene.hpp"
#include "lua/lua_state.hpp"
#include "scene/scene_setting_lua.hpp"

namespace feedsim {
namespace {

bool isFieldName(std::string_view f) {
  if (f.empty() || f.front() == '.' || f.back() == '.') return false;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(f[i]);
    if (c == '.') {
      if (f[i + 1] == '.' || std::isdigit(static_cast<unsigned char>(f[i + 1]))) return false;
    } else if (!(std::isalnum(c) || c == '_')) {
      return false;
    }
  }
  return !std::isdigit(static_cast<unsigned char>(f.front()));
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\%03u", u);  // 3 digits: a following digit is not read into it
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

using text::trim;

}  // namespace

std::string formatSceneSetting(const SceneSetting& setting) {
  std::string value;
  if (const double* d = std::get_if<double>(&setting.value)) {
    value = shortestNumber(*d);
  } else if (const bool* b = std::get_if<bool>(&setting.value)) {
    value = *b ? "true" : "false";
  } else if (const std::string* s = std::get_if<std::string>(&setting.value)) {
    value = quoted(*s);
  } else {
    value = "{";
    const auto& list = std::get<std::vector<double>>(setting.value);
    for (std::size_t i = 0; i < list.size(); ++i) value += (i ? ", " : "") + shortestNumber(list[i]);
    value += "}";
  }
  return setting.field + " = " + value;
}

Result<SceneSetting> parseSceneSetting(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos) return Error{"expected FIELD = VALUE (got '" + std::string(text) + "')"};
  const std::string field(trim(text.substr(0, eq)));
  const std::string literal(trim(text.substr(eq + 1)));
  if (!isFieldName(field)) return Error{"bad field name '" + field + "' (expected a dotted path such as user.mode)"};
  if (literal.empty()) return Error{"missing value for '" + field + "'"};
  // The value is Lua text: evaluated in an empty sandbox with a tiny budget, so only literals make sense.
  lua::SandboxOptions options;
  options.instruction_budget = 10000;
  lua::LuaState lua(options);
  if (Status s = lua.runString("return " + literal, "setting", 1); !s.ok())
    return Error{"bad value for '" + field + "': " + literal};
  auto value = lua::settingValue(lua.L(), -1, "value of '" + field + "'");
  if (!value) return value.error();
  return SceneSetting{field, std::move(value.value())};
}

}  // namespace feedsim
