// Unknown globals are errors (private to src/lua): reading or assigning a global that does not
// exist raises "scripts/x.lua:3: unknown global 'foo'"; names the sandbox withholds (registry
// kWithheldKey) read as nil and raise "'io' is not available in the sandbox" when assigned.
// Scripts keep module-level locals; hosts add globals with raw sets (LuaState::setFunction).
#pragma once

#include <lua.hpp>

namespace feedsim::lua {

// Gives L's global table the protected strict metatable; run under lua_pcall.
void installStrictGlobals(lua_State* L);

}  // namespace feedsim::lua
