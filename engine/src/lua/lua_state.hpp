// A sandboxed Lua 5.4 state for scripts we did not write (private to the engine). Scripts see
// only safe libraries (lua/sandbox.hpp), unknown globals are errors, `require` loads only from
// allowed folders, math.random is seeded, and every call into Lua is protected, has a traceback
// and an instruction budget. Errors read "scripts/x.lua:17: message\nstack traceback:\n...".
#pragma once

#include <string>

#include <lua.hpp>

#include "feedsim/error.hpp"
#include "lua/runtime.hpp"
#include "lua/sandbox_options.hpp"

namespace feedsim::lua {

class LuaState {
 public:
  // For the budget arguments: use options.instruction_budget.
  static constexpr long long kDefaultBudget = -1;

  explicit LuaState(const SandboxOptions& options = {});
  ~LuaState();
  LuaState(const LuaState&) = delete;
  LuaState& operator=(const LuaState&) = delete;

  lua_State* L() const { return L_; }
  const SandboxOptions& options() const { return rt_.options; }

  // Runs the text file `path` (chunk "@path"; its folder becomes a require root), leaving
  // `nresults` values on the stack (LUA_MULTRET: all). Errors: "path:line: message" + traceback.
  Status runFile(const std::string& path, int nresults, long long budget = kDefaultBudget);
  // Loads text file `path` as a function (chunk "@path") onto the stack without running it; its
  // folder becomes a require root. Errors: "path:line: syntax error ...", "path: cannot open file".
  Status loadFile(const std::string& path);
  // Runs `code` as the text chunk "@chunkname" (so errors read "chunkname:line: ...").
  Status runString(const std::string& code, const std::string& chunkname, int nresults,
                   long long budget = kDefaultBudget);
  // lua_pcall of the function below `nargs` arguments with the traceback handler and a budget of
  // `budget` instructions for this call (0 = unlimited; a nested call shares its caller's).
  // Success leaves `nresults` values; failure pops the function and arguments.
  Status call(int nargs, int nresults, long long budget = kDefaultBudget);
  // Sets global `name` to `f` (raw, so it is a known global); `context` is its upvalue 1 as a
  // light userdata (lua_touserdata(L, lua_upvalueindex(1))).
  Status setFunction(const char* name, lua_CFunction f, void* context = nullptr);
  // Marks the file `path` (run with runFile) as an API prelude: errors raised by bindings it
  // calls are placed at the first caller outside it (the user's line).
  void addApiChunk(const std::string& path) { rt_.api_chunks.push_back("@" + path); }

 private:
  // Loads a text chunk (the function is left on the stack); `chunkname` is without the '@'.
  Status loadChunk(const char* text, size_t size, const std::string& chunkname);
  // Loads a text chunk, then calls it.
  Status run(const char* text, size_t size, const std::string& chunkname, int nresults, long long budget);
  Runtime rt_;
  lua_State* L_;
  Status init_;  // failure while building the sandbox (out of memory): returned by every run
};

}  // namespace feedsim::lua
