// A Lua 5.4 state for scripts we did not write (private to the engine): only the safe standard
// libraries, chunks named after their files so errors read "file.lua:17: message", every call
// protected with a traceback. Issue 4 grows this into the full sandbox and bindings.
#pragma once

#include <string>

#include <lua.hpp>

#include "feedsim/error.hpp"

namespace feedsim::lua {

class LuaState {
 public:
  LuaState();  // math.random is seeded with 0: the same script gives the same numbers
  ~LuaState();
  LuaState(const LuaState&) = delete;
  LuaState& operator=(const LuaState&) = delete;

  lua_State* L() const { return L_; }
  // Loads and runs a text chunk from `path` (named "@path"), leaving `nresults` values on the
  // stack. Errors carry "path:line: message" and a traceback.
  Status runFile(const std::string& path, int nresults);

 private:
  lua_State* L_;
};

}  // namespace feedsim::lua
