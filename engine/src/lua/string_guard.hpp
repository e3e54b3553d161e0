// The string library's functions that one C call can make run for hours, guarded (private to
// src/lua): string.find, match, gmatch and gsub refuse a pattern whose worst case on the subject,
// (subject length)^(repetitions + 1), is over kMaxPatternWork steps (Lua's matcher backtracks and
// the instruction hook cannot see inside it); string.rep refuses a result over the memory limit
// and returns "" at once for an empty one.
#pragma once

#include <lua.hpp>

namespace feedsim::lua {

// Steps a single pattern call may need in the worst case (about 10 s on this machine).
inline constexpr double kMaxPatternWork = 1e10;

// Replaces string.find/match/gmatch/gsub/rep of the state with their guarded versions.
void guardStringLibrary(lua_State* L);

}  // namespace feedsim::lua
