// The sandbox environment (private to src/lua). Scripts get base (without dofile and loadfile;
// load forced to text chunks; collectgarbage limited to "collect", "count" and "step"), string
// (without string.dump), table, math (seeded; randomseed needs a seed), coroutine, utf8, os with
// only os.clock and os.time, and require (lua/require.hpp); no io, debug or package. allow_io
// adds io, the full os, dofile and loadfile. Unknown globals are errors, reads and writes alike.
#pragma once

#include <lua.hpp>

namespace feedsim::lua {

// Builds the environment of runtimeOf(L).options in L's globals; run it under lua_pcall.
int openSandbox(lua_State* L);

}  // namespace feedsim::lua
