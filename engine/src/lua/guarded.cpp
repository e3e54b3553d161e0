#include "lua/guarded.hpp"

#include <cstdio>
#include <cstring>
#include <exception>

#include "lua/runtime.hpp"

namespace feedsim::lua {
namespace {

// Raises `message` at the first caller that is not an API prelude (Runtime::api_chunks): the
// user's line, not the scenario API's. A plain C function.
int raiseAtUser(lua_State* L, const char* message) {
  const Runtime& rt = runtimeOf(L);
  lua_Debug ar;
  for (int level = 1; !rt.api_chunks.empty() && lua_getstack(L, level, &ar); ++level) {
    lua_getinfo(L, "Sl", &ar);
    bool api = false;
    for (const std::string& chunk : rt.api_chunks) api = api || chunk == ar.source;
    if (!api && ar.currentline > 0) {
      lua_pushfstring(L, "%s:%d: %s", ar.short_src, ar.currentline, message);
      return lua_error(L);
    }
  }
  return luaL_error(L, "%s", message);
}

}  // namespace

int runGuarded(lua_State* L, Binding body) {
  char message[1024];  // trivially destructible: safe to unwind by longjmp
  int results = -1;
  {
    try {
      Result<int> r = body(L);
      if (r && *r < 0) std::snprintf(message, sizeof message, "a binding returned %d results", *r);
      else if (r) results = *r;
      else std::snprintf(message, sizeof message, "%s", r.error().message.c_str());
    } catch (const std::exception& e) {
      std::snprintf(message, sizeof message, "%s", e.what());
    } catch (...) {
      std::snprintf(message, sizeof message, "unknown C++ exception in a binding");
    }
  }
  if (results < 0) return raiseAtUser(L, message);  // no C++ object is alive any more
  return results;
}

}  // namespace feedsim::lua
