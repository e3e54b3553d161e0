#include "lua/lua_state.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lua/budget.hpp"
#include "lua/chunk_names.hpp"
#include "lua/memory.hpp"
#include "lua/message_handler.hpp"
#include "lua/sandbox.hpp"

namespace fs = std::filesystem;

namespace feedsim::lua {
namespace {

// The error message on top of the stack (a string once the handler ran).
std::string topMessage(lua_State* L) {
  if (lua_type(L, -1) == LUA_TSTRING) return lua_tostring(L, -1);
  return std::string("(error object is a ") + luaL_typename(L, -1) + " value)";
}

// setFunction's protected part. Stack: name, &f, context (light userdata all).
int setGlobalFunction(lua_State* L) {
  lua_pushglobaltable(L);
  lua_pushstring(L, static_cast<const char*>(lua_touserdata(L, 1)));
  lua_pushvalue(L, 3);
  lua_CFunction f = *static_cast<lua_CFunction*>(lua_touserdata(L, 2));
  lua_pushcclosure(L, f, 1);
  lua_rawset(L, -3);
  return 0;
}

}  // namespace

LuaState::LuaState(const SandboxOptions& options) : L_(nullptr) {
  rt_.options = options;
  L_ = newCappedState(&rt_);
  if (!L_) {
    init_ = Error{"cannot create a Lua state (out of memory)"};
    return;
  }
  attachRuntime(L_, &rt_);
  rt_.main = L_;
  lua_pushcfunction(L_, openSandbox);
  if (lua_pcall(L_, 0, 0, 0) != LUA_OK) {
    init_ = Error{"cannot build the Lua sandbox: " + topMessage(L_)};
    lua_settop(L_, 0);
  }
  installBudgetHook(L_);
}

LuaState::~LuaState() {
  if (L_) lua_close(L_);
}

Status LuaState::call(int nargs, int nresults, long long budget) {
  const int base = lua_gettop(L_) - nargs;  // the function
  if (!init_.ok()) {
    lua_settop(L_, base - 1);
    return init_;
  }
  lua_pushcfunction(L_, messageHandler);
  lua_insert(L_, base);
  const bool outermost = rt_.depth == 0;
  if (outermost) startBudget(L_, budget < 0 ? rt_.options.instruction_budget : budget);
  ++rt_.depth;
  const int status = lua_pcall(L_, nargs, nresults, base);
  --rt_.depth;
  // A script's own pcall may have caught the budget's error: the call fails all the same.
  const std::string stopped = outermost && (rt_.exceeded || rt_.late) ? rt_.stop_message : "";
  if (outermost) stopBudget(L_);
  if (status != LUA_OK || !stopped.empty()) {
    Error e{withWholeChunkNames(rt_, status != LUA_OK ? explainMemoryError(rt_, topMessage(L_)) : stopped)};
    lua_settop(L_, base - 1);
    return e;
  }
  lua_remove(L_, base);
  return {};
}

Status LuaState::loadChunk(const char* text, size_t size, const std::string& chunkname) {
  if (!init_.ok()) return init_;
  rememberChunkName(rt_, chunkname);
  // lua_load is protected inside Lua: it returns an error instead of raising.
  if (luaL_loadbufferx(L_, text, size, ("@" + chunkname).c_str(), "t") != LUA_OK) {
    std::string message = withWholeChunkNames(rt_, topMessage(L_));
    lua_pop(L_, 1);
    if (message.rfind("attempt to load", 0) == 0) message = chunkname + ": " + message;  // binary chunk
    return Error{message};
  }
  return {};
}

Status LuaState::run(const char* text, size_t size, const std::string& chunkname, int nresults, long long budget) {
  if (Status s = loadChunk(text, size, chunkname); !s.ok()) return s;
  return call(0, nresults, budget);
}

Status LuaState::loadFile(const std::string& path) {
  if (!init_.ok()) return init_;
  std::error_code ec;
  if (fs::is_directory(path, ec)) return fail(path, "cannot open file: is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path, "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string dir = fs::path(path).parent_path().string();
  bool known = false;
  for (const auto& d : rt_.script_dirs) known = known || d == dir;
  if (!known) rt_.script_dirs.push_back(dir);
  return loadChunk(text.data(), text.size(), path);
}

Status LuaState::runFile(const std::string& path, int nresults, long long budget) {
  if (Status s = loadFile(path); !s.ok()) return s;
  return call(0, nresults, budget);
}

Status LuaState::runString(const std::string& code, const std::string& chunkname, int nresults, long long budget) {
  return run(code.data(), code.size(), chunkname, nresults, budget);
}

Status LuaState::setFunction(const char* name, lua_CFunction f, void* context) {
  if (!init_.ok()) return init_;
  lua_pushcfunction(L_, setGlobalFunction);
  lua_pushlightuserdata(L_, const_cast<char*>(name));
  lua_pushlightuserdata(L_, &f);
  lua_pushlightuserdata(L_, context);
  if (lua_pcall(L_, 3, 0, 0) != LUA_OK) {
    Error e{std::string("cannot set global '") + name + "': " + topMessage(L_)};
    lua_pop(L_, 1);
    return e;
  }
  return {};
}

}  // namespace feedsim::lua
