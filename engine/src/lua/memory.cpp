#include "lua/memory.hpp"

#include <cstdio>
#include <cstdlib>

namespace feedsim::lua {
namespace {

// "file:line: " of the main thread's innermost Lua frame outside the API preludes, or "". Called
// by the allocator: it only reads the stack (lua_getstack and lua_getinfo "Sl" do not allocate).
std::string mainThreadPlace(const Runtime& rt) noexcept {
  if (!rt.main) return "";
  try {
    lua_Debug ar;
    for (int level = 0; lua_getstack(rt.main, level, &ar); ++level) {
      if (!lua_getinfo(rt.main, "Sl", &ar) || ar.currentline <= 0) continue;
      bool api = false;
      for (const std::string& chunk : rt.api_chunks) api = api || chunk == ar.source;
      if (api) continue;
      return std::string(ar.source[0] == '@' ? ar.source + 1 : ar.short_src) + ":" + std::to_string(ar.currentline) + ": ";
    }
  } catch (...) {  // no memory for the text either: no place
  }
  return "";
}

// lua_Alloc: Lua's own contract (free on nsize 0, realloc otherwise), with the count and the cap.
void* cappedAlloc(void* ud, void* ptr, size_t osize, size_t nsize) {
  Runtime& rt = *static_cast<Runtime*>(ud);
  const size_t old = ptr ? osize : 0;
  if (nsize == 0) {
    std::free(ptr);
    rt.memory_used -= old;
    return nullptr;
  }
  const size_t limit = rt.options.memory_limit;
  if (limit > 0 && nsize > old && (nsize - old > limit || rt.memory_used + (nsize - old) > limit)) {
    rt.memory_place = mainThreadPlace(rt);  // the last refusal is the one Lua raises
    rt.memory_refused = true;
    return nullptr;  // Lua collects and retries once, then raises "not enough memory"
  }
  void* p = std::realloc(ptr, nsize);
  if (p) rt.memory_used = rt.memory_used - old + nsize;
  return p;
}

// As luaL_newstate's: an error outside any protected call.
int panic(lua_State* L) {
  const char* msg = lua_tostring(L, -1);
  std::fprintf(stderr, "feedsim: unprotected Lua error: %s\n", msg ? msg : "(not a string)");
  return 0;
}

}  // namespace

lua_State* newCappedState(Runtime* rt) {
  lua_State* L = lua_newstate(cappedAlloc, rt);
  if (L) lua_atpanic(L, panic);
  return L;
}

std::string explainMemoryError(const Runtime& rt, const std::string& message) {
  static const std::string kLua = "not enough memory";
  if (!rt.memory_refused || message.compare(0, kLua.size(), kLua) != 0) return message;
  // The place: the first Lua frame of the traceback, when there is one ("\tpath:12: in ...").
  std::string place;
  for (size_t at = message.find("\n\t"); at != std::string::npos && place.empty(); at = message.find("\n\t", at + 2)) {
    const size_t end = message.find(": in ", at);
    const std::string frame = message.substr(at + 2, end == std::string::npos ? 0 : end - at - 2);
    if (!frame.empty() && frame[0] != '[') place = frame + ": ";
  }
  if (place.empty()) place = rt.memory_place;  // the main thread's error has no traceback: where it stood
  return place + "Lua memory limit of " + std::to_string(rt.options.memory_limit >> 20) + " MB exceeded (" + kLua +
         ")" + message.substr(kLua.size());
}

}  // namespace feedsim::lua
