// Scene files (Lua) -> SceneDef.
#include <cmath>
#include <filesystem>
#include <tuple>

#include "feedsim/data_dir.hpp"
#include "feedsim/number_text.hpp"
#include "feedsim/rpy.hpp"
#include "feedsim/scene.hpp"
#include "feedsim/scene_fields.hpp"
#include "io/confined_path.hpp"
#include "lua/lua_state.hpp"
#include "scene/overloaded.hpp"
#include "scene/scene_setting_lua.hpp"
#include "lua/table_reader.hpp"

namespace fs = std::filesystem;

namespace feedsim {

using lua::TableReader;

Eigen::Isometry3d PoseDef::transform() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = xyz;
  T.linear() = rotationFromRpy(rpy);
  return T;
}

std::string SceneDef::resolve(const std::string& path) const { return resolvePath(dir, path); }

std::string resolvePath(const std::string& dir, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  const fs::path local = fs::path(dir) / path;
  std::error_code ec;
  if (fs::exists(local, ec)) return local.lexically_normal().string();
  return (fs::path(dataDir()) / path).lexically_normal().string();
}

Status checkConfinedPath(const std::string& path, const std::string& what, const std::string& resolved,
                         const std::vector<std::string>& folders) {
  const fs::path p(path);
  bool up = false;
  for (const auto& part : p) up = up || part == "..";
  if (p.is_absolute() || up || path.empty())
    return Error{what + " '" + path + "': must be a relative path without '..' (absolute paths and '..' need --allow-io)"};
  // symbolic links on the way may still lead out: the resolved file must be below one of the folders
  if (auto real = io::outsideFolders(resolved, folders))
    return Error{what + " '" + path + "': leads outside its folder (through a symbolic link) to " + *real + " (needs --allow-io)"};
  return {};
}

std::string defaultScenePath() { return dataPath("assets/scenes/default.lua"); }

