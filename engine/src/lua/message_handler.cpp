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

// Pushes and returns "file:line: " of the first frame of `at` with a line outside the API
// preludes (Runtime::api_chunks), or "".
const char* placeOf(lua_State* L, lua_State* at) {
  const Runtime& rt = runtimeOf(L);
  lua_Debug ar;
  for (int level = 0; lua_getstack(at, level, &ar); ++level) {
    lua_getinfo(at, "Sl", &ar);
    bool api = false;
    for (const std::string& chunk : rt.api_chunks) api = api || chunk == ar.source;
    if (ar.currentline > 0 && !api) return lua_pushfstring(L, "%s:%d: ", ar.short_src, ar.currentline);
  }
  lua_pushliteral(L, "");
  return "";
}

// Calls __tostring of value 1 (protected by the caller).
int callToString(lua_State* L) {
  if (!luaL_callmeta(L, 1, "__tostring")) lua_pushnil(L);
  return 1;
}

// The text of a non-string error object at `obj` of L: its __tostring (run protected, so a failing
// one is not a second error), else "(error object is a T value)", after the place of the first Lua
// frame of `at` ("file:line: ").
const char* describeErrorObject(lua_State* L, int obj, lua_State* at) {
  obj = lua_absindex(L, obj);
  lua_pushcfunction(L, callToString);
  lua_pushvalue(L, obj);
  if (lua_pcall(L, 1, 1, 0) == LUA_OK && lua_type(L, -1) == LUA_TSTRING) return lua_tostring(L, -1);
  lua_pop(L, 1);
  return lua_pushfstring(L, "%s(error object is a %s value)", placeOf(L, at), luaL_typename(L, obj));
}

// Lua's own messages raised inside a C function, which carry no place: `msg` after the place
// of the first Lua frame of `at`; other messages unchanged.
const char* withPlace(lua_State* L, const char* msg, lua_State* at) {
  for (const char* bare : {"C stack overflow", "attempt to yield across a C-call boundary",
                           "attempt to yield from outside a coroutine", "error in error handling"})
    if (std::strncmp(msg, bare, std::strlen(bare)) == 0) return lua_pushfstring(L, "%s%s", placeOf(L, at), msg);
  return msg;
}

}  // namespace

int messageHandler(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  msg = msg ? withPlace(L, msg, L) : describeErrorObject(L, 1, L);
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
  msg = msg ? withPlace(L, msg, co ? co : L) : describeErrorObject(L, 2, co ? co : L);
  if (!co || std::strstr(msg, kTraceback)) {
    lua_pushstring(L, msg);
    return 1;
  }
  luaL_traceback(L, co, withHint(L, msg), 0);
  return 1;
}

}  // namespace feedsim::lua
