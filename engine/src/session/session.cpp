// The Session: world + controller + the Lua sequencer, one control tick at a time.
#include "feedsim/session.hpp"

#include <array>
#include <filesystem>

#include "feedsim/arm_interface.hpp"
#include "feedsim/meal_recorder.hpp"
#include "feedsim/number_text.hpp"
#include "feedsim/profile.hpp"
#include "feedsim/safety_monitor.hpp"
#include "feedsim/trace_recorder.hpp"
#include "session/arm_bindings.hpp"
#include "session/feeding_bindings.hpp"
#include "lua/lua_state.hpp"

namespace fs = std::filesystem;

namespace feedsim {

constexpr std::size_t kKeyCount = std::size(kAllKeys);

StepCounts countSteps(const std::vector<SessionEvent>& events) {
  StepCounts n;
  for (const SessionEvent& e : events)
    if (e.kind == "end") {
      ++n.steps;
      n.cycles += e.detail == "to_mouth";
    }
  return n;
}

struct Session::Impl final : lua::FeedingHost {
  SceneModel scene;
  SessionOptions options;
  std::unique_ptr<PhysicsWorld> world;
  SceneBodies bodies;
  std::unique_ptr<ArmController> controller;
  std::unique_ptr<SimArm> arm;
  std::unique_ptr<lua::LuaState> lua;
  int mode_ref = LUA_NOREF;  // registry reference of the table mode.lua returned
  bool dead = false;         // the sequencer failed: it is not called again
  std::string profile_path;  // resolved; empty = none
  UserProfile user_profile;
  std::optional<UserProfile> initial_profile;  // as the session started (when the scene names a profile)
  SessionRecord recorded;
  std::vector<SessionEvent> events;
  std::vector<std::string> visited;
  std::string state = "idle";
  std::vector<std::string> errors;
  std::array<bool, kKeyCount> down{};     // as delivered to the sequencer
  std::array<bool, kKeyCount> queued{};   // as it will be after the pending events
  std::vector<KeyEvent> pending, delivered;
  std::unique_ptr<TraceRecorder> trace;
  Eigen::Vector3d last_tip = Eigen::Vector3d::Zero();
  double speed = 0.0;
  std::optional<SafetyMonitor> monitor;
  std::set<std::tuple<std::string, std::string, std::string>> contact_states;
  std::vector<SafetyStop> safety_stops;
  std::optional<FoodState> food;
  int spoon_tip = -1;  // link index of the spoon_tip frame
  std::optional<MealRecorder> meal;

  // After a tick: the food's fates, deliveries and sleeping, and what the meal makes of them.
  void watchFood() {
    if (!food) return;
    FoodView view;
    view.T_world_spoon_tip = world->linkPose(bodies.robot, spoon_tip);
    view.mouth = scene.def.mouthPose().translation();
    for (int l = 0; l < static_cast<int>(scene.arm.links.size()); ++l) {
      FoodView::Link link;
      if (!world->linkAabb(bodies.robot, l, link.min, link.max)) continue;
      link.boxes = world->linkBoxes(bodies.robot, l);
      view.links.push_back(std::move(link));
    }
    const int delivered_now = food->update(*world, view, controller->def().control_dt);
    meal->food(controller->time(), delivered_now, view.T_world_spoon_tip.translation(), food->counts());
  }

  static bool headIsA(const Contact& c) { return nameMatches("head", c.a); }

  // After a safety stop: back off kRetreat along `away` (unit, world) at kRetreatSpeed and hold
  // there, so the arm does not stay pressed on the user; refused (out of reach) it just holds.
  void retreat(const Eigen::Vector3d& away) {
    constexpr double kRetreat = 0.01, kRetreatSpeed = 0.02;  // m, m/s
    if (!(away.norm() > 0.5)) return;
    Eigen::Isometry3d goal = controller->tipPose();
    goal.translation() += away.normalized() * kRetreat;
    auto m = controller->planMove("retreat", goal, kRetreatSpeed);
    controller->resume();
    if (m && !controller->run({m.value()})) emit("retreat", "1 cm away from the user");
  }

  // After a tick: which pairs touched in which state, and the safety monitor's judgement of
  // every physics step of the tick (each pair at its largest sensor-style force). The arm
  // already braked in the step of the violation (the controller's step watch). Returns the
  // tick's pairs at their peaks.
  std::vector<Contact> watchContacts() {
    std::vector<Contact> peaks = world->takeContactPeaks();
    for (const Contact& c : peaks) contact_states.insert({c.a, c.b, state});
    for (const SafetyViolation& v : monitor->judge(peaks)) {
      const Contact& c = v.contact;
      safety_stops.push_back({controller->time(), c.a, c.b, c.force, v.rule});
      const std::string detail = v.rule + ": " + c.a + " / " + c.b + " (" + shortestNumber(c.force) + " N)";
      emit("safety_stop", detail);
      controller->stop("safety stop: " + detail);
      controller->commandTwist({}, TwistFrame::World);
      // the sequencer ends the running step as stopped and drops its jog keys (they must be
      // pressed again)
      callMode("safety_stop", 1, [&](lua_State* L) { lua_pushstring(L, detail.c_str()); }, true);
      retreat(headIsA(c) ? Eigen::Vector3d(-c.normal) : c.normal);
    }
    return peaks;
  }

