// Headless runs: a scenario script or a key log driving a Session tick by tick.
#include "feedsim/run.hpp"

#include <chrono>
#include <filesystem>
#include <limits>
#include <sstream>

#include "feedsim/data_dir.hpp"
#include "feedsim/number_text.hpp"
#include "lua/lua_state.hpp"
#include "session/scenario_bindings.hpp"

namespace fs = std::filesystem;

namespace feedsim {
namespace {

constexpr double kSettleTime = 5.0;  // s the arm gets to come to rest after an error

// Everything one run holds; the scenario's ScenarioHost.
struct Runner final : lua::ScenarioHost {
  RunOptions options;
  RunResult result;
  std::string scene_path;  // resolved scene file
  std::string base_dir;    // folder scene paths are relative to (the scenario's or the key log's)
  std::vector<SceneSetting> settings;
  std::unique_ptr<Session> session_;
  bool started = false;
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();

  Status useScene(const std::string& path) override {
    if (started) return Error{"use_scene: the simulation has started: choose the scene before the first key or wait"};
    if (path.empty()) return Error{"use_scene: expected the scene file's path (got an empty string)"};
    if (!options.allow_io)
      if (Status s = checkConfinedPath(path, "use_scene", resolvePath(base_dir, path), {folder(), dataDir()}); !s.ok())
        return s;
    scene_path = resolvePath(base_dir, path);
    return {};
  }
  Status setScene(const SceneSetting& setting) override {
    if (started) return Error{"set_scene: the simulation has started: set scene fields before the first key or wait"};
    SceneSetting s = setting;
    if (Status e = confinedSetting(s, "set_scene"); !e.ok()) return e;
    // a profile named by a scenario is relative to the scenario's folder (a scene's, to the scene's)
    if (const auto* path = std::get_if<std::string>(&s.value); s.field == "user.profile" && path && !path->empty() &&
                                                                  !fs::path(*path).is_absolute())
      s.value = fs::absolute(fs::path(base_dir) / *path).lexically_normal().string();
    settings.push_back(s);
    return {};
  }
  std::string folder() const { return base_dir.empty() ? "." : base_dir; }
  // A user.profile or a file of the scene (arm.urdf, head.mesh, ...) set by a file we did not
  // write: confined unless --allow-io (the scene's files stay in its or the data folder: loadScene).
  Status confinedSetting(const SceneSetting& s, const std::string& what) const {
    if (options.allow_io) return {};
    return checkConfinedSetting(s.field, s.value, what + " " + s.field, folder());
  }
  // The scene file with `with` applied, its files confined unless --allow-io (the --set ones are the user's own).
  Result<SceneDef> loadScene(const std::vector<SceneSetting>& with) const {
    SceneLoadOptions o;
    o.allow_io = options.allow_io;
    for (const SceneSetting& s : options.settings) o.trusted_fields.push_back(s.field);
    return loadSceneFile(scene_path, with, o);
  }
  // A scene that fails only with the command line's settings (the last ones applied): the error
  // names those --set options.
  Error blameOptions(const Error& e) const {
    if (options.settings.empty()) return e;
    const std::vector<SceneSetting> own(settings.begin(), settings.end() - static_cast<std::ptrdiff_t>(options.settings.size()));
    if (!loadScene(own)) return e;
    std::string named;
    for (const SceneSetting& s : options.settings) named += (named.empty() ? "--set " : ", --set ") + formatSceneSetting(s);
    return Error{named + ": " + e.message};
  }
  Result<std::uint64_t> start() override {
    if (started) {
      if (!session_) return Error{"the simulation could not start"};
      return result.seed;
    }
    started = true;
    for (const SceneSetting& s : options.settings) settings.push_back(s);
    if (!options.scene.empty()) scene_path = options.scene;
    if (scene_path.empty()) scene_path = defaultScenePath();
    result.scene = displayPath(scene_path);
    result.settings = settings;
    auto def = loadScene(settings);
    if (!def) return blameOptions(def.error());
    if (options.seed) {
      if (*options.seed > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
        return Error{"seed " + std::to_string(*options.seed) + " is too large (at most " +
                     std::to_string(std::numeric_limits<int>::max()) + ")"};
      def->seed = static_cast<int>(*options.seed);
    }
    result.seed = static_cast<std::uint64_t>(def->seed);
    auto scene = compileScene(def.value());
    if (!scene) return scene.error();
    if (Status e = checkHomeClearance(scene.value()); !e.ok()) return e.error();
    SessionOptions so;
    so.seed = result.seed;
    so.trace_path = options.trace_path;
    so.instruction_budget = options.instruction_budget;
    so.initial_profile = options.initial_profile;
    so.write_profile = options.write_profile;
    so.world_log = options.world_log;
    auto s = Session::create(scene.value(), so);
    if (!s) return s.error();
    session_ = std::move(s.value());
    result.setup_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return result.seed;
  }
  Session* session() override { return session_.get(); }
  void log(const std::string& line) override {
    if (options.log) options.log(line);
  }

  struct Expect {
    const ExpectKindDef* def;
    std::string a, b, state;
    double value = 0.0;
  };
  std::vector<Expect> expects;
  Status expect(const std::string& kind, const std::string& a, const std::string& b, double value,
                const std::string& state) override {
    const ExpectKindDef* def = nullptr;
    for (const ExpectKindDef& k : expectKinds())
      if (kind == k.name) def = &k;
    if (!def) return Error{"expect: unknown expectation '" + kind + "'"};
    if (def->pair && (a.empty() || b.empty())) return Error{"expect." + kind + ": needs two name patterns"};
    expects.push_back({def, a, b, state, value});
    return {};
  }

  // The expectations against what the session recorded.
  void checkExpectations() {
    auto pairMatches = [](const Expect& e, const std::string& x, const std::string& y) {
      return (nameMatches(e.a, x) && nameMatches(e.b, y)) || (nameMatches(e.a, y) && nameMatches(e.b, x));
    };
    for (const Expect& e : expects) {
      RunResult::Expectation out;
      const ExpectKind kind = e.def->kind;
      const bool food_kind = kind == ExpectKind::FoodDeliveredAtLeast || kind == ExpectKind::MaxSpilled ||
                             kind == ExpectKind::MaxLeft || kind == ExpectKind::MinSuccessfulBites;
      out.name = std::string(e.def->name) + "(" + e.a + (e.b.empty() ? "" : ", " + e.b) +
                 (e.def->limit ? (e.def->pair ? ", " : "") + shortestNumber(e.value) : "") +
                 (e.state.empty() ? "" : ", during " + e.state) + ")";
      if (!session_) {
        out.detail = "the simulation did not start";
        result.expectations.push_back(out);
        continue;
      }
      if (food_kind) {
        const FoodCounts& f = session_->meal().food;
        if (!session_->food()) {
          out.detail = "the scene has no food";
        } else if (kind == ExpectKind::FoodDeliveredAtLeast) {
          out.ok = f.delivered >= e.value;
          out.detail = std::to_string(f.delivered) + " delivered";
        } else if (kind == ExpectKind::MinSuccessfulBites) {  // a share of the bites attempted
          const MealStats& m = session_->meal();
          const int n = m.successfulBites(), all = static_cast<int>(m.bites.size());
          const double share = all ? static_cast<double>(n) / all : 0.0;
          out.ok = all > 0 && share >= e.value;
          out.detail = std::to_string(n) + " of " + std::to_string(all) + " bites delivered (" + shortestNumber(share) + ")";
        } else {  // max_spilled, max_left: a share of the initial food
          const int n = kind == ExpectKind::MaxSpilled ? f.spilled : f.initial - f.delivered - f.spilled;
          const double share = f.initial ? static_cast<double>(n) / f.initial : 0.0;
          out.ok = share <= e.value;
          out.detail = std::to_string(n) + " of " + std::to_string(f.initial) + " (" + shortestNumber(share) + ")";
        }
        result.expectations.push_back(out);
        continue;
      }
      std::string found;
      double worst = 0.0;
      int n = 0;
      for (const ContactPairSummary& c : session_->contactSummaries()) {
        if (e.a.empty() || !pairMatches(e, c.a, c.b)) continue;
        ++n;
        const double v = kind == ExpectKind::MaxPenetration ? c.max_penetration_m : c.max_force_n;
        if (found.empty() || v > worst) {
          worst = v;
          found = c.a + " / " + c.b + " (" + std::to_string(c.count) + "x, max " + shortestNumber(c.max_force_n) + " N, " +
                  shortestNumber(c.max_penetration_m * 1000.0) + " mm)";
        }
      }
      if (kind == ExpectKind::NoContact) {
        out.ok = n == 0;
        out.detail = out.ok ? "none" : found;
      } else if (kind == ExpectKind::Contact) {
        if (e.state.empty()) {
          out.ok = n > 0;
          out.detail = out.ok ? found : "never touched";
        } else {
          for (const auto& [x, y, st] : session_->contactStates())
            if (st == e.state && pairMatches(e, x, y)) {
              out.ok = true;
              out.detail = x + " / " + y + " during " + st;
              break;
            }
          if (!out.ok) out.detail = n > 0 ? "touched, but not during " + e.state + ": " + found : "never touched";
        }
      } else if (kind == ExpectKind::MaxForce || kind == ExpectKind::MaxPenetration) {
        out.ok = worst <= e.value;
        out.detail = n == 0 ? "never touched" : found;
      } else {
        const auto& stops = session_->safetyStops();
        out.ok = kind == ExpectKind::NoSafetyStop ? stops.empty() : !stops.empty();
        out.detail = stops.empty() ? "none" : std::to_string(stops.size()) + ", first at " + shortestNumber(stops[0].t) +
                                                  " s: " + stops[0].rule + " (" + stops[0].a + " / " + stops[0].b + ")";
      }
      result.expectations.push_back(out);
    }
  }

  void error(const std::string& message) {
    if (session_)
      session_->abort(message);
    else
      result.errors.push_back(message);
  }

  long ticks = 0;
  // After each tick: the progress callback every 100 ticks, and after_tick; false: end the run.
  bool afterTick() {
    if (options.progress && ++ticks % 100 == 0) options.progress(*session_);
    return !options.after_tick || options.after_tick(*session_);
  }

  // After an error: ticks until the arm rests (at most kSettleTime).
  void settle() {
    if (!session_) return;
    const double end = session_->time() + kSettleTime;
    while (!session_->atRest() && session_->time() < end) session_->tick();
  }

  RunResult finish() {
    checkExpectations();
    if (session_) {
      if (Status s = session_->finish(); !s.ok()) session_->abort(s.error().message);
      result.sim_time = session_->time();
      result.events = session_->events();
      result.states_visited = session_->statesVisited();
      result.record = session_->record();
      for (const auto& e : session_->errors()) result.errors.push_back(e);
      result.trace_sha256 = session_->traceSha256();
      result.keys.events = session_->keyEvents();
      result.contacts = session_->contactSummaries();
      result.contact_events = session_->contactEvents();
      result.safety_stops = session_->safetyStops();
      result.has_food = session_->food() != nullptr;
      result.meal = session_->meal();
    }
    result.keys.scene = result.scene.empty() ? std::nullopt : std::optional<std::string>(result.scene);
    result.keys.seed = result.seed;
    for (const SceneSetting& s : result.settings) result.keys.settings.push_back(formatSceneSetting(s));
    result.keys.duration = result.sim_time;
    if (session_ && session_->initialProfile()) {
      // the starting profile, so that a replay starts from it whatever the file holds by then
      auto text = formatProfile(*session_->initialProfile(), "profile");
      if (text) {
        result.keys.profile.emplace();
        std::istringstream lines(text.value());
        for (std::string line; std::getline(lines, line);)
          if (!line.empty() && line[0] != '#') result.keys.profile->push_back(line);
      }
    }
    const StepCounts n = countSteps(result.events);
    result.steps = n.steps;
    result.cycles = n.cycles;
    result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return result;
  }
};

}  // namespace

const std::vector<ExpectKindDef>& expectKinds() {
  using K = ExpectKind;
  static const std::vector<ExpectKindDef> kinds = {
      {K::NoContact, "no_contact", true, false},
      {K::Contact, "contact", true, false},
      {K::MaxForce, "max_force", true, true},
      {K::MaxPenetration, "max_penetration", true, true},
      {K::NoSafetyStop, "no_safety_stop", false, false},
      {K::SafetyStop, "safety_stop", false, false},
      {K::FoodDeliveredAtLeast, "food_delivered_at_least", false, true},
      {K::MaxSpilled, "max_spilled", false, true},
      {K::MaxLeft, "max_left", false, true},
      {K::MinSuccessfulBites, "min_successful_bites", false, true},
  };
  return kinds;
}

bool RunResult::ok() const {
  for (const Expectation& e : expectations)
    if (!e.ok) return false;
  return errors.empty();
}

RunResult runScenario(const std::string& path, const RunOptions& options) {
  Runner r;
  r.options = options;
  r.result.source = path;
  r.base_dir = fs::path(path).parent_path().string();
  lua::SandboxOptions sandbox;
  sandbox.seed = options.seed.value_or(0);
  sandbox.allow_io = options.allow_io;
  sandbox.instruction_budget = options.instruction_budget;
  lua::LuaState lua(sandbox);
  lua_State* L = lua.L();
  int api = LUA_NOREF;
  auto setup = [&]() -> Status {
    if (Status s = lua::bindScenario(lua, r); !s.ok()) return s;
    const std::string prelude = dataPath("scripts/session/scenario.lua");
    lua.addApiChunk(prelude);
    if (Status s = lua.runFile(prelude, 1); !s.ok()) return s;
    if (lua_type(L, -1) != LUA_TTABLE) return Error{prelude + ": must return a table"};
    api = luaL_ref(L, LUA_REGISTRYINDEX);
    // api.begin(chunk): the scenario's main chunk becomes the coroutine api.step() resumes.
    lua_rawgeti(L, LUA_REGISTRYINDEX, api);
    lua_getfield(L, -1, "begin");
    lua_remove(L, -2);
    if (Status s = lua.loadFile(path); !s.ok()) {
      lua_pop(L, 1);
      return s;
    }
    return lua.call(1, 0);
  };
  if (Status s = setup(); !s.ok()) {
    r.result.errors.push_back(s.error().message);
    return r.finish();
  }
  // One resume of the scenario per tick, before the session's tick; it ends when the scenario returns.
  for (;;) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, api);
    lua_getfield(L, -1, "step");
    lua_remove(L, -2);
    if (Status s = lua.call(0, 1); !s.ok()) {
      r.error(s.error().message);
      break;
    }
    const bool done = lua_toboolean(L, -1);
    lua_pop(L, 1);
    if (!r.started) {
      if (auto seed = r.start(); !seed) {
        r.result.errors.push_back(seed.error().message);
        break;
      }
    }
    if (!r.session_) break;
    if (done || r.session_->failed()) break;
    if (r.session_->time() >= options.max_time) {
      r.error(path + ": the scenario did not end within " + std::to_string(options.max_time) + " s of simulated time");
      break;
    }
    r.session_->tick();
    if (!r.afterTick()) break;
  }
  if (r.session_ && r.session_->failed()) r.settle();
  return r.finish();
}

