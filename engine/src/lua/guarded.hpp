// C++ bindings without longjmp through C++ frames (private to the engine; LÖVE's
// luax_catchexcept idea): a binding body returns an Error or throws, and the wrapper raises the
// Lua error ("scripts/x.lua:4: message") only after every C++ object of the body is destroyed.
#pragma once

#include <lua.hpp>

#include "feedsim/error.hpp"

namespace feedsim::lua {

// A binding body: reads its arguments with non-raising calls (lua_type, lua_to*), pushes its
// results and returns how many, or returns an Error / throws. It must not raise Lua errors itself.
using Binding = Result<int> (*)(lua_State* L);

// Runs `body`; an Error or exception becomes a Lua error at the caller's line (message truncated to 1 KiB).
int runGuarded(lua_State* L, Binding body);

// The lua_CFunction of a body: lua.setFunction("name", guarded<&body>).
template <Binding Body>
int guarded(lua_State* L) {
  return runGuarded(L, Body);
}

}  // namespace feedsim::lua