  // FeedingHost
  void emit(const std::string& kind, const std::string& detail) override {
    events.push_back({controller->time(), kind, detail});
    meal->event(events.back().t, kind, detail);
  }
  double now() const override { return controller->time(); }
  void setState(const std::string& s) override {
    state = s;
    for (const auto& v : visited)
      if (v == s) return;
    visited.push_back(s);
  }
  const SceneDef& sceneDef() const override { return scene.def; }
  Eigen::Vector3d armBase() const override { return scene.def.arm.mount.xyz; }
  const UserProfile& profile() const override { return user_profile; }
  Status setRecord(const SessionRecord& r, const UserProfile& p) override {
    recorded = r;
    if (profile_path.empty() || p == user_profile) return std::nullopt;
    user_profile = p;
    if (!options.write_profile) return std::nullopt;
    return saveProfile(profile_path, p);
  }

  // An error: kept, reported as an event, and the arm decelerates along its path (as a paused
  // step does) and holds; the sequencer is not called again.
  void fail(const std::string& message) {
    errors.push_back(message);
    emit("error", message.substr(0, message.find('\n')));
    controller->pause();
    controller->commandTwist({}, TwistFrame::World);
    dead = true;
  }

  // Calls mode[fn](args pushed by `push`) with the budget; a Lua error stops the arm.
  // `optional`: a function the entry table may leave out (then nothing is called).
  template <typename Push>
  void callMode(const char* fn, int nargs, Push push, bool optional = false) {
    if (dead) return;
    lua_State* L = lua->L();
    lua_rawgeti(L, LUA_REGISTRYINDEX, mode_ref);
    lua_pushstring(L, fn);
    const bool present = lua_rawget(L, -2) == LUA_TFUNCTION;
    lua_remove(L, -2);
    if (optional && !present) {
      lua_pop(L, 1);
      return;
    }
    push(L);
    if (Status s = lua->call(nargs, 0)) fail(s->message);
  }

