#include "lua/values.hpp"

namespace feedsim::lua {

int pushStatus(lua_State* L, const Status& s) {
  lua_pushboolean(L, s.ok());
  if (s.ok()) return 1;
  lua_pushstring(L, s.error().message.c_str());
  return 2;
}

void pushVec3(lua_State* L, const Eigen::Vector3d& v) {
  lua_createtable(L, 3, 0);
  for (int i = 0; i < 3; ++i) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
}

std::optional<Eigen::Vector3d> toVec3(lua_State* L, int index) {
  index = lua_absindex(L, index);
  if (lua_type(L, index) != LUA_TTABLE || lua_rawlen(L, index) != 3) return std::nullopt;
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const bool number = lua_rawgeti(L, index, i + 1) == LUA_TNUMBER;
    v[i] = lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (!number) return std::nullopt;
  }
  if (!v.allFinite()) return std::nullopt;
  return v;
}

}  // namespace feedsim::lua
