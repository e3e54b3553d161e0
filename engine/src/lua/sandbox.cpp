#include "lua/sandbox.hpp"

#include <cstring>

#include "lua/require.hpp"
#include "lua/runtime.hpp"
#include "lua/strict_globals.hpp"
#include "lua/string_guard.hpp"

// Every function here is a plain C function: no C++ object lives in a frame a Lua error unwinds.
namespace feedsim::lua {
namespace {

// __index of a library table with withheld members. Upvalues: library name, set of withheld
// names, hint. Withheld names raise; any other missing name reads as nil.
int withheldField(lua_State* L) {
  if (lua_type(L, 2) == LUA_TSTRING) {
    lua_pushvalue(L, 2);
    if (lua_rawget(L, lua_upvalueindex(2)) != LUA_TNIL)
      return luaL_error(L, "'%s.%s' is not available in the sandbox%s", lua_tostring(L, lua_upvalueindex(1)),
                        lua_tostring(L, 2), lua_tostring(L, lua_upvalueindex(3)));
  }
  return 0;
}

// Gives the library table at `lib` a protected metatable raising for the names in the set on top
// (popped): "'os.execute' is not available in the sandbox (hint)".
void withholdFields(lua_State* L, int lib, const char* name, const char* hint) {
  lib = lua_absindex(L, lib);
  const int set = lua_gettop(L);
  lua_newtable(L);
  lua_pushstring(L, name);
  lua_pushvalue(L, set);
  lua_pushstring(L, hint);
  lua_pushcclosure(L, withheldField, 3);
  lua_setfield(L, -2, "__index");
  lua_pushboolean(L, 0);
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, lib);
  lua_settop(L, set - 1);
}

// load(chunk [, chunkname [, mode [, env]]]) with mode forced to "t". Upvalue: Lua's load.
int textLoad(lua_State* L) {
  if (lua_gettop(L) < 3) lua_settop(L, 3);  // an absent env stays absent: the chunk gets the sandbox
  lua_pushliteral(L, "t");
  lua_replace(L, 3);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// collectgarbage([opt]) for "collect" (the default), "count" and "step" only.
int harmlessGc(lua_State* L) {
  const char* opt = luaL_optstring(L, 1, "collect");
  if (std::strcmp(opt, "collect") == 0) {
    lua_gc(L, LUA_GCCOLLECT);
    lua_pushinteger(L, 0);
  } else if (std::strcmp(opt, "count") == 0) {
    lua_pushnumber(L, lua_gc(L, LUA_GCCOUNT) + lua_gc(L, LUA_GCCOUNTB) / 1024.0);
  } else if (std::strcmp(opt, "step") == 0) {
    lua_pushboolean(L, lua_gc(L, LUA_GCSTEP, 0));
  } else {
    return luaL_error(L, "collectgarbage('%s') is not available in the sandbox (only 'collect', 'count' and 'step')",
                      opt);
  }
  return 1;
}

// math.randomseed(x [, y]) that refuses the unseeded form (runs stay reproducible). Upvalue: the original.
int seededRandomseed(lua_State* L) {
  if (lua_isnoneornil(L, 1))
    return luaL_error(L, "math.randomseed needs a seed in the sandbox (runs must be reproducible)");
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// setmetatable(t, mt) refusing a metatable with __gc: finalizers run with hooks off (at a
// collection or at close), where neither the budget nor the wall-clock limit can stop them.
// Upvalue: the original.
int noFinalizerSetmetatable(lua_State* L) {
  if (lua_type(L, 2) == LUA_TTABLE) {
    lua_pushliteral(L, "__gc");
    const bool gc = lua_rawget(L, 2) != LUA_TNIL;
    lua_pop(L, 1);
    if (gc)
      return luaL_error(L, "setmetatable: __gc finalizers are not available in the sandbox (they run outside the "
                           "instruction budget)");
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// xpcall's message handler around the script's (upvalue 1). An error raised by the budget's
// hook reaches the handler with Lua's hooks still off (the hook did not return), where a looping
// handler could never be stopped: after the budget or the wall clock ran out, the message goes
// on as it is.
int budgetAwareHandler(lua_State* L) {
  const Runtime& rt = runtimeOf(L);
  if (rt.exceeded || rt.late) return 1;
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

int returnAll(lua_State* L, int, lua_KContext) { return lua_gettop(L); }

// xpcall(f, msgh, ...) with msgh behind budgetAwareHandler; f may yield. Upvalue: the original.
int guardedXpcall(lua_State* L) {
  luaL_checkany(L, 2);
  lua_pushvalue(L, 2);
  lua_pushcclosure(L, budgetAwareHandler, 1);
  lua_replace(L, 2);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_callk(L, lua_gettop(L) - 1, LUA_MULTRET, 0, returnAll);
  return lua_gettop(L);
}

void openLib(lua_State* L, const char* name, lua_CFunction open) {
  luaL_requiref(L, name, open, 1);
  lua_pop(L, 1);
}

// Replaces global table[field] (a function) by `wrapper` with the original as upvalue.
void wrap(lua_State* L, const char* table, const char* field, lua_CFunction wrapper) {
  if (table) lua_getglobal(L, table);
  else lua_pushglobaltable(L);
  lua_getfield(L, -1, field);
  lua_pushcclosure(L, wrapper, 1);
  lua_setfield(L, -2, field);
  lua_pop(L, 1);
}

// The global `os` of the sandbox: clock and time; other os names raise.
void openOsSubset(lua_State* L) {
  lua_pushcfunction(L, luaopen_os);
  lua_call(L, 0, 1);  // the full library, not registered anywhere
  const int full = lua_gettop(L);
  lua_newtable(L);
  const int os = lua_gettop(L);
  lua_newtable(L);  // withheld names: every other member of the full library
  lua_pushnil(L);
  while (lua_next(L, full) != 0) {
    lua_pop(L, 1);
    const char* k = lua_tostring(L, -1);
    if (std::strcmp(k, "clock") == 0 || std::strcmp(k, "time") == 0) {
      lua_pushvalue(L, -1);
      lua_pushvalue(L, -1);
      lua_rawget(L, full);
      lua_rawset(L, os);
    } else {
      lua_pushvalue(L, -1);
      lua_pushboolean(L, 1);
      lua_rawset(L, -4);
    }
  }
  withholdFields(L, os, "os", " (only os.clock and os.time; trusted scripts need allow_io)");
  lua_setglobal(L, "os");
  lua_pop(L, 1);
}

// Withholds string.dump (binary chunks): removed, and its name raises.
void withholdStringDump(lua_State* L) {
  lua_getglobal(L, LUA_STRLIBNAME);
  lua_pushnil(L);
  lua_setfield(L, -2, "dump");
  lua_newtable(L);
  lua_pushboolean(L, 1);
  lua_setfield(L, -2, "dump");
  withholdFields(L, -2, "string", " (no binary chunks)");
  lua_pop(L, 1);
}

}  // namespace

int openSandbox(lua_State* L) {
  const Runtime& rt = runtimeOf(L);
  const bool io = rt.options.allow_io;
  static const luaL_Reg libs[] = {{LUA_GNAME, luaopen_base},        {LUA_TABLIBNAME, luaopen_table},
                                  {LUA_STRLIBNAME, luaopen_string}, {LUA_MATHLIBNAME, luaopen_math},
                                  {LUA_UTF8LIBNAME, luaopen_utf8},  {LUA_COLIBNAME, luaopen_coroutine}};
  for (const auto& lib : libs) openLib(L, lib.name, lib.func);
  if (io) {
    openLib(L, LUA_IOLIBNAME, luaopen_io);
    openLib(L, LUA_OSLIBNAME, luaopen_os);
  } else {
    openOsSubset(L);
  }
  withholdStringDump(L);
  guardStringLibrary(L);
  wrap(L, nullptr, "load", textLoad);
  wrap(L, nullptr, "setmetatable", noFinalizerSetmetatable);
  wrap(L, nullptr, "xpcall", guardedXpcall);
  lua_pushcfunction(L, harmlessGc);
  lua_setglobal(L, "collectgarbage");
  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, kLoadedKey);
  lua_pushcfunction(L, sandboxRequire);
  lua_setglobal(L, "require");

  // Seeded before randomseed is wrapped: Lua 5.4's xoshiro256** from (seed, 0).
  lua_getglobal(L, LUA_MATHLIBNAME);
  lua_getfield(L, -1, "randomseed");
  lua_pushinteger(L, static_cast<lua_Integer>(rt.options.seed));
  lua_call(L, 1, 0);
  lua_pop(L, 1);
  wrap(L, LUA_MATHLIBNAME, "randomseed", seededRandomseed);

  // Withheld globals read as nil (so `if io then` works) and cannot be assigned.
  lua_newtable(L);
  for (const char* name : {"debug", "package", "io", "dofile", "loadfile"}) {
    if (io && (std::strcmp(name, "io") == 0 || std::strcmp(name, "dofile") == 0 || std::strcmp(name, "loadfile") == 0))
      continue;
    lua_pushnil(L);
    lua_setglobal(L, name);
    lua_pushboolean(L, 1);
    lua_setfield(L, -2, name);
  }
  lua_setfield(L, LUA_REGISTRYINDEX, kWithheldKey);
  installStrictGlobals(L);
  return 0;
}

}  // namespace feedsim::lua
