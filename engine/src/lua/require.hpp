// The sandbox's `require` (private to src/lua): loads text modules found by resolveModule, runs
// them in the same sandbox with (name, path) as arguments, caches their value (true if none) by
// name, and reports require loops. Errors carry the module's own "file:line:".
#pragma once

#include <lua.hpp>

namespace feedsim::lua {

// require(name): a plain C function (owns no C++ objects, so its Lua errors unwind safely).
int sandboxRequire(lua_State* L);

}  // namespace feedsim::lua
