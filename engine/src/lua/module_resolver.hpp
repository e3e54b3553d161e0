// Where `require` finds a module (private to src/lua; plain C++, no Lua). Names map dots to
// folders ("feeding.states" -> feeding/states.lua); a name with a '/' is a relative path. In the
// sandbox only relative names without ".." resolve, and only to files inside the allowed roots.
#pragma once

#include <cstddef>
#include <string>

#include "feedsim/error.hpp"
#include "lua/runtime.hpp"

namespace feedsim::lua {

// The file of module `name`: first match in the run files' folders (newest first), then
// require_roots (with allow_io also the working folder or an absolute path). Errors name the module:
// "module '../x' is refused: '..' is not allowed in module names".
Result<std::string> resolveModule(const Runtime& rt, const std::string& name);
// The same for plain C callers: writes the path (true) or the message (false) into out, truncated.
bool resolveModule(const Runtime& rt, const char* name, char* out, std::size_t size) noexcept;

}  // namespace feedsim::lua
