// The Lua sandbox: forbidden libraries and functions are refused with clear messages, unknown
// globals are errors, require stays inside the allowed folders, runaway scripts hit the
// instruction budget, math.random is seeded, allow_io lifts the file restrictions, and every
// error reads "file:line: message" with a traceback and leaves the stack as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "lua/guarded.hpp"
#include "lua/lua_state.hpp"
#include "test_util.hpp"

namespace feedsim::lua {
namespace {

namespace fs = std::filesystem;

struct Sandbox : ::testing::Test {
  std::string dir = test::tempDir();
  std::string root = dir + "/root";  // stands in for the project's scripts/ folder
  SandboxOptions options() const {
    SandboxOptions o;
    o.require_roots = {root};
    return o;
  }
  // Writes dir/name and runs it in `lua`, expecting one result.
  Status run(LuaState& lua, const std::string& text, const std::string& name = "x.lua") {
    return lua.runFile(test::writeFile(dir + "/" + name, text), 1);
  }
  // Runs `text` in a fresh sandbox; expects a failure containing `message`, with a clean stack.
  void expectError(const std::string& text, const std::string& message, SandboxOptions o) {
    LuaState lua(o);
    const Status s = run(lua, text);
    ASSERT_FALSE(feedsim::test::ok(s)) << "accepted: " << text;
    EXPECT_NE(s.error().message.find(message), std::string::npos) << s.error().message;
    EXPECT_EQ(lua_gettop(lua.L()), 0) << text;
  }
  void expectError(const std::string& text, const std::string& message) { expectError(text, message, options()); }
  // Runs `text` (which returns true on success) in a fresh sandbox.
  void expectTrue(const std::string& text, SandboxOptions o) {
    LuaState lua(o);
    const Status s = run(lua, text);
    ASSERT_TRUE(feedsim::test::ok(s));
    EXPECT_TRUE(lua_toboolean(lua.L(), -1)) << text;
  }
  void expectTrue(const std::string& text) { expectTrue(text, options()); }
  std::string at(const std::string& where) const { return dir + "/" + where; }
};

TEST_F(Sandbox, ForbiddenLibrariesAndFunctionsAreRefused) {
  expectError("return io.open('/etc/passwd')",
              at("x.lua:1: attempt to index a nil value (global 'io'); 'io' is not available in the sandbox"));
  expectError("return os.execute('true')", at("x.lua:1: 'os.execute' is not available in the sandbox"));
  expectError("return os.remove('x')", at("x.lua:1: 'os.remove' is not available in the sandbox"));
  expectError("return os.getenv('HOME')", at("x.lua:1: 'os.getenv' is not available in the sandbox"));
  expectError("return os.exit()", "'os.exit' is not available in the sandbox (only os.clock and os.time");
  expectError("return dofile('x.lua')", at("x.lua:1: attempt to call a nil value (global 'dofile'); 'dofile' is not"));
  expectError("return loadfile('x.lua')", at("x.lua:1: attempt to call a nil value (global 'loadfile')"));
  expectError("\nreturn debug.getinfo(1)", at("x.lua:2: attempt to index a nil value (global 'debug'); 'debug' is not"));
  expectError("return package.loadlib('x', 'y')", "(global 'package'); 'package' is not available in the sandbox");
  expectError("return string.dump(function() end)", at("x.lua:1: 'string.dump' is not available in the sandbox"));
  expectError("return ('x'):dump()", "'string.dump' is not available in the sandbox");
  expectError("local f, err = load(string.char(27) .. 'Lua', 'bin', 'b')\nerror(err, 0)",
              "attempt to load a binary chunk (mode is 't')");
  expectError("return collectgarbage('stop')", at("x.lua:1: collectgarbage('stop') is not available in the sandbox"));
  expectError("io = {}", at("x.lua:1: 'io' is not available in the sandbox"));
  // A binary file is not run either.
  expectError(std::string("\x1bLua") + std::string(40, '\0'), at("x.lua: attempt to load a binary chunk"));
}

TEST_F(Sandbox, WhatIsAllowedWorks) {
  expectTrue("return type(os.clock()) == 'number' and math.type(os.time()) == 'integer' and os.time() > 1e9");
  expectTrue("local n = 0; for k in pairs(os) do n = n + 1 end; return n == 2");
  expectTrue("return io == nil and debug == nil and package == nil and dofile == nil");  // feature tests work
  expectTrue("return type(collectgarbage('count')) == 'number' and collectgarbage() == 0");
  expectTrue("return string.format('%d', 42) == '42' and table.concat({1, 2}, ',') == '1,2' and utf8.char(65) == 'A'");
  expectTrue("local co = coroutine.wrap(function() coroutine.yield(1) end); return co() == 1");
  // load of text chunks: with an explicit env, or in the sandbox itself.
  expectTrue("return load('return x', '=c', 't', { x = 7 })() == 7 and load('return 1 + 1')() == 2");
  expectError("return load('return nope', '@inner.lua')()", "inner.lua:1: unknown global 'nope'");
  expectError("setmetatable(_G, nil)", "cannot change a protected metatable");
  expectTrue("return os.nothing == nil and string.nothing == nil");  // only withheld names raise
}

TEST_F(Sandbox, RunawayScriptsHitTheBudget) {
  SandboxOptions o = options();
  o.instruction_budget = 100000;
  expectError("local n = 0\nwhile true do\n  n = n + 1\nend", at("x.lua:3: instruction budget of 100000 exceeded (runaway script?)"), o);
  expectError("while true do end", at("x.lua:1: instruction budget of 100000 exceeded (runaway script?)"), o);
  // The script's own pcall cannot swallow it, nor can a coroutine hide the loop.
  expectError("while true do pcall(function() while true do end end) end", "instruction budget of 100000 exceeded", o);
  expectError("while true do coroutine.resume(coroutine.create(function() while true do end end)) end",
              "instruction budget of 100000 exceeded", o);
  expectError("local co = coroutine.wrap(function() while true do end end)\nco()", "instruction budget of 100000 exceeded", o);
}

TEST_F(Sandbox, TheBudgetCountsPerCall) {
  LuaState lua(options());
  const Status load = lua.runString("local function tick(n) local s = 0 for i = 1, n do s = s + i end return s end\n"
                                    "return tick",
                                    "scripts/tick.lua", 1);
  ASSERT_TRUE(feedsim::test::ok(load));
  lua_setfield(lua.L(), LUA_REGISTRYINDEX, "tick");
  auto tick = [&](int n, long long budget) {
    lua_getfield(lua.L(), LUA_REGISTRYINDEX, "tick");
    lua_pushinteger(lua.L(), n);
    Status s = lua.call(1, 1, budget);
    if (s.ok()) lua_pop(lua.L(), 1);
    return s;
  };
  // Each call gets the whole budget: many small ticks pass, one big tick fails, then small ones pass again.
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(feedsim::test::ok(tick(1000, 20000)));
  const Status big = tick(100000, 20000);
  ASSERT_FALSE(feedsim::test::ok(big));
  EXPECT_EQ(big.error().message.rfind("scripts/tick.lua:1: instruction budget of 20000 exceeded (runaway script?)\n", 0), 0u)
      << big.error().message;
  EXPECT_TRUE(feedsim::test::ok(tick(1000, 20000)));
  EXPECT_TRUE(feedsim::test::ok(tick(100000, 0)));  // 0 = unlimited
  EXPECT_EQ(lua_gettop(lua.L()), 0);
}

TEST_F(Sandbox, SyntaxAndRuntimeErrorsCarryFileAndLine) {
  LuaState lua(options());
  Status s = run(lua, "local t = {\n  a = 1,\n  b = = 2 }\nreturn t");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_EQ(s.error().message.rfind(at("x.lua:3: unexpected symbol near '='"), 0), 0u) << s.error().message;
  EXPECT_EQ(lua_gettop(lua.L()), 0);
  s = run(lua, "local function f()\n  error('boom')\nend\nf()\nreturn 1");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_EQ(s.error().message.rfind(at("x.lua:2: boom\nstack traceback:\n"), 0), 0u) << s.error().message;
  EXPECT_NE(s.error().message.find(at("x.lua:4:")), std::string::npos) << s.error().message;  // the caller, in the traceback
  EXPECT_EQ(lua_gettop(lua.L()), 0);
  s = lua.runString("local x = nil\nreturn x.y", "scripts/y.lua", 1);
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_EQ(s.error().message.rfind("scripts/y.lua:2: attempt to index a nil value (local 'x')\nstack traceback:", 0), 0u)
      << s.error().message;
  expectError("error({})", "(error object is a table value)");
  EXPECT_EQ(lua.runFile(at("missing.lua"), 1).error().message, at("missing.lua") + ": cannot open file");
}

TEST_F(Sandbox, UnknownGlobalsAreErrors) {
  expectError("local a = 1\nlocal b = 2\nreturn foo", at("x.lua:3: unknown global 'foo'"));
  expectError("local a = 1\nbar = 2", at("x.lua:2: unknown global 'bar'"));
  expectError("_G.baz = 1", at("x.lua:1: unknown global 'baz'"));
  expectTrue("local count = 0\nlocal function inc() count = count + 1 end\ninc() inc()\nreturn count == 2");
  expectTrue("print = print; return true");  // existing globals can be reassigned
}

TEST_F(Sandbox, RequireLoadsFromTheScriptsFolderAndTheRoots) {
  test::writeFile(at("util.lua"), "local M = { n = 0 }\nfunction M.twice(x) return 2 * x end\nreturn M");
  test::writeFile(root + "/feeding/states.lua", "local util = require 'util'\nreturn { name = ..., scoop = util.twice(21) }");
  test::writeFile(root + "/feeding/plain.lua", "local x = 1");  // no value: require gives true
  expectTrue("local s = require 'feeding.states'\nreturn s.name == 'feeding.states' and s.scoop == 42");
  expectTrue("local a = require 'util'\na.n = 5\nreturn require('util').n == 5");  // cached
  expectTrue("return require 'feeding/states' .scoop == 42 and require 'feeding.plain' == true");
}

TEST_F(Sandbox, RequireRefusesModulesOutsideTheRoots) {
  test::writeFile(dir + "/outside/secret.lua", "return 'secret'");
  const std::string elsewhere = test::writeFile(test::tempDir() + "/secret.lua", "return 'secret'");
  fs::create_directories(root);
  fs::create_symlink(elsewhere, root + "/link.lua");
  expectError("return require '../outside/secret'",
              at("x.lua:1: module '../outside/secret' is refused: '..' is not allowed in module names"));
  expectError("return require '" + dir + "/outside/secret'",
              "module '" + dir + "/outside/secret' is refused: absolute paths are not allowed in the sandbox");
  expectError("return require '..outside'", "module '..outside' is refused");
  expectError("return require 'a..b'", "module 'a..b' is refused");
  expectError("\nreturn require 'nothere'", at("x.lua:2: module 'nothere' not found (tried "));
  expectError("return require 'link'", "module 'link' is refused: " + root + "/link.lua resolves outside the allowed folders");
}

TEST_F(Sandbox, ErrorsInModulesCarryTheirOwnFileAndLine) {
  test::writeFile(root + "/bad.lua", "local x = 1\nerror('bad module')");
  test::writeFile(root + "/broken.lua", "local x = = 1");
  test::writeFile(root + "/loop_a.lua", "return require 'loop_b'");
  test::writeFile(root + "/loop_b.lua", "return require 'loop_a'");
  test::writeFile(root + "/unknown.lua", "\n\nreturn nope");
  expectError("local m = require 'bad'", root + "/bad.lua:2: bad module\nstack traceback:");
  expectError("local m = require 'broken'", root + "/broken.lua:1: unexpected symbol near '='");
  expectError("local m = require 'unknown'", root + "/unknown.lua:3: unknown global 'nope'");
  expectError("local m = require 'loop_a'", "module 'loop_a' is required while it loads (a require loop)");
  // A failed module is not cached: it fails again the same way.
  LuaState lua(options());
  const Status caught = run(lua, "return pcall(require, 'bad')");
  ASSERT_TRUE(feedsim::test::ok(caught));
  EXPECT_FALSE(lua_toboolean(lua.L(), -1));
  lua_pop(lua.L(), 1);
  const Status again = run(lua, "return require 'bad'");
  ASSERT_FALSE(feedsim::test::ok(again));
  EXPECT_EQ(again.error().message.rfind(root + "/bad.lua:2: bad module\n", 0), 0u) << again.error().message;
  // The traceback appears once.
  EXPECT_EQ(again.error().message.find("stack traceback:"), again.error().message.rfind("stack traceback:")) << again.error().message;
}

TEST_F(Sandbox, MathRandomIsSeeded) {
  auto sequence = [&](std::uint64_t seed) {
    SandboxOptions o = options();
    o.seed = seed;
    LuaState lua(o);
    const Status s = run(lua, "local t = {}\nfor i = 1, 8 do t[i] = math.random(1, 1000000) end\nreturn table.concat(t, ' ')");
    EXPECT_TRUE(feedsim::test::ok(s));
    return std::string(lua_tostring(lua.L(), -1));
  };
  EXPECT_EQ(sequence(7), sequence(7));
  EXPECT_NE(sequence(7), sequence(8));
  expectError("math.randomseed()", at("x.lua:1: math.randomseed needs a seed in the sandbox"));
  expectTrue("math.randomseed(3); local a = math.random(); math.randomseed(3); return a == math.random()");
}

TEST_F(Sandbox, AllowIoLiftsTheFileRestrictions) {
  SandboxOptions o = options();
  o.allow_io = true;
  test::writeFile(at("data.txt"), "hello");
  test::writeFile(dir + "/elsewhere/mod.lua", "return 'far'");
  test::writeFile(at("done.lua"), "return 'done'");
  expectTrue("local f = assert(io.open('" + at("data.txt") + "'))\nlocal s = f:read('a')\nf:close()\nreturn s == 'hello'", o);
  expectTrue("return type(os.getenv('PATH')) == 'string' and type(os.date()) == 'string'", o);
  expectTrue("return dofile('" + at("done.lua") + "') == 'done' and loadfile('" + at("done.lua") + "')() == 'done'", o);
  expectTrue("return require('" + dir + "/elsewhere/mod') == 'far' and require('../" + fs::path(dir).filename().string() +
                 "/elsewhere/mod') == 'far'",
             o);
  // Still no debug, and unknown globals stay errors.
  expectError("return debug.traceback()", "(global 'debug'); 'debug' is not available in the sandbox", o);
  expectError("return nope", at("x.lua:1: unknown global 'nope'"), o);
}

int plainCError(lua_State* L) { return luaL_error(L, "plain C error %d", 42); }
Result<int> bindingError(lua_State*) { return Error{"the arm is not homed"}; }
Result<int> bindingThrows(lua_State*) { throw std::runtime_error("a C++ exception"); }
Result<int> bindingAdds(lua_State* L) {
  if (!lua_isnumber(L, 1) || !lua_isnumber(L, 2)) return Error{"add(a, b) needs two numbers"};
  const int* offset = static_cast<const int*>(lua_touserdata(L, lua_upvalueindex(1)));
  lua_pushnumber(L, lua_tonumber(L, 1) + lua_tonumber(L, 2) + *offset);
  return 1;
}

TEST_F(Sandbox, ErrorsFromRegisteredFunctionsReachTheCaller) {
  LuaState lua(options());
  int offset = 100;
  ASSERT_TRUE(feedsim::test::ok(lua.setFunction("plain", plainCError)));
  ASSERT_TRUE(feedsim::test::ok(lua.setFunction("refuse", guarded<&bindingError>)));
  ASSERT_TRUE(feedsim::test::ok(lua.setFunction("throws", guarded<&bindingThrows>)));
  ASSERT_TRUE(feedsim::test::ok(lua.setFunction("add", guarded<&bindingAdds>, &offset)));
  Status s = run(lua, "local a = 1\nreturn plain()");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_EQ(s.error().message.rfind(at("x.lua:2: plain C error 42\nstack traceback:"), 0), 0u) << s.error().message;
  s = run(lua, "return refuse()");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_EQ(s.error().message.rfind(at("x.lua:1: the arm is not homed\n"), 0), 0u) << s.error().message;
  s = run(lua, "\nreturn throws()");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_EQ(s.error().message.rfind(at("x.lua:2: a C++ exception\n"), 0), 0u) << s.error().message;
  s = run(lua, "return add(1, 'x')");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_EQ(s.error().message.rfind(at("x.lua:1: add(a, b) needs two numbers\n"), 0), 0u) << s.error().message;
  EXPECT_EQ(lua_gettop(lua.L()), 0);
  // Scripts can catch them, and a successful binding returns its values.
  s = run(lua, "local ok, err = pcall(refuse)\nreturn not ok and err:find('not homed') and add(1, 2) == 103");
  ASSERT_TRUE(feedsim::test::ok(s));
  EXPECT_TRUE(lua_toboolean(lua.L(), -1));
  lua_pop(lua.L(), 1);
  EXPECT_EQ(lua_gettop(lua.L()), 0);
}

TEST_F(Sandbox, TheStackIsLeftAsItWas) {
  LuaState lua(options());
  lua_pushinteger(lua.L(), 1);  // something of the caller's
  for (const char* text : {"error('x')", "return nope", "while true do end", "local = 1", "return require '../x'"}) {
    Status s = lua.runString(text, "s.lua", 1, 10000);
    EXPECT_FALSE(feedsim::test::ok(s)) << text;
    EXPECT_EQ(lua_gettop(lua.L()), 1) << text;
  }
  ASSERT_TRUE(feedsim::test::ok(lua.runString("return 1, 2, 3", "s.lua", LUA_MULTRET)));
  EXPECT_EQ(lua_gettop(lua.L()), 4);
}

TEST_F(Sandbox, DefaultsSuitScenes) {
  const SandboxOptions o;
  ASSERT_EQ(o.require_roots.size(), 1u);
  EXPECT_EQ(o.require_roots[0], std::string(FEEDSIM_SOURCE_DIR) + "/scripts");
  EXPECT_FALSE(o.allow_io);
  // The scene's own folder is a require root.
  test::writeFile(at("scene_part.lua"), "return { name = 'part' }");
  LuaState lua;
  const Status s = run(lua, "return require('scene_part')");
  ASSERT_TRUE(feedsim::test::ok(s));
  lua_getfield(lua.L(), -1, "name");
  EXPECT_STREQ(lua_tostring(lua.L(), -1), "part");
}

// Hangs the instruction hook cannot see (issue 18): one C call, finalizers, message handlers.
TEST_F(Sandbox, PatternsThatCouldBacktrackForHoursAreRefusedBeforeTheyRun) {
  const std::string subject = "local s = ('a'):rep(20000)\n";
  expectError(subject + "return s:match('.-.-.-.-.-b')",
              at("x.lua:2: string.match: the pattern '.-.-.-.-.-b' on a subject of 20000 bytes could take more than 10000000000 steps"));
  expectError(subject + "return s:find('a*a*a*b')", at("x.lua:2: string.find: the pattern"));
  expectError(subject + "return s:gsub('a-a-a-b', '')", at("x.lua:2: string.gsub: the pattern"));
  expectError(subject + "for x in s:gmatch('a-a-a-b') do end return true", at("x.lua:2: string.gmatch: the pattern"));
  // a pattern ending in '%' is Lua's error, not a hang of the check (found by fuzz_lua)
  expectError("return ('ab'):gmatch('(b)%')()", at("x.lua:1: malformed pattern (ends with '%')"));
  // plain finds, patterns without repetitions and short subjects are untouched
  expectTrue(subject + "return s:find('.-.-.-b', 1, true) == nil and s:find('aa') == 1 and s:match('^(a)a') == 'a'"
                       " and ('key = value'):match('^%s*(%w+)%s*=%s*(.-)%s*$') == 'key'"
                       " and select(2, s:gsub('a', 'b')) == 20000");
}

TEST_F(Sandbox, StringRepIsBoundedByTheMemoryLimitAndFastWhenEmpty) {
  expectTrue("return ('').rep('', 1e18) == '' and ('ab'):rep(3, ',') == 'ab,ab,ab'");
  expectError("return ('x'):rep(2^32)",
              at("x.lua:1: string.rep: a result of 4294967296 bytes is over the Lua memory limit of 268435456 bytes"));
}

TEST_F(Sandbox, FinalizersAreRefused) {
  expectError("\nsetmetatable({}, { __gc = function() while true do end end })",
              at("x.lua:2: setmetatable: __gc finalizers are not available in the sandbox"));
  expectTrue("local mt = { __index = function() return 1 end }\nreturn setmetatable({}, mt).x == 1");
}

TEST_F(Sandbox, ALoopingMessageHandlerEndsWithTheBudget) {
  SandboxOptions o = options();
  o.instruction_budget = 100000;
  expectError("return xpcall(error, function() while true do end end)", "instruction budget of 100000 exceeded", o);
  expectError("return xpcall(function() while true do end end, function() while true do end end)",
              "instruction budget of 100000 exceeded", o);
  // a handler still sees ordinary errors, and xpcall's function may yield
  expectTrue("local ok, e = xpcall(error, function(m) return 'handled: ' .. m end, 'oops')\n"
             "local co = coroutine.wrap(function() return xpcall(function() coroutine.yield(1) return 2 end, print) end)\n"
             "return not ok and e == 'handled: oops' and co() == 1 and select(2, co()) == 2", o);
}

TEST_F(Sandbox, TheWallClockLimitStopsSlowCalls) {
  SandboxOptions o = options();
  o.instruction_budget = 0;
  o.call_seconds = 0.2;
  expectError("local s = ('x'):rep(1 << 20)\nwhile true do local t = s:upper() end",
              at("x.lua:2: wall-clock limit of 0.2 s per call exceeded (a slow script?)"), o);
}

TEST_F(Sandbox, TheMemoryLimitStopsAScriptWithItsPlace) {
  SandboxOptions o = options();
  o.memory_limit = std::size_t{16} << 20;
  LuaState lua(o);
  const Status s = run(lua, "local t = {}\nfor i = 1, 1e8 do t[i] = ('x'):rep(64) .. i end");
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_NE(s.error().message.find("Lua memory limit of 16 MB exceeded (not enough memory)"), std::string::npos) << s.error().message;
  // a coroutine's error has the traceback that gives the place
  LuaState lua2(o);
  const Status c = run(lua2, "local co = coroutine.create(function()\n  local t = {}\n  for i = 1, 1e8 do t[i] = {} end\nend)\n"
                             "local ok, e = coroutine.resume(co)\nreturn ok or e");
  ASSERT_TRUE(feedsim::test::ok(c));
  EXPECT_STREQ(lua_tostring(lua2.L(), -1), "not enough memory");  // what the script sees is Lua's own
  EXPECT_LT(lua_gc(lua2.L(), LUA_GCCOUNT), 17 * 1024);
}

// Lua cuts file names to LUA_IDSIZE (60) characters in its messages ("...der/deep/x.lua:2:");
// the sandbox gives them back whole: runtime, C function and syntax errors, tracebacks, modules,
// the instruction budget.
TEST_F(Sandbox, ErrorsInADeepFolderNameTheWholePath) {
  const std::string deep = "a-folder-with-a-rather-long-name/another-long-folder-name/deep";
  SandboxOptions o = options();
  auto error = [&](const std::string& text, const SandboxOptions& with) {
    LuaState lua(with);
    const Status st = run(lua, text, deep + "/x.lua");
    EXPECT_EQ(lua_gettop(lua.L()), 0);
    return !st.ok() ? st.error().message : std::string("(accepted)");
  };
  const std::string path = at(deep + "/x.lua");
  ASSERT_GT(path.size(), 60u);
  std::string m = error("local t = nil\nreturn t.x", o);
  EXPECT_EQ(m.rfind(path + ":2: attempt to index a nil value (local 't')", 0), 0u) << m;
  EXPECT_NE(m.find("\t" + path + ":2: in main chunk"), std::string::npos) << m;
  EXPECT_EQ(m.find("..." + path.substr(path.size() - 56)), std::string::npos) << m;  // Lua's cut name
  m = error("return string.rep()", o);
  EXPECT_EQ(m.rfind(path + ":1: bad argument #1 to 'rep'", 0), 0u) << m;
  m = error("\nreturn (", o);
  EXPECT_EQ(m.rfind(path + ":2: unexpected symbol near <eof>", 0), 0u) << m;
  m = error("(function()\n  error('boom')\nend)()", o);
  EXPECT_EQ(m.rfind(path + ":2: boom", 0), 0u) << m;
  EXPECT_NE(m.find("in function <" + path + ":1>"), std::string::npos) << m;
  // a module in a deep folder of the roots
  test::writeFile(root + "/" + deep + "/m.lua", "local x = nil\nreturn x.y");
  std::string module = deep + "/m";
  std::replace(module.begin(), module.end(), '/', '.');
  m = error("return require('" + module + "')", o);
  EXPECT_EQ(m.rfind(root + "/" + deep + "/m.lua:2: attempt to index a nil value", 0), 0u) << m;
  SandboxOptions tight = o;
  tight.instruction_budget = 100000;
  m = error("while true do end", tight);
  EXPECT_EQ(m.rfind(path + ":1: instruction budget of 100000 exceeded", 0), 0u) << m;
}

// Lua raises its out-of-memory error without calling the message handler, so the main thread's has
// no traceback: the place is taken where the allocator refused.
TEST_F(Sandbox, OutOfMemoryInTheMainThreadNamesTheLine) {
  SandboxOptions o = options();
  o.memory_limit = std::size_t{16} << 20;
  expectError("local s = 'x'\nfor i = 1, 40 do\n  s = s .. s\nend", at("x.lua:3: Lua memory limit of 16 MB exceeded (not enough memory)"), o);
  expectError("local t = {}\nfor i = 1, 1e8 do\n  t[i] = i\nend", at("x.lua:3: Lua memory limit of 16 MB exceeded"), o);
}

TEST_F(Sandbox, ErrorObjectsThatAreNotStringsCarryThePlace) {
  expectError("local x = 1\nerror({ code = 1 })", at("x.lua:2: (error object is a table value)"));
  expectError("local x = 1\nerror(setmetatable({}, { __tostring = function() error('broken') end }))",
              at("x.lua:2: (error object is a table value)"));
  expectError("error(setmetatable({}, { __tostring = function() return 'my error' end }))", "my error");
}


}  // namespace
}  // namespace feedsim::lua
