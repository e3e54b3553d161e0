// Thin bindings over ScenarioHost and the Session; bodies go through guarded<>.
#include "session/scenario_bindings.hpp"

#include <cmath>

#include "feedsim/keys.hpp"
#include "feedsim/number_text.hpp"
#include "feedsim/rpy.hpp"
#include "lua/guarded.hpp"
#include "lua/message_handler.hpp"
#include "scene/scene_setting_lua.hpp"
#include "lua/values.hpp"

namespace feedsim::lua {
namespace {

ScenarioHost& hostOf(lua_State* L) { return *static_cast<ScenarioHost*>(lua_touserdata(L, lua_upvalueindex(1))); }

Result<Session*> sessionOf(lua_State* L, const char* fn) {
  Session* s = hostOf(L).session();
  if (!s) return Error{std::string(fn) + ": the simulation has not started (internal: call sim_start first)"};
  return s;
}

void setNumber(lua_State* L, const char* key, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, key);
}

void setVec(lua_State* L, const char* key, const Eigen::Vector3d& v) {
  pushVec3(L, v);
  lua_setfield(L, -2, key);
}

void pushPose(lua_State* L, const Eigen::Isometry3d& T) {
  lua_createtable(L, 0, 4);
  setVec(L, "xyz", T.translation());
  setVec(L, "forward", T.linear().col(2));
  setVec(L, "up", T.linear().col(1));
  setVec(L, "rpy", rpyFromRotation(T.linear()));
}

Result<Key> keyArg(lua_State* L, const char* fn) {
  if (lua_type(L, 1) != LUA_TSTRING) return Error{std::string(fn) + ": the key must be a string such as \"eat\""};
  const std::string name = lua_tostring(L, 1);
  auto key = keyFromName(name);
  if (!key) return Error{std::string(fn) + ": " + unknownKeyMessage(name)};
  return *key;
}

Result<int> useScene(lua_State* L) {
  if (lua_type(L, 1) != LUA_TSTRING) return Error{"use_scene: expected the scene file's path"};
  if (Status s = hostOf(L).useScene(lua_tostring(L, 1)); !s.ok()) return s.error();
  return 0;
}

Result<int> setScene(lua_State* L) {
  if (lua_type(L, 1) != LUA_TSTRING) return Error{"set_scene: expected a field name such as \"user.mode\""};
  const std::string field = lua_tostring(L, 1);
  auto value = settingValue(L, 2, "set_scene: the value of '" + field + "'");
  if (!value) return value.error();
  if (Status s = hostOf(L).setScene(SceneSetting{field, value.value()}); !s.ok()) return s.error();
  return 0;
}

Result<int> start(lua_State* L) {
  auto seed = hostOf(L).start();
  if (!seed) return seed.error();
  lua_pushinteger(L, static_cast<lua_Integer>(seed.value()));
  return 1;
}

Result<int> key(lua_State* L) {
  auto k = keyArg(L, "key");
  if (!k) return k.error();
  auto s = sessionOf(L, "key");
  if (!s) return s.error();
  lua_pushboolean(L, s.value()->key(k.value(), lua_toboolean(L, 2)));
  return 1;
}

Result<int> isDown(lua_State* L) {
  auto k = keyArg(L, "is_down");
  if (!k) return k.error();
  auto s = sessionOf(L, "is_down");
  if (!s) return s.error();
  lua_pushboolean(L, s.value()->isDown(k.value()));
  return 1;
}

Result<int> isHeld(lua_State* L) {
  auto k = keyArg(L, "is_held");
  if (!k) return k.error();
  auto s = sessionOf(L, "is_held");
  if (!s) return s.error();
  lua_pushboolean(L, s.value()->isHeld(k.value()));
  return 1;
}

Result<int> now(lua_State* L) {
  auto s = sessionOf(L, "now");
  if (!s) return s.error();
  lua_pushnumber(L, s.value()->time());
  return 1;
}

Result<int> state(lua_State* L) {
  auto s = sessionOf(L, "state");
  if (!s) return s.error();
  lua_pushstring(L, s.value()->state().c_str());
  return 1;
}

// sim_robot() -> { t, q = {...}, spoon = pose, pusher = pose, tool, speed, busy, paused, motion,
// scale, limit (how much and why the last command was slowed), contacts = { {a, b, point, normal, depth, force, impulse}, ... },
// wrench = { force = {fx, fy, fz}, torque = {tx, ty, tz} } (the wrist sensor, TraceRow::wrench) }
Result<int> robot(lua_State* L) {
  auto s = sessionOf(L, "robot");
  if (!s) return s.error();
  const Session& session = *s.value();
  const ArmController& arm = session.arm();
  const TraceRow row = arm.traceRow();
  lua_createtable(L, 0, 10);
  setNumber(L, "t", session.time());
  lua_createtable(L, static_cast<int>(row.q.size()), 0);
  for (int i = 0; i < row.q.size(); ++i) {
    lua_pushnumber(L, row.q[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "q");
  for (const char* tool : {"spoon", "pusher"}) {
    auto T = arm.toolTipPose(tool);
    if (!T) continue;
    pushPose(L, T.value());
    lua_setfield(L, -2, tool);
  }
  lua_pushstring(L, arm.tool().c_str());
  lua_setfield(L, -2, "tool");
  setNumber(L, "speed", session.tipSpeed());
  lua_pushboolean(L, arm.busy());
  lua_setfield(L, -2, "busy");
  lua_pushboolean(L, arm.paused());
  lua_setfield(L, -2, "paused");
  lua_pushstring(L, arm.state().c_str());
  lua_setfield(L, -2, "motion");
  const std::vector<Contact> contacts = session.world().contacts();
  lua_createtable(L, static_cast<int>(contacts.size()), 0);
  for (size_t i = 0; i < contacts.size(); ++i) {
    lua_createtable(L, 0, 4);
    lua_pushstring(L, contacts[i].a.c_str());
    lua_setfield(L, -2, "a");
    lua_pushstring(L, contacts[i].b.c_str());
    lua_setfield(L, -2, "b");
    setVec(L, "point", contacts[i].point);
    setNumber(L, "depth", contacts[i].depth);
    setNumber(L, "force", contacts[i].force);
    setNumber(L, "impulse", contacts[i].impulse);
    setVec(L, "normal", contacts[i].normal);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  lua_setfield(L, -2, "contacts");
  lua_createtable(L, 0, 2);
  setVec(L, "force", row.wrench.force);
  setVec(L, "torque", row.wrench.torque);
  lua_setfield(L, -2, "wrench");
  setNumber(L, "scale", arm.lastScale());
  lua_pushstring(L, arm.lastLimit().c_str());
  lua_setfield(L, -2, "limit");
  return 1;
}

// Pushes nil: one result.
int pushNil(lua_State* L) {
  lua_pushnil(L);
  return 1;
}

// sim_food() -> nil without food, else { initial, on_plate, on_spoon, delivered, spilled, on_face,
// central (share of the food on the plate in its central third), bites, successful, at_mouth, awake }
Result<int> food(lua_State* L) {
  auto s = sessionOf(L, "food");
  if (!s) return s.error();
  const Session& session = *s.value();
  const FoodState* f = session.food();
  if (!f) return pushNil(L);
  const MealStats& m = session.meal();
  lua_createtable(L, 0, 11);
  for (auto [key, v] : {std::pair{"initial", m.food.initial}, std::pair{"on_plate", m.food.on_plate},
                        std::pair{"on_spoon", m.food.on_spoon}, std::pair{"delivered", m.food.delivered},
                        std::pair{"spilled", m.food.spilled}, std::pair{"on_face", m.food.on_face},
                        std::pair{"bites", static_cast<int>(m.bites.size())}, std::pair{"successful", m.successfulBites()},
                        std::pair{"at_mouth", static_cast<int>(m.mouth_bites.size())},
                        std::pair{"awake", f->awake(session.world())}}) {
    lua_pushinteger(L, v);
    lua_setfield(L, -2, key);
  }
  setNumber(L, "central", f->centralShare(session.world()));
  return 1;
}

// sim_food_particles() -> nil without food, else one { x, y, z, fate } per particle in index
// order: the particle's world position (m; a delivered one's last) and its fate (foodFateName).
Result<int> foodParticles(lua_State* L) {
  auto s = sessionOf(L, "food_particles");
  if (!s) return s.error();
  const Session& session = *s.value();
  const FoodState* f = session.food();
  if (!f) return pushNil(L);
  const auto& bodies = f->bodies();
  lua_createtable(L, static_cast<int>(bodies.size()), 0);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Eigen::Vector3d p = session.world().bodyPose(bodies[i]).translation();
    lua_createtable(L, 0, 4);
    setNumber(L, "x", p.x());
    setNumber(L, "y", p.y());
    setNumber(L, "z", p.z());
    lua_pushstring(L, foodFateName(f->fate(i)));
    lua_setfield(L, -2, "fate");
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

Result<int> eventCount(lua_State* L) {
  auto s = sessionOf(L, "events");
  if (!s) return s.error();
  lua_pushinteger(L, static_cast<lua_Integer>(s.value()->events().size()));
  return 1;
}

// sim_events(first) -> the events from index `first` (1-based) on: { {t, kind, detail, index}, ... }
Result<int> events(lua_State* L) {
  auto s = sessionOf(L, "events");
  if (!s) return s.error();
  const auto& ev = s.value()->events();
  const lua_Integer first = lua_type(L, 1) == LUA_TNUMBER ? std::max<lua_Integer>(1, lua_tointeger(L, 1)) : 1;
  lua_createtable(L, 0, 0);
  lua_Integer out = 0;
  for (lua_Integer i = first; i <= static_cast<lua_Integer>(ev.size()); ++i) {
    const SessionEvent& e = ev[static_cast<std::size_t>(i - 1)];
    lua_createtable(L, 0, 4);
    setNumber(L, "t", e.t);
    lua_pushstring(L, e.kind.c_str());
    lua_setfield(L, -2, "kind");
    lua_pushstring(L, e.detail.c_str());
    lua_setfield(L, -2, "detail");
    lua_pushinteger(L, i);
    lua_setfield(L, -2, "index");
    lua_rawseti(L, -2, ++out);
  }
  return 1;
}

Result<int> recorded(lua_State* L) {
  auto s = sessionOf(L, "recorded");
  if (!s) return s.error();
  const SessionRecord& r = s.value()->record();
  lua_createtable(L, 0, 4);
  if (r.mouth) setVec(L, "mouth", *r.mouth);
  if (r.plate_centre) setVec(L, "plate_centre", *r.plate_centre);
  if (r.plate_radius) setNumber(L, "plate_radius", *r.plate_radius);
  lua_pushinteger(L, r.edge_points);
  lua_setfield(L, -2, "edge_points");
  return 1;
}

// sim_scene() -> the scene's truth: { plate_centre, plate_radius, floor_z, rim_height, wall_slope_deg,
// mouth = pose, table_z, mode, jog_frame, jog_speed, jog_angular_speed, linear_accel, angular_accel,
// mouth_height, record_error, arm_base (the arm's mount, world), seed, file }
Result<int> scene(lua_State* L) {
  auto s = sessionOf(L, "scene");
  if (!s) return s.error();
  const SceneDef& d = s.value()->scene().def;
  lua_createtable(L, 0, 10);
  const Eigen::Isometry3d plate = d.plate.pose.transform();
  setVec(L, "plate_centre", plate.translation());
  setNumber(L, "floor_z", plate.translation().z());
  setNumber(L, "plate_radius", d.plate.shape.inner_radius);
  setNumber(L, "rim_height", d.plate.shape.rim_height);
  setNumber(L, "wall_slope_deg", d.plate.shape.wall_slope_deg);
  pushPose(L, d.mouthPose());
  lua_setfield(L, -2, "mouth");
  setNumber(L, "table_z", d.table.top.transform().translation().z());
  lua_pushstring(L, d.user.mode.c_str());
  lua_setfield(L, -2, "mode");
  lua_pushstring(L, d.user.jog_frame.c_str());
  lua_setfield(L, -2, "jog_frame");
  setNumber(L, "jog_speed", d.user.jog_speed);
  setNumber(L, "jog_angular_speed", d.user.jog_angular_speed);
  setNumber(L, "linear_accel", d.limits.linear_accel);
  setNumber(L, "angular_accel", d.limits.angular_accel);
  setNumber(L, "mouth_height", d.user.mouth_height);
  setVec(L, "record_error", d.user.record_error);
  setVec(L, "arm_base", d.arm.mount.xyz);
  lua_pushinteger(L, d.seed);
  lua_setfield(L, -2, "seed");
  lua_pushstring(L, d.source.c_str());
  lua_setfield(L, -2, "file");
  return 1;
}

Result<int> log(lua_State* L) {
  const int n = lua_gettop(L);
  std::string line;
  for (int i = 1; i <= n; ++i) {
    size_t len = 0;
    const char* text = lua_type(L, i) == LUA_TSTRING || lua_type(L, i) == LUA_TNUMBER ? lua_tolstring(L, i, &len) : nullptr;
    line += (i > 1 ? " " : "") + (text ? std::string(text, len) : std::string(luaL_typename(L, i)));
  }
  Session* s = hostOf(L).session();
  hostOf(L).log((s ? "[" + shortestNumber(s->time()) + " s] " : std::string("[setup] ")) + line);
  return 0;
}

// sim_expect(kind, a?, b?, value?, state?)
Result<int> expect(lua_State* L) {
  if (lua_type(L, 1) != LUA_TSTRING) return Error{"expect: the kind must be a string"};
  auto str = [&](int i) -> Result<std::string> {
    if (lua_isnoneornil(L, i)) return std::string();
    if (lua_type(L, i) != LUA_TSTRING) return Error{"expect: argument " + std::to_string(i) + " must be a name pattern (string)"};
    return std::string(lua_tostring(L, i));
  };
  auto a = str(2), b = str(3), state = str(5);
  if (!a) return a.error();
  if (!b) return b.error();
  if (!state) return state.error();
  double value = 0.0;
  if (!lua_isnoneornil(L, 4)) {
    if (lua_type(L, 4) != LUA_TNUMBER || !std::isfinite(lua_tonumber(L, 4))) return Error{"expect: the limit must be a finite number"};
    value = lua_tonumber(L, 4);
  }
  if (Status s = hostOf(L).expect(lua_tostring(L, 1), a.value(), b.value(), value, state.value()); !s.ok()) return s.error();
  return 0;
}

}  // namespace

Status bindScenario(LuaState& lua, ScenarioHost& host) {
  const std::pair<const char*, lua_CFunction> fns[] = {
      {"sim_use_scene", guarded<&useScene>}, {"sim_set_scene", guarded<&setScene>},
      {"sim_start", guarded<&start>},        {"sim_key", guarded<&key>},
      {"sim_is_down", guarded<&isDown>},     {"sim_is_held", guarded<&isHeld>},
      {"sim_now", guarded<&now>},
      {"sim_state", guarded<&state>},        {"sim_robot", guarded<&robot>},
      {"sim_event_count", guarded<&eventCount>}, {"sim_events", guarded<&events>},
      {"sim_recorded", guarded<&recorded>},  {"sim_scene", guarded<&scene>},
      {"sim_log", guarded<&log>},            {"sim_traceback", coroutineTraceback},
      {"sim_expect", guarded<&expect>},       {"sim_food", guarded<&food>},
      {"sim_food_particles", guarded<&foodParticles>}};
  for (const auto& [name, f] : fns)
    if (Status s = lua.setFunction(name, f, &host); !s.ok()) return s;
  return {};
}

}  // namespace feedsim::lua
