#include "lua/strict_globals.hpp"

#include "lua/runtime.hpp"

// Plain C functions: no C++ object lives in a frame a Lua error unwinds.
namespace feedsim::lua {
namespace {

// True if key (stack index) is a withheld name (upvalue 1: the set).
bool withheld(lua_State* L, int key) {
  if (lua_type(L, key) != LUA_TSTRING) return false;
  lua_pushvalue(L, key);
  const bool w = lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL;
  lua_pop(L, 1);
  return w;
}

int unknownGlobal(lua_State* L, int key) {
  if (lua_type(L, key) == LUA_TSTRING) return luaL_error(L, "unknown global '%s'", lua_tostring(L, key));
  return luaL_error(L, "unknown global (a %s key)", luaL_typename(L, key));
}

// __index(_G, key)
int readGlobal(lua_State* L) {
  if (withheld(L, 2)) return 0;
  return unknownGlobal(L, 2);
}

// __newindex(_G, key, value)
int writeGlobal(lua_State* L) {
  if (withheld(L, 2)) return luaL_error(L, "'%s' is not available in the sandbox", lua_tostring(L, 2));
  return unknownGlobal(L, 2);
}

}  // namespace

void installStrictGlobals(lua_State* L) {
  lua_pushglobaltable(L);
  lua_newtable(L);
  lua_getfield(L, LUA_REGISTRYINDEX, kWithheldKey);
  lua_pushcclosure(L, readGlobal, 1);
  lua_setfield(L, -2, "__index");
  lua_getfield(L, LUA_REGISTRYINDEX, kWithheldKey);
  lua_pushcclosure(L, writeGlobal, 1);
  lua_setfield(L, -2, "__newindex");
  lua_pushboolean(L, 0);
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, -2);
  lua_pop(L, 1);
}

}  // namespace feedsim::lua
