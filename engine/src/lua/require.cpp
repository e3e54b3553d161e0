#include "lua/require.hpp"

#include "lua/chunk_names.hpp"
#include "lua/message_handler.hpp"
#include "lua/module_resolver.hpp"

namespace feedsim::lua {
namespace {

// Marks a module whose chunk is running (a require loop finds it).
char loadingSentinel;

}  // namespace

int sandboxRequire(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  lua_settop(L, 1);
  lua_getfield(L, LUA_REGISTRYINDEX, kLoadedKey);  // 2: the cache
  if (lua_getfield(L, 2, name) != LUA_TNIL) {
    if (lua_touserdata(L, -1) == &loadingSentinel)
      return luaL_error(L, "module '%s' is required while it loads (a require loop)", name);
    return 1;
  }
  lua_pop(L, 1);
  char path[4096];
  if (!resolveModule(runtimeOf(L), name, path, sizeof path)) return luaL_error(L, "%s", path);
  lua_pushcfunction(L, messageHandler);  // 3
  try {
    rememberChunkName(runtimeOf(L), path);  // its messages get its whole name back (LuaState::call)
  } catch (...) {  // out of memory: the name stays cut; nothing C++ crosses Lua's frames
  }
  if (luaL_loadfilex(L, path, "t") != LUA_OK) return lua_error(L);  // "path:line: ..." as Lua wrote it
  lua_pushlightuserdata(L, &loadingSentinel);
  lua_setfield(L, 2, name);
  lua_pushvalue(L, 1);
  lua_pushstring(L, path);
  if (lua_pcall(L, 2, 1, 3) != LUA_OK) {  // the message has the module's file:line and a traceback
    lua_pushnil(L);
    lua_setfield(L, 2, name);
    return lua_error(L);
  }
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
  }
  lua_pushvalue(L, -1);
  lua_setfield(L, 2, name);
  return 1;
}

}  // namespace feedsim::lua
