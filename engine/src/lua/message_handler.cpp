#include "lua/message_handler.hpp"

#include <cstring>

#include "lua/runtime.hpp"

namespace feedsim::lua {
namespace {

constexpr const char* kTraceback = "\nstack traceback:\n";

// If `msg` names "(global 'NAME')" and NAME is withheld, pushes msg with a hint and returns it.
const char* withHint(lua_State* L, const char* msg) {
  static const char kGlobal[] = "(global '";
  const char* start = std::strstr(msg, kGlobal);
  if (!start) return msg;
  start += sizeof(kGlobal) - 1;
  const char* end = std::strchr(start, '\'');
  if (!end || end[1] != ')') return msg;
  lua_getfield(L, LUA_REGISTRYINDEX, kWithheldKey);
  if (!lua_istable(L, -1)) return msg;
  lua_pushlstring(L, start, static_cast<size_t>(end - start));
  const bool withheld = lua_rawget(L, -2) != LUA_TNIL;
  if (!withheld) return msg;
  lua_pushlstring(L, start, static_cast<size_t>(end - start));
  return lua_pushfstring(L, "%s; '%s' is not available in the sandbox", msg, lua_tostring(L, -1));
}

}  // namespace

int messageHandler(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  if (!msg) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
      msg = lua_tostring(L, -1);
    else
      msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  if (std::strstr(msg, kTraceback)) {
    lua_pushstring(L, msg);
    return 1;
  }
  luaL_traceback(L, L, withHint(L, msg), 1);
  return 1;
}

int coroutineTraceback(lua_State* L) {
  lua_State* co = lua_tothread(L, 1);
  const char* msg = lua_tostring(L, 2);
  if (!msg) msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 2));
  if (!co || std::strstr(msg, kTraceback)) {
    lua_pushstring(L, msg);
    return 1;
  }
  luaL_traceback(L, co, withHint(L, msg), 0);
  return 1;
}

}  // namespace feedsim::lua