Result<std::string> keyLogScene(const KeyLog& log, const std::string& source, bool allow_io) {
  if (!log.scene) return std::string();
  const std::string dir = fs::path(source).parent_path().string();
  const std::string path = resolvePath(dir, *log.scene);
  if (allow_io) return path;
  if (Status bad = checkConfinedPath(*log.scene, "# scene:", path, {dir.empty() ? "." : dir, dataDir()}); !bad.ok())
    return Error{source + (log.scene_line > 0 ? ":" + std::to_string(log.scene_line) : "") + ": " + bad.error().message +
                 " (or name the scene with --scene)"};
  return path;
}

Result<std::vector<SceneSetting>> keyLogSettings(const KeyLog& log, const std::string& source, bool allow_io) {
  const std::string folder = fs::path(source).parent_path().string();
  std::vector<SceneSetting> out;
  for (std::size_t i = 0; i < log.settings.size(); ++i) {
    auto s = parseSceneSetting(log.settings[i]);
    Status bad = !s ? Status(s.error()) : Status();
    // with a "# profile:" header the profile file is not read
    if (bad.ok() && !allow_io && !(log.profile && s->field == "user.profile"))
      bad = checkConfinedSetting(s->field, s->value, "# set: " + s->field, folder);
    if (!bad.ok()) {
      const int line = i < log.setting_lines.size() ? log.setting_lines[i] : 0;
      return Error{source + (line > 0 ? ":" + std::to_string(line) : "") + ": " + bad.error().message};
    }
    out.push_back(s.value());
  }
  return out;
}

