#include "fuzz_targets.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "feedsim/keys.hpp"
#include "feedsim/scene.hpp"
#include "feedsim/urdf.hpp"
#include "lua/lua_state.hpp"

namespace fs = std::filesystem;

namespace feedsim::fuzz {
namespace {

// One scratch folder per process, removed at exit (held by a pointer that is never freed, so
// that it outlives the exit handler that removes the folder).
const std::string& scratch() {
  static const std::string* dir = [] {
    std::string pattern = (fs::temp_directory_path() / "feedsim-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) std::abort();
    auto* d = new std::string(pattern);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(scratch(), ec);
    });
    return d;
  }();
  return *dir;
}

std::string put(const std::string& name, const std::string& bytes) {
  const std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

}  // namespace

void urdf(const std::uint8_t* data, std::size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = all.find('\0');
  const std::string mesh = nul == std::string::npos ? "" : all.substr(nul + 1);
  for (const char* name : {"m.obj", "m.ply", "m.stl", "m.dae"}) put(name, mesh);
  UrdfOptions opt;
  opt.packages.use_ros_package_path = false;
  (void)loadUrdfFile(put("r.urdf", all.substr(0, nul)), opt);
}

void scene(const std::uint8_t* data, std::size_t size) {
  (void)loadSceneFile(put("scene.lua", std::string(reinterpret_cast<const char*>(data), size)));
}

void keys(const std::uint8_t* data, std::size_t size) {
  const auto log = parseKeys(std::string(reinterpret_cast<const char*>(data), size), "f.keys");
  if (!log) return;
  const auto back = parseKeys(formatKeys(log.value()), "back.keys");
  if (!back || !(back.value() == log.value())) std::abort();  // formatKeys must round-trip what parseKeys accepts
}

void lua(const std::uint8_t* data, std::size_t size) {
  lua::SandboxOptions o;
  o.instruction_budget = 1'000'000;
  o.call_seconds = 2.0;
  o.memory_limit = std::size_t{64} << 20;
  o.require_roots = {};
  lua::LuaState state(o);
  (void)state.runString(std::string(reinterpret_cast<const char*>(data), size), "fuzz.lua", 0);
}

Target target(const std::string& name) {
  if (name == "urdf") return urdf;
  if (name == "scene") return scene;
  if (name == "keys") return keys;
  if (name == "lua") return lua;
  return nullptr;
}

}  // namespace feedsim::fuzz
