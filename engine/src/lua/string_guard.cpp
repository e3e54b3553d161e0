#include "lua/string_guard.hpp"

#include <cmath>
#include <cstring>

#include "lua/runtime.hpp"

// Plain C functions: no C++ object lives in a frame a Lua error unwinds.
namespace feedsim::lua {
namespace {

// log10 of the worst-case steps of matching pattern p (len bytes) against n bytes: each item
// that repeats ('*', '+', '-') or is a back-reference (%1..%9) can try every position for each
// choice of the items before it, and an unanchored match retries from every start.
double logWork(const char* p, size_t len, size_t n) {
  size_t i = 0;
  int repeats = 0, optional = 0;
  const bool anchored = len > 0 && p[0] == '^';
  if (anchored) ++i;
  while (i < len) {
    const char c = p[i];
    if (c == '(' || c == ')') {
      ++i;
      continue;
    }
    if (c == '%' && i + 1 >= len) {  // a trailing '%': Lua refuses the pattern
      ++i;
      continue;
    }
    if (c == '%') {
      const char k = p[i + 1];
      if (k == 'b') {  // %bxy: balanced, linear
        i += 4;
        continue;
      }
      if (k == 'f') {  // %f[set]: a frontier, then its set
        i += 2;
        if (i >= len || p[i] != '[') continue;
      } else if (k >= '0' && k <= '9') {
        ++repeats;
        i += 2;
        continue;
      } else {
        i += 2;
      }
    }
    if (i < len && p[i] == '[') {  // a set, to its ']' (a leading '^' and ']' are members)
      ++i;
      if (i < len && p[i] == '^') ++i;
      if (i < len && p[i] == ']') ++i;
      while (i < len && p[i] != ']') i += p[i] == '%' ? 2 : 1;
      ++i;
    } else if (c != '%') {
      ++i;
    }
    if (i < len && (p[i] == '*' || p[i] == '+' || p[i] == '-')) {
      ++repeats;
      ++i;
    } else if (i < len && p[i] == '?') {
      ++optional;
      ++i;
    }
  }
  const double ln = std::log10(static_cast<double>(n) + 1.0);
  return (repeats + (anchored ? 0 : 1)) * ln + optional * std::log10(2.0);
}

// Raises when the call `name`(s, p, ...) could outlast kMaxPatternWork (plain finds never do).
void checkPattern(lua_State* L, const char* name, bool plain_allowed) {
  size_t n = 0, len = 0;
  luaL_checklstring(L, 1, &n);
  const char* p = luaL_checklstring(L, 2, &len);
  if (plain_allowed && lua_toboolean(L, 4)) return;
  if (!std::strpbrk(p, "^$*+?.([%-") && std::strlen(p) == len) return;  // no specials: a plain search
  if (logWork(p, len, n) <= std::log10(kMaxPatternWork)) return;
  luaL_error(L, "string.%s: the pattern '%s' on a subject of %I bytes could take more than %I steps (nested "
                "repetitions backtrack); use a simpler pattern, a shorter subject or a plain find",
             name, len > 60 ? "(long)" : p, static_cast<lua_Integer>(n), static_cast<lua_Integer>(kMaxPatternWork));
}

// The original function (upvalue 1) after its arguments are on the stack.
int callOriginal(lua_State* L) {
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// string.find/match/gmatch/gsub checked first. Upvalues: the original, its name, and whether a
// 4th argument `plain` turns patterns off (find).
int guardedPattern(lua_State* L) {
  checkPattern(L, lua_tostring(L, lua_upvalueindex(2)), lua_toboolean(L, lua_upvalueindex(3)));
  return callOriginal(L);
}

// string.rep(s, n [, sep]): an empty result without its n-step loop; no result over the memory limit.
int guardedRep(lua_State* L) {
  size_t len = 0, sep = 0;
  luaL_checklstring(L, 1, &len);
  const lua_Integer n = luaL_checkinteger(L, 2);
  luaL_optlstring(L, 3, "", &sep);
  if (n > 0) {
    const double total = static_cast<double>(n) * static_cast<double>(len) + static_cast<double>(n - 1) * static_cast<double>(sep);
    if (total == 0.0) {
      lua_pushliteral(L, "");
      return 1;
    }
    const double limit = static_cast<double>(runtimeOf(L).options.memory_limit);
    if (limit > 0.0 && total > limit)
      return luaL_error(L, "string.rep: a result of %I bytes is over the Lua memory limit of %I bytes",
                        static_cast<lua_Integer>(total), static_cast<lua_Integer>(limit));
  }
  return callOriginal(L);
}

}  // namespace

void guardStringLibrary(lua_State* L) {
  lua_getglobal(L, LUA_STRLIBNAME);
  for (const char* name : {"find", "match", "gmatch", "gsub"}) {
    lua_getfield(L, -1, name);
    lua_pushstring(L, name);
    lua_pushboolean(L, name[0] == 'f');
    lua_pushcclosure(L, guardedPattern, 3);
    lua_setfield(L, -2, name);
  }
  lua_getfield(L, -1, "rep");
  lua_pushcclosure(L, guardedRep, 1);
  lua_setfield(L, -2, "rep");
  lua_pop(L, 1);
}

}  // namespace feedsim::lua
