#include "lua/module_resolver.hpp"

#include <cstdio>
#include <filesystem>
#include <vector>

namespace fs = std::filesystem;

namespace feedsim::lua {
namespace {

Error refused(const std::string& name, const std::string& why) { return Error{"module '" + name + "' is refused: " + why}; }

// "a.b" -> "a/b.lua"; "a/b" or "a/b.lua" -> itself with ".lua".
fs::path relativeFile(const std::string& name) {
  std::string p = name;
  if (p.find('/') == std::string::npos)
    for (char& c : p)
      if (c == '.') c = '/';
  fs::path file(p);
  if (file.extension() != ".lua") file += ".lua";
  return file;
}

// Folder as a usable path: "" (a file in the working folder) is ".".
fs::path folder(const std::string& dir) { return dir.empty() ? fs::path(".") : fs::path(dir); }

bool inside(const fs::path& file, const fs::path& root) {
  std::error_code ec;
  const fs::path f = fs::canonical(file, ec);
  if (ec) return false;
  const fs::path r = fs::weakly_canonical(root, ec);
  if (ec) return false;
  const fs::path rel = f.lexically_relative(r);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

Result<std::string> resolveModule(const Runtime& rt, const std::string& name) {
  const bool trusted = rt.options.allow_io;
  if (name.empty()) return refused(name, "the name is empty");
  const fs::path rel = relativeFile(name);
  if (!trusted) {
    if (name.find("..") != std::string::npos) return refused(name, "'..' is not allowed in module names");
    if (name.front() == '/') return refused(name, "absolute paths are not allowed in the sandbox");
    bool empty_part = name.front() == '.' || name.back() == '.' || name.back() == '/' ||
                      name.find("//") != std::string::npos;
    for (const auto& part : rel) empty_part = empty_part || part.empty() || part == ".";
    if (empty_part) return refused(name, "empty or '.' parts are not allowed in module names");
  }
  std::vector<fs::path> roots;
  for (auto it = rt.script_dirs.rbegin(); it != rt.script_dirs.rend(); ++it) roots.push_back(folder(*it));
  for (const auto& r : rt.options.require_roots) roots.push_back(folder(r));
  std::vector<fs::path> candidates;
  if (rel.is_absolute()) {
    candidates.push_back(rel);
  } else {
    for (const auto& r : roots) candidates.push_back((r / rel).lexically_normal());
    if (trusted) candidates.push_back(rel.lexically_normal());
  }
  std::string tried;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (!fs::is_regular_file(c, ec)) {
      tried += (tried.empty() ? "" : ", ") + c.string();
      continue;
    }
    if (!trusted) {
      bool ok = false;
      for (const auto& r : roots) ok = ok || inside(c, r);
      if (!ok) return refused(name, c.string() + " resolves outside the allowed folders");
    }
    return c.string();
  }
  return Error{"module '" + name + "' not found (tried " + tried + ")"};
}

bool resolveModule(const Runtime& rt, const char* name, char* out, std::size_t size) noexcept {
  try {
    Result<std::string> r = resolveModule(rt, std::string(name));
    if (r && r->size() >= size) r = Error{"module '" + std::string(name) + "': its path is too long"};
    std::snprintf(out, size, "%s", r ? r->c_str() : r.error().message.c_str());
    return r.ok();
  } catch (...) {
    std::snprintf(out, size, "module '%s': out of memory while resolving it", name);
    return false;
  }
}

}  // namespace feedsim::lua
