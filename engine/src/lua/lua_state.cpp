#include "lua/lua_state.hpp"

#include <fstream>
#include <sstream>

namespace feedsim::lua {
namespace {

int traceback(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  luaL_traceback(L, L, msg ? msg : "(error object is not a string)", 1);
  return 1;
}

}  // namespace

LuaState::LuaState() : L_(luaL_newstate()) {
  // Only the libraries that cannot reach the file system or the process.
  static const luaL_Reg libs[] = {{LUA_GNAME, luaopen_base},        {LUA_TABLIBNAME, luaopen_table},
                                  {LUA_STRLIBNAME, luaopen_string}, {LUA_MATHLIBNAME, luaopen_math},
                                  {LUA_UTF8LIBNAME, luaopen_utf8},  {LUA_COLIBNAME, luaopen_coroutine}};
  for (const auto& lib : libs) {
    luaL_requiref(L_, lib.name, lib.func, 1);
    lua_pop(L_, 1);
  }
  for (const char* name : {"dofile", "loadfile", "load", "require", "collectgarbage"}) {
    lua_pushnil(L_);
    lua_setglobal(L_, name);
  }
  // Lua 5.4 seeds math.random randomly; scripts must be reproducible.
  lua_getglobal(L_, LUA_MATHLIBNAME);
  lua_getfield(L_, -1, "randomseed");
  lua_pushinteger(L_, 0);
  lua_call(L_, 1, 0);
  lua_pop(L_, 1);
}

LuaState::~LuaState() { lua_close(L_); }

Status LuaState::runFile(const std::string& path, int nresults) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path, "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  lua_pushcfunction(L_, traceback);
  const int handler = lua_gettop(L_);
  if (luaL_loadbufferx(L_, text.data(), text.size(), ("@" + path).c_str(), "t") != LUA_OK) {
    Error e{lua_tostring(L_, -1)};
    lua_settop(L_, handler - 1);
    return e;
  }
  if (lua_pcall(L_, 0, nresults, handler) != LUA_OK) {
    Error e{lua_tostring(L_, -1) ? lua_tostring(L_, -1) : "error"};
    lua_settop(L_, handler - 1);
    return e;
  }
  lua_remove(L_, handler);
  return std::nullopt;
}

}  // namespace feedsim::lua
