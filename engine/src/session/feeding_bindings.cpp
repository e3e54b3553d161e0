// Thin bindings over FeedingHost and the plate geometry (circle_fit.hpp, feeding_motions.hpp);
// every body goes through guarded<> so no Lua error crosses a C++ frame.
#include "session/feeding_bindings.hpp"

#include <cmath>
#include <cstring>

#include "feedsim/circle_fit.hpp"
#include "feedsim/feeding_motions.hpp"
#include "feedsim/rpy.hpp"
#include "feedsim/scene_fields.hpp"
#include "feedsim/scene_model.hpp"
#include "feedsim/trajectory.hpp"
#include "lua/guarded.hpp"
#include "lua/message_handler.hpp"
#include "lua/values.hpp"

namespace feedsim::lua {
namespace {

FeedingHost& hostOf(lua_State* L) { return *static_cast<FeedingHost*>(lua_touserdata(L, lua_upvalueindex(1))); }

constexpr double kDeg = M_PI / 180.0;

Result<Eigen::Vector3d> vecArg(lua_State* L, int index, const char* fn, const char* what) {
  auto v = toVec3(L, index);
  if (!v) return Error{std::string(fn) + ": argument " + std::to_string(index) + " (" + what + ") must be {x, y, z}"};
  return *v;
}

std::optional<Eigen::Vector3d> vecField(lua_State* L, int t, const char* key) {
  lua_pushstring(L, key);
  lua_rawget(L, t);
  auto v = toVec3(L, -1);
  lua_pop(L, 1);
  return v;
}

void pushField(lua_State* L, double v) { lua_pushnumber(L, v); }
void pushField(lua_State* L, int v) { lua_pushinteger(L, v); }
void pushField(lua_State* L, bool v) { lua_pushboolean(L, v); }
void pushField(lua_State* L, const std::string& v) { lua_pushlstring(L, v.data(), v.size()); }
void pushField(lua_State* L, const Eigen::Vector3d& v) { pushVec3(L, v); }
template <class T>
void pushField(lua_State* L, const T&) {  // poses and lists: no sequencer field is one
  lua_pushnil(L);
}

void setNumber(lua_State* L, const char* key, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, key);
}

Result<int> emit(lua_State* L) {
  if (lua_type(L, 1) != LUA_TSTRING) return Error{"feeding.emit: kind must be a string"};
  const char* detail = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "";
  hostOf(L).emit(lua_tostring(L, 1), detail);
  return 0;
}

Result<int> now(lua_State* L) {
  lua_pushnumber(L, hostOf(L).now());
  return 1;
}

Result<int> setState(lua_State* L) {
  if (lua_type(L, 1) != LUA_TSTRING) return Error{"feeding.set_state: state must be a string"};
  hostOf(L).setState(lua_tostring(L, 1));
  return 0;
}

// feeding.config() -> the scene fields marked for the sequencer (sceneFields(), `host`) under
// their last name part, the table height, the scoop's start height above the floor, and the
// engine constants the sequencer's plans need (the scoop's speed and length, the share of the
// limits that motions use), and what the user profile holds.
Result<int> config(lua_State* L) {
  const SceneDef& s = hostOf(L).sceneDef();
  SceneDef copy = s;  // sceneFields() reach fields through a mutable SceneDef
  lua_createtable(L, 0, 40);
  for (const SceneField& f : sceneFields()) {
    if (!f.host) continue;
    std::visit([&](auto* v) { pushField(L, *v); }, f.at(copy));
    const char* key = std::strrchr(f.name, '.');
    lua_setfield(L, -2, key ? key + 1 : f.name);
  }
  const motion::ScoopDef scoop = scoopDef(s);
  for (auto [key, v] : {std::pair{"table_z", s.table.top.transform().translation().z()},
                        std::pair{"scoop_start_height", scoop.depth + s.user.scoop_clearance}, std::pair{"scoop_speed", scoop.speed},
                        std::pair{"motion_limit_share", motion::kMotionLimitShare}})
    setNumber(L, key, v);
  const UserProfile& p = hostOf(L).profile();
  lua_createtable(L, 0, 4);
  if (p.mouth) {
    pushVec3(L, p.mouth->translation());
    lua_setfield(L, -2, "mouth");
    pushVec3(L, rpyFromRotation(p.mouth->linear()));
    lua_setfield(L, -2, "mouth_rpy");
  }
  if (p.plate_centre) {
    pushVec3(L, *p.plate_centre);
    lua_setfield(L, -2, "plate_centre");
  }
  if (p.plate_radius) setNumber(L, "plate_radius", *p.plate_radius);
  lua_pushstring(L, s.user.profile.c_str());
  lua_setfield(L, -2, "file");
  lua_setfield(L, -2, "profile");
  return 1;
}

// feeding.set_record{mouth = {..}?, mouth_rpy = {..}?, plate_centre = {..}?, plate_radius = r?,
// edge_points = n?} -> true, or false and why the profile could not be saved.
Result<int> setRecord(lua_State* L) {
  const char* fn = "feeding.set_record";
  if (lua_type(L, 1) != LUA_TTABLE) return Error{std::string(fn) + ": expected a table of fields"};
  SessionRecord r;
  UserProfile p;
  r.mouth = vecField(L, 1, "mouth");
  r.plate_centre = vecField(L, 1, "plate_centre");
  lua_pushstring(L, "plate_radius");
  lua_rawget(L, 1);
  if (lua_type(L, -1) == LUA_TNUMBER) r.plate_radius = lua_tonumber(L, -1);
  lua_pop(L, 1);
  lua_pushstring(L, "edge_points");
  lua_rawget(L, 1);
  r.edge_points = static_cast<int>(lua_tointeger(L, -1));
  lua_pop(L, 1);
  if (r.mouth) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = *r.mouth;
    if (auto rpy = vecField(L, 1, "mouth_rpy")) T.linear() = rotationFromRpy(*rpy);
    p.mouth = T;
  }
  p.plate_centre = r.plate_centre;
  p.plate_radius = r.plate_radius;
  return pushStatus(L, hostOf(L).setRecord(r, p));
}