RunResult replayKeys(const KeyLog& log, const std::string& source, const RunOptions& options) {
  Runner r;
  r.options = options;
  r.result.source = source;
  r.base_dir = fs::path(source).parent_path().string();
  if (options.scene.empty()) {  // --scene, the user's own choice, replaces the header unchecked
    auto scene = keyLogScene(log, source, options.allow_io);
    if (!scene) {
      r.result.errors.push_back(scene.error().message);
      return r.finish();
    }
    r.scene_path = scene.value();
  }
  auto settings = keyLogSettings(log, source, options.allow_io);
  if (!settings) {
    r.result.errors.push_back(settings.error().message);
    return r.finish();
  }
  r.settings = std::move(settings.value());
  RunOptions opts = options;
  if (!opts.seed && log.seed) opts.seed = log.seed;
  opts.write_profile = false;  // a replay never changes the user's files
  if (log.profile && !opts.initial_profile) {
    std::string text;
    for (const std::string& line : *log.profile) text += line + "\n";
    auto p = parseProfile(text, source + " (# profile:)");
    if (!p) {
      r.result.errors.push_back(p.error().message);
      return r.finish();
    }
    opts.initial_profile = p.value();
  }
  r.options = opts;
  if (auto seed = r.start(); !seed) {
    r.result.errors.push_back(seed.error().message);
    return r.finish();
  }
  Session& s = *r.session_;
  std::size_t next = 0;
  const auto& ev = log.events;
  const double last = ev.empty() ? 0.0 : ev.back().t;
  double still_since = -1.0;  // without a duration: the replay ends after kRestTime of the arm holding still
  constexpr double kRestTime = 0.5;
  for (;;) {
    const bool keys_left = next < ev.size();
    const bool still = s.atRest();
    still_since = still ? (still_since < 0.0 ? s.time() : still_since) : -1.0;
    if (log.duration) {
      if (s.time() >= *log.duration) break;
    } else if (!keys_left && s.time() >= last && still_since >= 0.0 && s.time() - still_since >= kRestTime) {
      break;
    }
    if (s.failed()) break;
    if (s.time() >= opts.max_time) {
      r.error(source + ": the replay did not end within " + std::to_string(opts.max_time) + " s of simulated time");
      break;
    }
    for (; next < ev.size() && ev[next].t <= s.time(); ++next) s.key(ev[next].key, ev[next].down);
    s.tick();
    if (!r.afterTick()) break;
  }
  if (s.failed()) r.settle();
  return r.finish();
}

}  // namespace feedsim
