// Each binding checks its arguments without raising, calls the arm once and pushes its results
// (LÖVE's wrap_* style); errors go through guarded<> so no Lua error crosses a C++ frame.
#include "session/arm_bindings.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "feedsim/rpy.hpp"
#include "lua/guarded.hpp"
#include "lua/values.hpp"

namespace feedsim::lua {
namespace {

ArmInterface& armOf(lua_State* L) { return *static_cast<ArmInterface*>(lua_touserdata(L, lua_upvalueindex(1))); }

// Pushes t[key] (raw) and returns its type; the caller pops.
int rawField(lua_State* L, int t, const char* key) {
  lua_pushstring(L, key);
  return lua_rawget(L, t);
}

Status needTable(lua_State* L, const char* fn) {
  if (lua_type(L, 1) != LUA_TTABLE) return Error{std::string(fn) + ": expected a table of fields"};
  return {};
}

Result<double> number(lua_State* L, const char* fn, const char* key, std::optional<double> fallback) {
  const int t = rawField(L, 1, key);
  const double v = lua_tonumber(L, -1);
  lua_pop(L, 1);
  if (t == LUA_TNIL && fallback) return *fallback;
  if (t != LUA_TNUMBER || !std::isfinite(v))
    return Error{std::string(fn) + ": field '" + key + "' must be a finite number" + (t == LUA_TNIL ? " (missing)" : "")};
  return v;
}

Result<std::string> text(lua_State* L, const char* fn, const char* key, const std::string& fallback) {
  const int t = rawField(L, 1, key);
  std::string v = t == LUA_TSTRING ? lua_tostring(L, -1) : fallback;
  lua_pop(L, 1);
  if (t != LUA_TNIL && t != LUA_TSTRING) return Error{std::string(fn) + ": field '" + key + "' must be a string"};
  return v;
}

Result<Eigen::Vector3d> vec3(lua_State* L, const char* fn, const char* key, std::optional<Eigen::Vector3d> fallback) {
  const int t = rawField(L, 1, key);
  const std::optional<Eigen::Vector3d> v = toVec3(L, -1);
  lua_pop(L, 1);
  if (t == LUA_TNIL && fallback) return *fallback;
  if (!v) return Error{std::string(fn) + ": field '" + key + "' must be {x, y, z} (3 finite numbers)"};
  return *v;
}

Result<bool> flag(lua_State* L, const char* fn, const char* key, bool fallback = false) {
  const int t = rawField(L, 1, key);
  const bool v = t == LUA_TNIL ? fallback : lua_toboolean(L, -1);
  lua_pop(L, 1);
  if (t != LUA_TNIL && t != LUA_TBOOLEAN) return Error{std::string(fn) + ": field '" + key + "' must be true or false"};
  return v;
}

// The approach fields both plans share: approach_only, approach_speed.
template <typename Plan>
Status readApproach(lua_State* L, const char* fn, Plan& plan) {
  auto only = flag(L, fn, "approach_only");
  if (!only) return only.error();
  auto speed = number(L, fn, "approach_speed", plan.approach_speed);
  if (!speed) return speed.error();
  plan.approach_only = only.value();
  plan.approach_speed = speed.value();
  return {};
}


Result<int> moveTo(lua_State* L) {
  const char* fn = "arm.move_to";
  if (Status s = needTable(L, fn); !s.ok()) return s.error();
  auto tool = text(L, fn, "tool", "spoon");
  if (!tool) return tool.error();
  auto now = armOf(L).tipPose(tool.value());
  if (!now) return Error{std::string(fn) + ": " + now.error().message};
  auto xyz = vec3(L, fn, "xyz", std::nullopt);
  if (!xyz) return xyz.error();
  auto speed = number(L, fn, "speed", 0.10);
  if (!speed) return speed.error();
  Eigen::Isometry3d goal = now.value();
  goal.translation() = xyz.value();
  const int t = rawField(L, 1, "rpy");
  lua_pop(L, 1);
  if (t != LUA_TNIL) {
    auto rpy = vec3(L, fn, "rpy", std::nullopt);
    if (!rpy) return rpy.error();
    goal.linear() = rotationFromRpy(rpy.value());
  }
  std::vector<MoveLeg> legs;
  // via = {xyz = {x, y, z}, speed = m/s?}: a first leg to that point, its orientation already
  // the goal's; the two legs are checked together, before anything moves.
  const int vt = rawField(L, 1, "via");
  if (vt != LUA_TNIL) {
    const std::string bad = std::string(fn) + ": field 'via' must be {xyz = {x, y, z}, speed = m/s (optional)}";
    if (vt != LUA_TTABLE) return Error{bad};
    const int vi = lua_gettop(L);  // the via table
    const int xt = rawField(L, vi, "xyz");
    const std::optional<Eigen::Vector3d> via_xyz = toVec3(L, -1);
    lua_pop(L, 1);
    const int st = rawField(L, vi, "speed");
    const double via_speed = st == LUA_TNIL ? speed.value() : lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (xt == LUA_TNIL || !via_xyz || (st != LUA_TNIL && st != LUA_TNUMBER) || !std::isfinite(via_speed)) return Error{bad};
    Eigen::Isometry3d via = goal;
    via.translation() = *via_xyz;
    legs.push_back({via, via_speed});
  }
  lua_pop(L, 1);
  legs.push_back({goal, speed.value()});
  auto check_only = flag(L, fn, "check_only");
  if (!check_only) return check_only.error();
  if (check_only.value()) return pushStatus(L, armOf(L).checkMove(tool.value(), legs));
  return pushStatus(L, armOf(L).moveTo(tool.value(), legs));
}

Result<int> scoop(lua_State* L) {
  const char* fn = "arm.scoop";
  if (Status s = needTable(L, fn); !s.ok()) return s.error();
  ScoopPlan plan;
  auto at = vec3(L, fn, "at", std::nullopt);
  if (!at) return at.error();
  auto heading = number(L, fn, "heading_deg", std::nullopt);
  if (!heading) return heading.error();
  auto speed = number(L, fn, "speed", plan.scoop.speed);
  if (!speed) return speed.error();
  auto depth = number(L, fn, "depth", plan.scoop.depth);
  if (!depth) return depth.error();
  auto length = number(L, fn, "length", plan.scoop.length);
  if (!length) return length.error();
  plan.scoop.depth = depth.value();
  plan.scoop.length = length.value();
  plan.at = at.value();
  plan.heading = Eigen::Vector3d(std::cos(heading.value() * M_PI / 180.0), std::sin(heading.value() * M_PI / 180.0), 0.0);
  plan.scoop.speed = speed.value();
  auto compliant = flag(L, fn, "compliant", true);
  if (!compliant) return compliant.error();
  plan.compliant = compliant.value();
  if (Status s = readApproach(L, fn, plan); !s.ok()) return s.error();
  return pushStatus(L, armOf(L).scoop(plan));
}

// One regroup arc's fields, from the table at index 1.
Result<RegroupPlan> readRegroupArc(lua_State* L, const char* fn) {
  if (Status s = needTable(L, fn); !s.ok()) return s.error();
  RegroupPlan plan;
  auto centre = vec3(L, fn, "centre", std::nullopt);
  if (!centre) return centre.error();
  auto radius = number(L, fn, "radius", std::nullopt);
  if (!radius) return radius.error();
  auto start = number(L, fn, "start_deg", std::nullopt);
  if (!start) return start.error();
  auto dir = text(L, fn, "direction", "");
  if (!dir) return dir.error();
  if (dir.value() != "ccw" && dir.value() != "cw")
    return Error{std::string(fn) + ": field 'direction' must be \"ccw\" or \"cw\" (seen from above)"};
  auto speed = number(L, fn, "speed", plan.regroup.speed);
  if (!speed) return speed.error();
  plan.centre = centre.value();
  plan.regroup.radius = radius.value();
  plan.phi0 = start.value() * M_PI / 180.0;
  plan.regroup.direction = dir.value() == "ccw" ? 1 : -1;
  plan.regroup.speed = speed.value();
  auto sweep_to = number(L, fn, "sweep_to", plan.sweep_to);
  if (!sweep_to) return sweep_to.error();
  auto sweep_from = number(L, fn, "sweep_from", plan.sweep_from);
  if (!sweep_from) return sweep_from.error();
  plan.sweep_to = sweep_to.value();
  plan.sweep_from = sweep_from.value();
  auto blade = number(L, fn, "blade_angle_deg", 0.0);
  if (!blade) return blade.error();
  plan.blade_angle = blade.value() * M_PI / 180.0;
  auto compliant = flag(L, fn, "compliant", true);
  if (!compliant) return compliant.error();
  plan.compliant = compliant.value();
  if (Status s = readApproach(L, fn, plan); !s.ok()) return s.error();
  return plan;
}

// arm.regroup(arc, ...): one table per arc, planned whole (planRegroups). The field readers read
// index 1, so each later argument is copied there in turn (the earlier ones are read already).
Result<int> regroup(lua_State* L) {
  const int n = lua_gettop(L);
  if (n == 0) return Error{"arm.regroup: expected a table of fields (one per arc)"};
  std::vector<RegroupPlan> arcs;
  for (int k = 1; k <= n; ++k) {
    const std::string fn = n == 1 ? "arm.regroup" : "arm.regroup (arc " + std::to_string(k) + ")";
    if (k > 1) {
      lua_pushvalue(L, k);
      lua_replace(L, 1);
    }
    auto arc = readRegroupArc(L, fn.c_str());
    if (!arc) return arc.error();
    arcs.push_back(std::move(arc).value());
  }
  return pushStatus(L, armOf(L).regroup(arcs));
}

Result<int> jog(lua_State* L) {
  const char* fn = "arm.jog";
  if (Status s = needTable(L, fn); !s.ok()) return s.error();
  auto v = vec3(L, fn, "v", Eigen::Vector3d::Zero());
  if (!v) return v.error();
  auto w = vec3(L, fn, "w", Eigen::Vector3d::Zero());
  if (!w) return w.error();
  auto frame = text(L, fn, "frame", "tool");
  if (!frame) return frame.error();
  if (frame.value() != "tool" && frame.value() != "world")
    return Error{std::string(fn) + ": field 'frame' must be \"tool\" or \"world\""};
  armOf(L).jog({v.value(), w.value()}, frame.value() == "tool" ? TwistFrame::Tool : TwistFrame::World);
  return 0;
}

Result<int> pause(lua_State* L) {
  armOf(L).pause();
  return 0;
}

Result<int> resume(lua_State* L) {
  armOf(L).resume();
  return 0;
}

Result<int> stop(lua_State* L) {
  const char* reason = lua_type(L, 1) == LUA_TSTRING ? lua_tostring(L, 1) : "stopped by the script";
  armOf(L).stop(reason);
  return 0;
}

Result<int> busy(lua_State* L) {
  lua_pushboolean(L, armOf(L).busy());
  return 1;
}

Result<int> paused(lua_State* L) {
  lua_pushboolean(L, armOf(L).paused());
  return 1;
}

Result<int> atRest(lua_State* L) {
  lua_pushboolean(L, armOf(L).atRest());
  return 1;
}

Result<int> state(lua_State* L) {
  lua_pushstring(L, armOf(L).state().c_str());
  return 1;
}

Result<int> stopReason(lua_State* L) {
  const auto reason = armOf(L).stopReason();
  if (reason)
    lua_pushstring(L, reason->c_str());
  else
    lua_pushnil(L);
  return 1;
}

Result<int> base(lua_State* L) {
  pushVec3(L, armOf(L).basePosition());
  return 1;
}

// arm.tip(tool) -> { xyz = {..}, forward = {..} (tip z), up = {..} (tip y), rpy = {..} }
Result<int> tip(lua_State* L) {
  const std::string tool = lua_type(L, 1) == LUA_TSTRING ? lua_tostring(L, 1) : "spoon";
  auto T = armOf(L).tipPose(tool);
  if (!T) return Error{"arm.tip: " + T.error().message};
  const Eigen::Matrix3d& R = T->linear();
  const Eigen::Vector3d rpy = rpyFromRotation(R);
  lua_createtable(L, 0, 4);
  pushVec3(L, T->translation());
  lua_setfield(L, -2, "xyz");
  pushVec3(L, R.col(2));
  lua_setfield(L, -2, "forward");
  pushVec3(L, R.col(1));
  lua_setfield(L, -2, "up");
  pushVec3(L, rpy);
  lua_setfield(L, -2, "rpy");
  return 1;
}

}  // namespace

Status bindArm(LuaState& lua, ArmInterface& arm) {
  const std::pair<const char*, lua_CFunction> fns[] = {
      {"arm_move_to", guarded<&moveTo>}, {"arm_scoop", guarded<&scoop>},   {"arm_regroup", guarded<&regroup>},
      {"arm_jog", guarded<&jog>},        {"arm_pause", guarded<&pause>},   {"arm_resume", guarded<&resume>},
      {"arm_stop", guarded<&stop>},      {"arm_busy", guarded<&busy>},     {"arm_paused", guarded<&paused>},
      {"arm_state", guarded<&state>},    {"arm_tip", guarded<&tip>},       {"arm_stop_reason", guarded<&stopReason>},
      {"arm_base", guarded<&base>},      {"arm_at_rest", guarded<&atRest>}};
  for (const auto& [name, f] : fns)
    if (Status s = lua.setFunction(name, f, &arm); !s.ok()) return s;
  return {};
}

}  // namespace feedsim::lua
