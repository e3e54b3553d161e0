// The Lua heap with a cap (private to src/lua): a state's allocations are counted in its Runtime
// and refused beyond SandboxOptions::memory_limit, which Lua raises as "not enough memory".
#pragma once

#include <string>

#include <lua.hpp>

#include "lua/runtime.hpp"

namespace feedsim::lua {

// A new state whose allocator counts into `rt` and refuses past rt->options.memory_limit; null
// when even the state cannot be made.
lua_State* newCappedState(Runtime* rt);

// "Lua memory limit of 256 MB exceeded" when the last error was the cap refusing an allocation,
// else `message` unchanged.
std::string explainMemoryError(const Runtime& rt, const std::string& message);

}  // namespace feedsim::lua
