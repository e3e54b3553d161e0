#include "scene/scene_setting_lua.hpp"

#include <cmath>

namespace feedsim::lua {
namespace {

void pushValue(lua_State* L, const SceneSetting::Value& v) {
  if (const double* d = std::get_if<double>(&v)) {
    lua_pushnumber(L, *d);
  } else if (const bool* b = std::get_if<bool>(&v)) {
    lua_pushboolean(L, *b);
  } else if (const std::string* s = std::get_if<std::string>(&v)) {
    lua_pushlstring(L, s->data(), s->size());
  } else {
    const auto& list = std::get<std::vector<double>>(v);
    lua_createtable(L, static_cast<int>(list.size()), 0);
    for (std::size_t i = 0; i < list.size(); ++i) {
      lua_pushnumber(L, list[i]);
      lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
    }
  }
}

}  // namespace

Status applySceneSetting(lua_State* L, int index, const SceneSetting& setting) {
  const std::string& f = setting.field;
  if (f.empty() || f.front() == '.' || f.back() == '.' || f.find("..") != std::string::npos)
    return Error{"set '" + f + "': bad field name (expected a dotted path such as user.mode)"};
  if (!lua_checkstack(L, 8)) return Error{"set '" + f + "': Lua stack overflow"};
  const int top = lua_gettop(L);
  lua_pushvalue(L, index);
  if (!lua_istable(L, -1)) {
    lua_settop(L, top);
    return Error{"set '" + f + "': the scene is not a table"};
  }
  std::size_t start = 0;
  for (std::size_t dot = f.find('.'); dot != std::string::npos; start = dot + 1, dot = f.find('.', start)) {
    const std::string key = f.substr(start, dot - start);
    lua_pushlstring(L, key.data(), key.size());
    const int t = lua_rawget(L, -2);
    if (t == LUA_TNIL) {
      lua_pop(L, 1);
      lua_newtable(L);
      lua_pushlstring(L, key.data(), key.size());
      lua_pushvalue(L, -2);
      lua_rawset(L, -4);
    } else if (t != LUA_TTABLE) {
      lua_settop(L, top);
      return Error{"set '" + f + "': '" + f.substr(0, dot) + "' is not a table"};
    }
    lua_remove(L, -2);
  }
  const std::string last = f.substr(start);
  lua_pushlstring(L, last.data(), last.size());
  pushValue(L, setting.value);
  lua_rawset(L, -3);
  lua_settop(L, top);
  return {};
}

Result<SceneSetting::Value> settingValue(lua_State* L, int index, const std::string& what) {
  index = lua_absindex(L, index);
  switch (lua_type(L, index)) {
    case LUA_TNUMBER: {
      const double v = lua_tonumber(L, index);
      if (!std::isfinite(v)) return Error{what + " must be a finite number"};
      return SceneSetting::Value(v);
    }
    case LUA_TBOOLEAN: return SceneSetting::Value(static_cast<bool>(lua_toboolean(L, index)));
    case LUA_TSTRING: return SceneSetting::Value(std::string(lua_tostring(L, index)));
    case LUA_TTABLE: {
      std::vector<double> list;
      const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, index));
      for (lua_Integer i = 1; i <= n; ++i) {
        const bool num = lua_rawgeti(L, index, i) == LUA_TNUMBER;
        const double v = lua_tonumber(L, -1);
        lua_pop(L, 1);
        if (!num || !std::isfinite(v)) return Error{what + " must be a list of finite numbers"};
        list.push_back(v);
      }
      lua_Integer keys = 0;
      for (lua_pushnil(L); lua_next(L, index) != 0; lua_pop(L, 1)) ++keys;
      if (keys != n) return Error{what + " must be a list of finite numbers"};
      return SceneSetting::Value(std::move(list));
    }
    default:
      return Error{what + " must be a number, a boolean, a string or a list of numbers (got " +
                   luaL_typename(L, index) + ")"};
  }
}

}  // namespace feedsim::lua
