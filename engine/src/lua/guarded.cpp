#include "lua/guarded.hpp"

#include <cstdio>
#include <exception>

namespace feedsim::lua {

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
  if (results < 0) return luaL_error(L, "%s", message);  // no C++ object is alive any more
  return results;
}

}  // namespace feedsim::lua