  void writeRow() {
    std::vector<std::string> buttons;
    for (Key k : {Key::Eat, Key::Gather, Key::Record}) buttons.push_back(down[static_cast<std::size_t>(k)] ? "1" : "0");
    trace->write(controller->traceRow(), buttons);
  }
};

Session::Session(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Session::~Session() = default;

Result<std::unique_ptr<Session>> Session::create(const SceneModel& scene, const SessionOptions& options) {
  auto impl = std::make_unique<Impl>();
  Impl& s = *impl;
  s.scene = scene;
  s.options = options;
  s.world = std::make_unique<PhysicsWorld>(physicsDef(s.scene.def));
  s.world->trackContacts(true);
  auto bodies = populateWorld(s.scene, *s.world);
  if (!bodies) return bodies.error();
  s.bodies = bodies.value();
  s.controller = std::make_unique<ArmController>(*s.world, s.bodies.robot, s.scene.arm, s.scene.def.arm.mount.transform(),
                                                 controllerDef(s.scene.def));
  s.arm = std::make_unique<SimArm>(*s.controller);
  MealRecorderDef meal;
  for (const Link& l : s.scene.arm.links) meal.robot_links.insert(l.name);
  meal.mouth = s.scene.def.mouthPose().translation();
  meal.mouth_reach = s.scene.def.food.mouth_reach;
  meal.control_dt = s.controller->def().control_dt;
  s.meal.emplace(std::move(meal));
  std::set<std::string> arm_links;  // the robot's links that are not utensils
  for (const Link& l : s.scene.arm.links)
    if (l.name != "spoon" && l.name != "pusher") arm_links.insert(l.name);
  s.monitor.emplace(s.scene.def.safety, std::move(arm_links));
  s.controller->setStepWatch([&s] {  // brake in the step a rule is broken; watchContacts() reports it
    for (const Contact& c : s.world->contacts())
      if (s.monitor->breaksAnew(c)) return true;
    return false;
  });
  s.last_tip = s.controller->tipPose().translation();
  s.spoon_tip = s.scene.arm.linkIndex("spoon_tip");
  if (foodParticleCount(s.scene.def.food) > 0) {
    if (s.spoon_tip < 0) return fail(s.scene.def.source, "food needs the arm's spoon_tip link (the arm has none)");
    s.food.emplace(s.scene.def.food, s.scene.def.plate.shape, s.scene.def.plate.pose.transform(), s.scene.def.seed, *s.world);
    s.meal->setFood(s.food->counts(), [&s] { return s.food->centralShare(*s.world); });
  }
  if (options.world_log) s.world->setLog(options.world_log);  // from the built world on

  const std::string& file = s.scene.def.user.profile;
  if (!file.empty()) {
    s.profile_path = fs::path(file).is_absolute() ? file : (fs::path(s.scene.def.dir) / file).lexically_normal().string();
    if (options.initial_profile) {
      s.user_profile = *options.initial_profile;
    } else {
      auto p = loadProfile(s.profile_path);
      if (!p) return p.error();
      s.user_profile = p.value();
    }
    s.initial_profile = s.user_profile;
  }

  lua::SandboxOptions sandbox;
  sandbox.seed = options.seed;
  sandbox.instruction_budget = options.instruction_budget;
  s.lua = std::make_unique<lua::LuaState>(sandbox);
  if (Status e = lua::bindArm(*s.lua, *s.arm)) return *e;
  if (Status e = lua::bindFeeding(*s.lua, s)) return *e;
  if (Status e = s.lua->runFile(options.entry, 1)) return *e;
  lua_State* L = s.lua->L();
  if (lua_type(L, -1) != LUA_TTABLE) {
    lua_pop(L, 1);
    return fail(options.entry, "must return a table with functions key(name, down) and tick()");
  }
  for (const char* fn : {"key", "tick"}) {
    lua_pushstring(L, fn);
    const bool ok = lua_rawget(L, -2) == LUA_TFUNCTION;
    lua_pop(L, 1);
    if (!ok) {
      lua_pop(L, 1);
      return fail(options.entry, std::string("the returned table has no function '") + fn + "'");
    }
  }
  s.mode_ref = luaL_ref(L, LUA_REGISTRYINDEX);
  if (s.mode_ref == LUA_REFNIL || s.mode_ref == LUA_NOREF) return fail(options.entry, "cannot keep the returned table");

  auto trace = TraceRecorder::open(options.trace_path, s.scene.arm.nq, {"button_eat", "button_gather", "button_record"});
  if (!trace) return trace.error();
  s.trace = std::move(trace).value();
  if (s.visited.empty()) s.setState(s.state);
  return std::unique_ptr<Session>(new Session(std::move(impl)));
}

bool Session::key(Key key, bool down) {
  bool& q = impl_->queued[static_cast<std::size_t>(key)];
  if (q == down) return false;
  q = down;
  impl_->pending.push_back(KeyEvent{impl_->controller->time(), key, down, 0});
  return true;
}

void Session::tick() {
  Impl& s = *impl_;
  for (const KeyEvent& e : s.pending) {
    s.down[static_cast<std::size_t>(e.key)] = e.down;
    s.meal->key(e);
    s.delivered.push_back(e);
    s.callMode("key", 2, [&](lua_State* L) {
      lua_pushstring(L, keyName(e.key));
      lua_pushboolean(L, e.down);
    });
  }
  s.pending.clear();
  s.callMode("tick", 0, [](lua_State*) {});
  s.controller->tick();
  const std::vector<Contact> peaks = s.watchContacts();
  s.watchFood();
  s.meal->tick(s.controller->time(), peaks);
  const Eigen::Vector3d tip = s.controller->tipPose().translation();
  s.speed = (tip - s.last_tip).norm() / s.controller->def().control_dt;
  s.last_tip = tip;
  s.writeRow();
}

double Session::time() const { return impl_->controller->time(); }
bool Session::isDown(Key key) const { return impl_->down[static_cast<std::size_t>(key)]; }
const std::vector<KeyEvent>& Session::keyEvents() const { return impl_->delivered; }
const std::vector<SessionEvent>& Session::events() const { return impl_->events; }
const std::vector<std::string>& Session::statesVisited() const { return impl_->visited; }
const std::string& Session::state() const { return impl_->state; }
const SessionRecord& Session::record() const { return impl_->recorded; }
const std::vector<std::string>& Session::errors() const { return impl_->errors; }
double Session::tipSpeed() const { return impl_->speed; }
bool Session::atRest() const { return impl_->controller->atRest() && impl_->speed < 1e-4; }
const SceneModel& Session::scene() const { return impl_->scene; }
const ArmController& Session::arm() const { return *impl_->controller; }
const PhysicsWorld& Session::world() const { return *impl_->world; }
const FoodState* Session::food() const { return impl_->food ? &*impl_->food : nullptr; }
const MealStats& Session::meal() const { return impl_->meal->stats(); }
const std::optional<UserProfile>& Session::initialProfile() const { return impl_->initial_profile; }
const std::vector<ContactEvent>& Session::contactEvents() const { return impl_->world->contactEvents(); }
std::vector<ContactPairSummary> Session::contactSummaries() const { return impl_->world->contactSummaries(); }
const std::set<std::tuple<std::string, std::string, std::string>>& Session::contactStates() const {
  return impl_->contact_states;
}
const std::vector<SafetyStop>& Session::safetyStops() const { return impl_->safety_stops; }

std::string Session::traceSha256() const { return impl_->trace->sha256(); }

void Session::abort(const std::string& message) { impl_->fail(message); }

Status Session::finish() { return impl_->trace->finish(); }

}  // namespace feedsim
