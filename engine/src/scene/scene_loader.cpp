// Scene files (Lua) -> SceneDef.
#include <cmath>
#include <filesystem>
#include <tuple>

#include "feedsim/data_dir.hpp"
#include "feedsim/number_text.hpp"
#include "feedsim/rpy.hpp"
#include "feedsim/scene.hpp"
#include "io/confined_path.hpp"
#include "lua/lua_state.hpp"
#include "lua/scene_setting_lua.hpp"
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
  return std::nullopt;
}

std::string defaultScenePath() { return dataPath("assets/scenes/default.lua"); }

namespace {

// contact_stiffness (N/m, >= 0; 0 = rigid) and contact_damping (N s/m, >= 0) of a static body.
Status readCompliance(TableReader& t, ComplianceDef& c) {
  if (Status s = t.number("contact_stiffness", c.stiffness)) return s;
  if (!(c.stiffness >= 0.0 && c.stiffness <= 1e7)) return t.invalid("contact_stiffness", "must be in [0, 1e7] (N/m; 0 = rigid)");
  if (Status s = t.number("contact_damping", c.damping)) return s;
  if (!(c.damping >= 0.0 && c.damping <= 1e5)) return t.invalid("contact_damping", "must be in [0, 1e5] (N s/m)");
  return std::nullopt;
}

Status readPose(TableReader& t, const char* key, PoseDef& pose) {
  return t.table(key, [&](TableReader& p) -> Status {
    if (Status s = p.vec3("xyz", pose.xyz)) return s;
    return p.vec3("rpy", pose.rpy);
  });
}

Status readScene(TableReader& t, SceneDef& s) {
  if (Status e = t.string("name", s.name)) return e;
  if (Status e = t.integer("seed", s.seed)) return e;
  if (s.seed < 0) return t.invalid("seed", "must be >= 0 (got " + std::to_string(s.seed) + ")");
  if (Status e = t.table("arm", [&](TableReader& a) -> Status {
        if (Status e2 = a.string("urdf", s.arm.urdf)) return e2;
        if (Status e2 = a.strings("package_paths", s.arm.package_paths)) return e2;
        if (Status e2 = readPose(a, "mount", s.arm.mount)) return e2;
        return a.numbers("home", s.arm.home);
      }))
    return e;
  if (Status e = t.table("table", [&](TableReader& a) -> Status {
        if (Status e2 = a.vec3("size", s.table.size)) return e2;
        if (!(s.table.size.minCoeff() > 0.0)) return a.invalid("size", "must be > 0 in x, y and z");
        if (Status e2 = readCompliance(a, s.table.contact)) return e2;
        return readPose(a, "top", s.table.top);
      }))
    return e;
  if (Status e = t.table("plate", [&](TableReader& a) -> Status {
        PlateDef& p = s.plate.shape;
        if (Status e2 = a.number("inner_radius", p.inner_radius)) return e2;
        if (Status e2 = a.number("rim_height", p.rim_height)) return e2;
        if (Status e2 = a.number("wall_slope_deg", p.wall_slope_deg)) return e2;
        if (Status e2 = a.number("thickness", p.thickness)) return e2;
        if (Status e2 = a.number("rim_width", p.rim_width)) return e2;
        if (Status e2 = a.string("mesh", s.plate.mesh)) return e2;
        return readPose(a, "pose", s.plate.pose);
      }))
    return e;
  if (Status e = t.table("limits", [&](TableReader& a) -> Status {
        ControlLimits& l = s.limits;
        for (auto [key, field] : {std::pair{"linear_speed", &l.linear_speed}, std::pair{"angular_speed", &l.angular_speed},
                                  std::pair{"linear_accel", &l.linear_accel}, std::pair{"angular_accel", &l.angular_accel},
                                  std::pair{"joint_limit_margin", &l.joint_limit_margin}})
          if (Status e2 = a.number(key, *field)) return e2;
        return std::nullopt;
      }))
    return e;
  if (Status e = t.table("user", [&](TableReader& a) -> Status {
        UserDef& u = s.user;
        if (Status e2 = a.string("mode", u.mode)) return e2;
        if (u.mode != "hold" && u.mode != "toggle") return a.invalid("mode", "must be \"hold\" or \"toggle\" (got \"" + u.mode + "\")");
        for (auto [key, field] : {std::pair{"mouth_height", &u.mouth_height},
                                  std::pair{"vertical_tolerance_deg", &u.vertical_tolerance_deg},
                                  std::pair{"mouth_slow_speed", &u.mouth_slow_speed},
                                  std::pair{"mouth_slow_radius", &u.mouth_slow_radius}})
          if (Status e2 = a.number(key, *field)) return e2;
        if (!(u.mouth_height > 0.0)) return a.invalid("mouth_height", "must be > 0 (m)");
        if (!(u.vertical_tolerance_deg > 0.0 && u.vertical_tolerance_deg < 90.0))
          return a.invalid("vertical_tolerance_deg", "must be in (0, 90)");
        if (!(u.mouth_slow_speed > 0.0)) return a.invalid("mouth_slow_speed", "must be > 0 (m/s)");
        if (!(u.mouth_slow_radius >= 0.0)) return a.invalid("mouth_slow_radius", "must be >= 0 (m)");
        for (auto [key, field, lo, hi, open_lo] : {std::tuple{"edge_height", &u.edge_height, 0.0, 0.1, false},
                                                   std::tuple{"fit_max_rms", &u.fit_max_rms, 0.0, 0.02, true},
                                                   std::tuple{"clear_hold_s", &u.clear_hold_s, 0.0, 10.0, true}}) {
          if (Status e2 = a.number(key, *field)) return e2;
          if (!((open_lo ? *field > lo : *field >= lo) && *field <= hi))
            return a.invalid(key, std::string("must be in ") + (open_lo ? "(" : "[") + shortestNumber(lo) + ", " + shortestNumber(hi) + "]");
        }
        if (Status e2 = a.string("profile", u.profile)) return e2;
        if (Status e2 = a.string("jog_frame", u.jog_frame)) return e2;
        if (u.jog_frame != "tool" && u.jog_frame != "world")
          return a.invalid("jog_frame", "must be \"tool\" or \"world\" (got \"" + u.jog_frame + "\")");
        for (auto [key, field] : {std::pair{"jog_speed", &u.jog_speed}, std::pair{"jog_angular_speed", &u.jog_angular_speed},
                                  std::pair{"move_speed", &u.move_speed}, std::pair{"scoop_spacing", &u.scoop_spacing},
                                  std::pair{"regroup_speed", &u.regroup_speed}}) {
          if (Status e2 = a.number(key, *field)) return e2;
          if (!(*field > 0.0)) return a.invalid(key, "must be > 0");
        }
        for (auto [key, field] : {std::pair{"scoop_margin", &u.scoop_margin}, std::pair{"regroup_clearance", &u.regroup_clearance},

                                  std::pair{"regroup_pass_step", &u.regroup_pass_step}}) {
          if (Status e2 = a.number(key, *field)) return e2;
          if (!(*field >= 0.0)) return a.invalid(key, "must be >= 0 (m)");
        }
        if (Status e2 = a.number("regroup_sweep_to", u.regroup_sweep_to)) return e2;
        if (!std::isfinite(u.regroup_sweep_to) || u.regroup_sweep_to > 0.05)
          return a.invalid("regroup_sweep_to", "must be <= 0.05 (m; < 0 = no inward push)");
        if (Status e2 = a.number("regroup_height", u.regroup_height)) return e2;
        if (!(u.regroup_height >= -0.005 && u.regroup_height <= 0.02)) return a.invalid("regroup_height", "must be in [-0.005, 0.02] (m)");
        if (Status e2 = a.number("regroup_blade_angle_deg", u.regroup_blade_angle_deg)) return e2;
        if (!(std::abs(u.regroup_blade_angle_deg) < 60.0)) return a.invalid("regroup_blade_angle_deg", "must be in (-60, 60) (deg)");
        if (Status e2 = a.number("scoop_clearance", u.scoop_clearance)) return e2;
        if (!(u.scoop_clearance >= -0.01 && u.scoop_clearance <= 0.05)) return a.invalid("scoop_clearance", "must be in [-0.01, 0.05] (m)");
        if (Status e2 = a.integer("regroup_passes", u.regroup_passes)) return e2;
        if (u.regroup_passes < 1 || u.regroup_passes > 5) return a.invalid("regroup_passes", "must be in 1..5");
        if (Status e2 = a.vec3("record_error", u.record_error)) return e2;
        if (!(u.record_error.array().abs() <= 0.05).all()) return a.invalid("record_error", "must have each component in [-0.05, 0.05] (m)");
        return std::nullopt;
      }))
    return e;
  if (Status e = t.table("safety", [&](TableReader& a) -> Status {
        SafetyDef& f = s.safety;
        if (Status e2 = a.boolean("enabled", f.enabled)) return e2;
        for (auto [key, field] : {std::pair{"head_force_n", &f.head_force_n}, std::pair{"mouth_force_n", &f.mouth_force_n}}) {
          if (Status e2 = a.number(key, *field)) return e2;
          if (!(*field > 0.0)) return a.invalid(key, "must be > 0 (N)");
        }
        return std::nullopt;
      }))
    return e;
  if (Status e = t.table("food", [&](TableReader& a) -> Status {
        FoodDef& f = s.food;
        for (auto [key, field] : {std::pair{"volume_ml", &f.volume_ml}, std::pair{"diameter", &f.diameter},
                                  std::pair{"packing", &f.packing}, std::pair{"density", &f.density},
                                  std::pair{"friction", &f.friction}, std::pair{"rolling_friction", &f.rolling_friction},
                                  std::pair{"spinning_friction", &f.spinning_friction}, std::pair{"spread", &f.spread}, std::pair{"cohesion", &f.cohesion},
                                  std::pair{"mouth_reach", &f.mouth_reach}})
          if (Status e2 = a.number(key, *field)) return e2;
        return a.boolean("utensil_proxies", f.utensil_proxies);
      }))
    return e;
  if (Status e = t.table("head", [&](TableReader& a) -> Status {
        if (Status e2 = a.string("mesh", s.head.mesh)) return e2;
        if (Status e2 = readCompliance(a, s.head.contact)) return e2;
        if (Status e2 = readPose(a, "pose", s.head.pose)) return e2;
        return readPose(a, "mouth", s.head.mouth);
      }))
    return e;
  if (Status e = t.table("physics", [&](TableReader& a) -> Status {
        double& dt = s.physics.step_s;
        if (Status e2 = a.number("step_s", dt)) return e2;
        if (!(dt >= 1e-4 && dt <= kControlTick)) return a.invalid("step_s", "must be in [0.0001, 0.01] (s; got " + shortestNumber(dt) + ")");
        const double steps = kControlTick / dt;
        if (std::abs(steps - std::round(steps)) > 1e-9 * steps)
          return a.invalid("step_s", "must divide the 0.01 s control tick into whole steps (got " + shortestNumber(dt) + " s: " +
                                         shortestNumber(steps) + " steps a tick)");
        return std::nullopt;
      }))
    return e;
  if (Status e = t.table("viewer", [&](TableReader& a) -> Status {
        if (Status e2 = a.stringMap("keys", s.viewer.keys)) return e2;
        if (Status e2 = a.string("camera", s.viewer.camera)) return e2;
        if (s.viewer.camera != "side" && s.viewer.camera != "top" && s.viewer.camera != "user")
          return a.invalid("camera", "must be \"side\", \"top\" or \"user\" (got \"" + s.viewer.camera + "\")");
        return std::nullopt;
      }))
    return e;
  return t.finish();
}

// The scene's own user.profile (before any setting) stays below the scene's folder (raw reads:
// no metamethod runs outside a protected call).
Status checkOwnProfile(lua_State* L, const std::string& path) {
  if (lua_type(L, -1) != LUA_TTABLE) return std::nullopt;
  std::string profile;
  lua_pushliteral(L, "user");
  if (lua_rawget(L, -2) == LUA_TTABLE) {
    lua_pushliteral(L, "profile");
    if (lua_rawget(L, -2) == LUA_TSTRING) profile = lua_tostring(L, -1);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  if (profile.empty()) return std::nullopt;
  const std::string dir = fs::path(path).parent_path().string();
  if (Status s = checkConfinedPath(profile, "user.profile", (fs::path(dir) / profile).string(), {dir.empty() ? "." : dir}))
    return fail(path, s->message);
  return std::nullopt;
}

}  // namespace

bool isScenePathField(const std::string& field) {
  return field == "arm.urdf" || field == "plate.mesh" || field == "head.mesh" || field.rfind("arm.package_paths", 0) == 0;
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
    if (Status s = checkConfinedPath(file, field, def.resolve(file), def.confine_to)) return fail(def.source, s->message);
  }
  return std::nullopt;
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
  if (Status s = lua.runFile(path, 1)) return *s;
  if (Status s = checkOwnProfile(lua.L(), path)) return *s;
  for (const SceneSetting& setting : settings)
    if (Status s = lua::applySceneSetting(lua.L(), -1, setting)) return fail(path, s->message);
  SceneDef def;
  def.source = path;
  def.dir = fs::path(path).parent_path().string();
  def.name = fs::path(path).stem().string();
  TableReader t(lua.L(), -1, path, "");
  if (t.status()) return *t.status();
  if (Status s = readScene(t, def)) return *s;
  if (Status s = validate(def.plate.shape, "plate")) return fail(path, s->message);
  if (Status s = validate(def.limits, "limits")) return fail(path, s->message);
  if (Status s = validate(def.food, "food")) return fail(path, s->message);
  if (!options.allow_io) {
    def.confine_to = {def.dir.empty() ? "." : def.dir, dataDir()};
    if (Status s = checkScenePaths(def, options.trusted_fields)) return *s;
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
