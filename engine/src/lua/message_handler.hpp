// The message handler of every protected call (private to src/lua): the Lua message, a hint when
// it names a global the sandbox withholds, and a traceback:
//   "scripts/x.lua:17: message\nstack traceback:\n\t...".
#pragma once

#include <lua.hpp>

namespace feedsim::lua {

// lua_pcall message handler; a message that already has a traceback (re-raised by require) is kept.
int messageHandler(lua_State* L);
// traceback(co, msg) for scripts that run coroutines: msg (with the withheld-global hint) plus
// the traceback of coroutine `co`'s stack where it failed; msg as is when it has one already.
int coroutineTraceback(lua_State* L);

}  // namespace feedsim::lua