// feeding.fit_circle(points) -> {centre = {..}, radius = r, rms = e}, or nil and the refusal.
Result<int> fitCircleBinding(lua_State* L) {
  if (lua_type(L, 1) != LUA_TTABLE) return Error{"feeding.fit_circle: expected a list of points"};
  std::vector<Eigen::Vector3d> points;
  const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, 1));
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_rawgeti(L, 1, i);
    auto v = toVec3(L, -1);
    lua_pop(L, 1);
    if (!v) return Error{"feeding.fit_circle: point " + std::to_string(i) + " must be {x, y, z}"};
    points.push_back(*v);
  }
  auto fit = fitCircle(points);
  if (!fit) {
    lua_pushnil(L);
    lua_pushstring(L, fit.error().message.c_str());
    return 2;
  }
  lua_createtable(L, 0, 3);
  pushVec3(L, fit->centre);
  lua_setfield(L, -2, "centre");
  setNumber(L, "radius", fit->radius);
  setNumber(L, "rms", fit->rms_error);
  return 1;
}

// The (point, mouth) arguments the plate geometry functions share.
struct PointAndMouth {
  Eigen::Vector3d point, mouth;
};
Result<PointAndMouth> pointAndMouth(lua_State* L, const char* fn, const char* point_name) {
  auto p = vecArg(L, 1, fn, point_name);
  if (!p) return p.error();
  auto mouth = vecArg(L, 2, fn, "mouth");
  if (!mouth) return mouth.error();
  return PointAndMouth{p.value(), mouth.value()};
}

// feeding.scoop_heading(at, mouth) -> degrees about world z (defaultScoopHeading).
Result<int> scoopHeading(lua_State* L) {
  auto a = pointAndMouth(L, "feeding.scoop_heading", "at");
  if (!a) return a.error();
  const Eigen::Vector3d h = defaultScoopHeading(a->point, hostOf(L).armBase(), a->mouth);
  lua_pushnumber(L, std::atan2(h.y(), h.x()) / kDeg);
  return 1;
}

// feeding.bottom_angle(centre, mouth) -> degrees: the plate edge's point towards the user.
Result<int> bottomAngle(lua_State* L) {
  auto a = pointAndMouth(L, "feeding.bottom_angle", "centre");
  if (!a) return a.error();
  lua_pushnumber(L, plateBottomAngle(a->point, a->mouth) / kDeg);
  return 1;
}

// feeding.regroup_direction(centre, mouth, left) -> "ccw" | "cw": the sweep of the user's left
// (left = true) or right half of the plate from its bottom.
Result<int> regroupDirectionBinding(lua_State* L) {
  auto a = pointAndMouth(L, "feeding.regroup_direction", "centre");
  if (!a) return a.error();
  lua_pushstring(L, regroupDirection(a->point, a->mouth, lua_toboolean(L, 3)) > 0 ? "ccw" : "cw");
  return 1;
}

}  // namespace

Status bindFeeding(LuaState& lua, FeedingHost& host) {
  const std::pair<const char*, lua_CFunction> fns[] = {
      {"feeding_emit", guarded<&emit>},
      {"feeding_now", guarded<&now>},
      {"feeding_set_state", guarded<&setState>},
      {"feeding_config", guarded<&config>},
      {"feeding_set_record", guarded<&setRecord>},
      {"feeding_fit_circle", guarded<&fitCircleBinding>},
      {"feeding_scoop_heading", guarded<&scoopHeading>},
      {"feeding_bottom_angle", guarded<&bottomAngle>},
      {"feeding_regroup_direction", guarded<&regroupDirectionBinding>},
      {"feeding_traceback", coroutineTraceback}};
  for (const auto& [name, f] : fns)
    if (Status s = lua.setFunction(name, f, &host); !s.ok()) return s;
  return {};
}

}  // namespace feedsim::lua