namespace {

Status readPose(TableReader& t, const char* key, PoseDef& pose) {
  return t.table(key, [&](TableReader& p) -> Status {
    if (Status s = p.vec3("xyz", pose.xyz); !s.ok()) return s;
    return p.vec3("rpy", pose.rpy);
  });
}

// One field of sceneFields() from table `t` under `key` (its last name part), then its range.
Status readField(TableReader& t, const char* key, const SceneField& f, SceneDef& s) {
  const Status read = std::visit(Overloaded{[&](double* v) { return t.number(key, *v); }, [&](int* v) { return t.integer(key, *v); },
                                            [&](bool* v) { return t.boolean(key, *v); },
                                            [&](std::string* v) { return t.string(key, *v); },
                                            [&](Eigen::Vector3d* v) { return t.vec3(key, *v); },
                                            [&](PoseDef* v) { return readPose(t, key, *v); },
                                            [&](std::vector<double>* v) { return t.numbers(key, *v); },
                                            [&](std::vector<std::string>* v) { return t.strings(key, *v); },
                                            [&](StringMap* v) { return t.stringMap(key, *v); }},
                                 f.at(s));
  if (!read.ok()) return read;
  if (Status bad = checkSceneField(f, s); !bad.ok()) return t.invalid(key, bad.error().message.substr(std::string(f.name).size() + 1));
  return {};
}

// Every field of sceneFields(), those of one table ("user.*") read inside it; unknown fields fail.
Status readScene(TableReader& t, SceneDef& s) {
  const std::vector<SceneField>& fields = sceneFields();
  for (std::size_t i = 0; i < fields.size();) {
    const std::string_view name = fields[i].name;
    const std::size_t dot = name.find('.');
    if (dot == std::string_view::npos) {
      if (Status e = readField(t, fields[i].name, fields[i], s); !e.ok()) return e;
      ++i;
      continue;
    }
    const std::string table(name.substr(0, dot + 1));
    std::size_t end = i;
    while (end < fields.size() && std::string_view(fields[end].name).substr(0, table.size()) == table) ++end;
    if (Status e = t.table(table.substr(0, dot).c_str(), [&](TableReader& a) -> Status {
          for (std::size_t k = i; k < end; ++k)
            if (Status e2 = readField(a, fields[k].name + table.size(), fields[k], s); !e2.ok()) return e2;
          return {};
        });
        !e.ok())
      return e;
    i = end;
  }
  // what a range cannot say: the physics step divides the control tick
  const double steps = kControlTick / s.physics.step_s;
  if (std::abs(steps - std::round(steps)) > 1e-9 * steps)
    return fail(s.source, "physics.step_s must divide the 0.01 s control tick into whole steps (got " + shortestNumber(s.physics.step_s) +
                              " s: " + shortestNumber(steps) + " steps a tick)");
  return t.finish();
}

// The scene's own user.profile (before any setting) stays below the scene's folder (raw reads:
// no metamethod runs outside a protected call).
Status checkOwnProfile(lua_State* L, const std::string& path) {
  if (lua_type(L, -1) != LUA_TTABLE) return {};
  std::string profile;
  lua_pushliteral(L, "user");
  if (lua_rawget(L, -2) == LUA_TTABLE) {
    lua_pushliteral(L, "profile");
    if (lua_rawget(L, -2) == LUA_TSTRING) profile = lua_tostring(L, -1);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  if (profile.empty()) return {};
  const std::string dir = fs::path(path).parent_path().string();
  if (Status s = checkConfinedPath(profile, "user.profile", (fs::path(dir) / profile).string(), {dir.empty() ? "." : dir}); !s.ok())
    return fail(path, s.error().message);
  return {};
}

}  // namespace

bool isScenePathField(const std::string& field) {
  return field == "arm.urdf" || field == "plate.mesh" || field == "head.mesh" || field.rfind("arm.package_paths", 0) == 0;
}

Status checkConfinedSetting(const std::string& field, const SceneSetting::Value& value, const std::string& what,
                            const std::string& folder) {
  const auto* path = std::get_if<std::string>(&value);
  if (!path || path->empty()) return {};
  if (isScenePathField(field)) return checkConfinedPath(*path, what);
  if (field != "user.profile") return {};
  const std::string dir = folder.empty() ? "." : folder;
  return checkConfinedPath(*path, what, (fs::path(dir) / *path).string(), {dir});
}

namespace {

// The files the scene names, confined to def.confine_to unless a trusted setting named them.
Status checkScenePaths(const SceneDef& def, const std::vector<std::string>& trusted) {
  auto isTrusted = [&](const std::string& field) {
    for (const std::string& t : trusted)
      if (t == field || (field == "arm.package_paths" && t.rfind(field, 0) == 0)) return true;
    return false;
  };
  std::vector<std::pair<std::string, std::string>> named;  // field, path
  for (const auto& [field, file] : {std::pair{"arm.urdf", &def.arm.urdf}, std::pair{"plate.mesh", &def.plate.mesh},
                                    std::pair{"head.mesh", &def.head.mesh}})
    if (!file->empty()) named.emplace_back(field, *file);
  for (std::size_t i = 0; i < def.arm.package_paths.size(); ++i)
    named.emplace_back("arm.package_paths", def.arm.package_paths[i]);
  for (const auto& [field, file] : named) {
    if (isTrusted(field)) continue;
    if (Status s = checkConfinedPath(file, field, def.resolve(file), def.confine_to); !s.ok()) return fail(def.source, s.error().message);
  }
  return {};
}

}  // namespace

Result<SceneDef> loadSceneFile(const std::string& path) { return loadSceneFile(path, {}, {}); }

Result<SceneDef> loadSceneFile(const std::string& path, const std::vector<SceneSetting>& settings) {
  return loadSceneFile(path, settings, {});
}

Result<SceneDef> loadSceneFile(const std::string& path, const std::vector<SceneSetting>& settings,
                               const SceneLoadOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return fail(path, "cannot open scene: file not found");
  lua::LuaState lua;
  if (Status s = lua.runFile(path, 1); !s.ok()) return s.error();
  if (Status s = checkOwnProfile(lua.L(), path); !s.ok()) return s.error();
  for (const SceneSetting& setting : settings)
    if (Status s = lua::applySceneSetting(lua.L(), -1, setting); !s.ok()) return fail(path, s.error().message);
  SceneDef def;
  def.source = path;
  def.dir = fs::path(path).parent_path().string();
  def.name = fs::path(path).stem().string();
  TableReader t(lua.L(), -1, path, "");
  if (!t.status().ok()) return t.status().error();
  if (Status s = readScene(t, def); !s.ok()) return s.error();
  if (Status s = validate(def.plate.shape, "plate"); !s.ok()) return fail(path, s.error().message);
  if (Status s = validate(def.limits, "limits"); !s.ok()) return fail(path, s.error().message);
  if (Status s = validate(def.food, "food"); !s.ok()) return fail(path, s.error().message);
  if (!options.allow_io) {
    def.confine_to = {def.dir.empty() ? "." : def.dir, dataDir()};
    if (Status s = checkScenePaths(def, options.trusted_fields); !s.ok()) return s.error();
  }
  for (const auto& [field, file] : {std::pair{"arm.urdf", def.arm.urdf}, std::pair{"plate.mesh", def.plate.mesh},
                                    std::pair{"head.mesh", def.head.mesh}}) {
    if (file.empty()) continue;
    if (!fs::is_regular_file(def.resolve(file), ec))
      return fail(path, std::string(field) + ": file '" + file + "' not found (tried " + def.resolve(file) + ")");
  }
  return def;
}

}  // namespace feedsim
