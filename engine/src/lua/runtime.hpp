// The per-state data the sandbox's C functions need (private to src/lua): reachable from any
// lua_State of the state (coroutines too) through Lua's extra space, without raising.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <lua.hpp>

#include "lua/sandbox_options.hpp"

namespace feedsim::lua {

struct Runtime {
  SandboxOptions options;
  std::vector<std::string> api_chunks;   // chunk names ("@path") of API preludes: errors of bindings blame their caller
  std::vector<std::pair<std::string, std::string>> cut_chunk_names;  // files Lua names cut: {"...tail", whole} (chunk_names.hpp)
  std::vector<std::string> script_dirs;  // folders of the files run by runFile (require searches the newest first)
  long long limit = 0;                   // instruction budget of the running outermost call; 0 = none
  long long used = 0;                    // instructions counted so far in that call
  bool exceeded = false;                 // the budget ran out: every further instruction raises
  int depth = 0;                         // nesting of LuaState::call (a binding may call back)
  double deadline = 0.0;                 // steady-clock seconds the running outermost call must end by; 0 = none
  bool late = false;                     // that deadline passed: every further instruction raises
  std::string stop_message;              // the budget's or the deadline's first error ("file:line: ...")
  std::size_t memory_used = 0;           // bytes the state holds (lua/memory.cpp)
  bool memory_refused = false;           // an allocation was refused at options.memory_limit
  std::string memory_place;              // "file:line: " of the main thread's Lua frame at the last refusal, or ""
  lua_State* main = nullptr;             // the state's main thread (LuaState), for memory_place
};

// Registry keys of the sandbox's own tables.
inline constexpr const char* kLoadedKey = "feedsim.loaded";      // require's cache: name -> module value
inline constexpr const char* kWithheldKey = "feedsim.withheld";  // global names read as nil: name -> true

// Stores `rt` in L's extra space; threads created later inherit it (Lua copies the main thread's).
inline void attachRuntime(lua_State* L, Runtime* rt) { *static_cast<Runtime**>(lua_getextraspace(L)) = rt; }
// The Runtime of any thread of the state.
inline Runtime& runtimeOf(lua_State* L) { return **static_cast<Runtime**>(lua_getextraspace(L)); }

}  // namespace feedsim::lua
