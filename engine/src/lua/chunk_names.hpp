// Whole chunk names in messages (private to src/lua). Lua cuts a file's name to LUA_IDSIZE - 1
// characters wherever it writes one (its own "file:line:" prefixes, luaL_where, tracebacks,
// syntax errors: "...ders/deep/x.lua:3: ..."); lua_Debug::source keeps it whole. The sandbox
// remembers every file it loads and gives the whole name back in the messages it returns.
#pragma once

#include <string>

#include "lua/runtime.hpp"

namespace feedsim::lua {

// Remembers chunk `name` (a path, without the '@') when Lua would cut it.
void rememberChunkName(Runtime& rt, const std::string& name);
// `text` with every cut name of a remembered chunk ("...tail" followed by ':' at the start, after
// a space, tab, newline, '<', '(' or a quote) replaced by the whole name.
std::string withWholeChunkNames(const Runtime& rt, std::string text);

}  // namespace feedsim::lua
