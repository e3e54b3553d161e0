#include "lua/budget.hpp"

#include <algorithm>

#include "lua/runtime.hpp"

namespace feedsim::lua {
namespace {

// Instructions between hook calls while a budget runs: the budget is exact up to the last step.
constexpr long long kStep = 1000;

int stepFor(const Runtime& rt) {
  if (rt.exceeded) return 1;
  if (rt.limit <= 0) return static_cast<int>(kStep);
  return static_cast<int>(std::clamp(rt.limit - rt.used, 1LL, kStep));
}

// A plain C hook (no C++ objects): raising from it unwinds only Lua's own frames.
void budgetHook(lua_State* L, lua_Debug* ar) {
  Runtime& rt = runtimeOf(L);
  if (rt.limit > 0 && !rt.exceeded) {
    rt.used += lua_gethookcount(L);  // this thread's step: coroutines keep the one they were created with
    rt.exceeded = rt.used >= rt.limit;
  }
  if (lua_gethookcount(L) != stepFor(rt)) lua_sethook(L, budgetHook, LUA_MASKCOUNT, stepFor(rt));
  if (!rt.exceeded) return;
  lua_getinfo(L, "Sl", ar);
  if (ar->currentline > 0)
    lua_pushfstring(L, "%s:%d: instruction budget of %I exceeded (runaway script?)", ar->short_src, ar->currentline,
                    static_cast<lua_Integer>(rt.limit));
  else
    lua_pushfstring(L, "%s: instruction budget of %I exceeded (runaway script?)", ar->short_src,
                    static_cast<lua_Integer>(rt.limit));
  lua_error(L);
}

}  // namespace

void installBudgetHook(lua_State* L) { lua_sethook(L, budgetHook, LUA_MASKCOUNT, static_cast<int>(kStep)); }

void startBudget(lua_State* L, long long limit) {
  Runtime& rt = runtimeOf(L);
  rt.limit = std::max(0LL, limit);
  rt.used = 0;
  rt.exceeded = false;
  lua_sethook(L, budgetHook, LUA_MASKCOUNT, stepFor(rt));
}

void stopBudget(lua_State* L) {
  Runtime& rt = runtimeOf(L);
  rt.limit = 0;
  rt.exceeded = false;
  lua_sethook(L, budgetHook, LUA_MASKCOUNT, stepFor(rt));
}

}  // namespace feedsim::lua
