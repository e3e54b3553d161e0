// The instruction budget (private to src/lua): a count hook that stops runaway scripts with
// "file:line: instruction budget of N exceeded (runaway script?)". Once exceeded, every further
// instruction raises again, so a script's own pcall cannot swallow it.
#pragma once

#include <lua.hpp>

namespace feedsim::lua {

// Installs the hook on L (new coroutines inherit it); no budget is running yet.
void installBudgetHook(lua_State* L);
// Starts counting `limit` instructions (0 = unlimited) and options.call_seconds of wall clock for
// one outermost protected call.
void startBudget(lua_State* L, long long limit);
// Stops counting after that call.
void stopBudget(lua_State* L);

}  // namespace feedsim::lua
