#include "lua/chunk_names.hpp"

#include <algorithm>
#include <cstring>

namespace feedsim::lua {
namespace {

// What Lua's luaO_chunkid writes for "@name": the name when it fits in LUA_IDSIZE bytes with the
// '@' and the NUL, else "..." and its last LUA_IDSIZE - 4 characters.
constexpr std::size_t kIdSize = LUA_IDSIZE;
constexpr std::size_t kTail = kIdSize - 4;

bool cut(const std::string& name) { return name.size() + 1 > kIdSize; }

}  // namespace

void rememberChunkName(Runtime& rt, const std::string& name) {
  if (!cut(name)) return;
  const std::string shown = "..." + name.substr(name.size() - kTail);
  for (const auto& [s, whole] : rt.cut_chunk_names)
    if (whole == name) return;
  rt.cut_chunk_names.emplace_back(shown, name);
}

std::string withWholeChunkNames(const Runtime& rt, std::string text) {
  for (const auto& [shown, whole] : rt.cut_chunk_names) {
    for (std::size_t at = text.find(shown); at != std::string::npos; at = text.find(shown, at)) {
      const std::size_t end = at + shown.size();
      const bool starts = at == 0 || std::strchr(" \t\n<('\"", text[at - 1]) != nullptr;
      if (starts && end < text.size() && text[end] == ':') {
        text.replace(at, shown.size(), whole);
        at += whole.size();
      } else {
        at = end;
      }
    }
  }
  return text;
}

}  // namespace feedsim::lua
