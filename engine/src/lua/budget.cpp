#include "lua/budget.hpp"

#include <algorithm>
#include <chrono>

#include "lua/runtime.hpp"

namespace feedsim::lua {
namespace {

// Instructions between hook calls while a budget runs: the budget is exact up to the last step.
constexpr long long kStep = 1000;

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int stepFor(const Runtime& rt) {
  if (rt.exceeded || rt.late) return 1;
  if (rt.limit <= 0) return static_cast<int>(kStep);
  return static_cast<int>(std::clamp(rt.limit - rt.used, 1LL, kStep));
}

// Raises the message on top, keeping the first one (a script's pcall may swallow the error).
void raise(lua_State* L, Runtime& rt) {
  if (rt.stop_message.empty()) rt.stop_message = lua_tostring(L, -1);
  lua_error(L);
}

// A plain C hook (no C++ objects): raising from it unwinds only Lua's own frames.
void budgetHook(lua_State* L, lua_Debug* ar) {
  Runtime& rt = runtimeOf(L);
  if (rt.limit > 0 && !rt.exceeded) {
    rt.used += lua_gethookcount(L);  // this thread's step: coroutines keep the one they were created with
    rt.exceeded = rt.used >= rt.limit;
  }
  if (rt.deadline > 0.0 && !rt.late) rt.late = nowSeconds() > rt.deadline;
  if (lua_gethookcount(L) != stepFor(rt)) lua_sethook(L, budgetHook, LUA_MASKCOUNT, stepFor(rt));
  if (!rt.exceeded && !rt.late) return;
  lua_getinfo(L, "Sl", ar);
  if (!rt.exceeded) {
    const char* where = ar->currentline > 0 ? lua_pushfstring(L, "%s:%d:", ar->short_src, ar->currentline)
                                            : lua_pushfstring(L, "%s:", ar->short_src);
    lua_pushfstring(L, "%s wall-clock limit of %f s per call exceeded (a slow script?)", where, rt.options.call_seconds);
    raise(L, rt);
  }
  if (ar->currentline > 0)
    lua_pushfstring(L, "%s:%d: instruction budget of %I exceeded (runaway script?)", ar->short_src, ar->currentline,
                    static_cast<lua_Integer>(rt.limit));
  else
    lua_pushfstring(L, "%s: instruction budget of %I exceeded (runaway script?)", ar->short_src,
                    static_cast<lua_Integer>(rt.limit));
  raise(L, rt);
}

}  // namespace

void installBudgetHook(lua_State* L) { lua_sethook(L, budgetHook, LUA_MASKCOUNT, static_cast<int>(kStep)); }

void startBudget(lua_State* L, long long limit) {
  Runtime& rt = runtimeOf(L);
  rt.limit = std::max(0LL, limit);
  rt.used = 0;
  rt.exceeded = false;
  rt.late = false;
  rt.stop_message.clear();
  rt.deadline = rt.options.call_seconds > 0.0 ? nowSeconds() + rt.options.call_seconds : 0.0;
  rt.memory_refused = false;
  rt.memory_place.clear();
  lua_sethook(L, budgetHook, LUA_MASKCOUNT, stepFor(rt));
}

void stopBudget(lua_State* L) {
  Runtime& rt = runtimeOf(L);
  rt.limit = 0;
  rt.exceeded = false;
  rt.late = false;
  rt.deadline = 0.0;
  lua_sethook(L, budgetHook, LUA_MASKCOUNT, stepFor(rt));
}

}  // namespace feedsim::lua
