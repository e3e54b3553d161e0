// Headless runs of the feeding mode: a scenario script (a simulated user in Lua, see
// docs/lua-api.md) or a key log (.keys) drives a Session as fast as the machine allows. Both
// give a RunResult (the report); the same scene, seed and keys give the same trace bytes, and a
// scenario run's key log (RunResult::keys) replays to the same trace.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "feedsim/keys.hpp"
#include "feedsim/scene.hpp"
#include "feedsim/session.hpp"

namespace feedsim {

struct RunOptions {
  std::string scene;                   // scene file; empty = the scenario's use_scene(), the key log's header, or the default scene
  std::optional<std::uint64_t> seed;   // overrides the scene's seed
  std::vector<SceneSetting> settings;  // applied after the scenario's set_scene() calls / the key log's "# set:" lines
  std::string trace_path;              // trace CSV to write; empty = none
  bool allow_io = false;               // the scenario is trusted: io, os, require from anywhere
  double max_time = 3600.0;            // s of simulated time a run may last before it is stopped as an error
  long long instruction_budget = 50'000'000;  // Lua instructions per call (per tick)
  // The user profile to start from instead of the file (replays: the key log's "# profile:"),
  // and whether recordings are saved to the file (replays: never).
  std::optional<UserProfile> initial_profile;
  bool write_profile = true;
  // Called about every simulated second with the session (progress display); may be empty.
  std::function<void(const Session&)> progress;
  // Called after every tick with the session; returning false ends the run there, as a scenario
  // that returned or a key log that ran out (benchmarks: time per sequencer state, a segment of
  // a long run). May be empty.
  std::function<bool(const Session&)> after_tick;
  WorldLog* world_log = nullptr;       // SessionOptions::world_log
  // Where a scenario's log() lines go ("[12.3 s] text"); the engine prints nothing itself, so
  // empty = dropped (`feedsim run` and `feedsim view` print them on stdout).
  std::function<void(const std::string&)> log;
};

// What a run did: the report's content.
struct RunResult {
  std::string source;                  // the scenario or key log
  std::string scene;                   // scene file used
  std::uint64_t seed = 0;              // seed used
  std::vector<SceneSetting> settings;  // every scene setting applied, in order
  double sim_time = 0.0;               // s of simulated time
  double wall_time = 0.0;              // s of wall-clock time the run took
  double setup_time = 0.0;             // s of it before the first tick (scenario, scene, model, food, sequencer)
  std::vector<SessionEvent> events;
  std::vector<std::string> states_visited;
  SessionRecord record;
  std::vector<std::string> errors;     // scenario and sequencer errors, with file:line; empty = success
  std::string trace_sha256;            // of the trace text (also when no trace file was written)
  KeyLog keys;                         // the key events delivered, with the header that replays them
  std::vector<ContactPairSummary> contacts;  // every pair that touched (contacts.hpp)
  std::vector<ContactEvent> contact_events;  // every begin and end
  std::vector<SafetyStop> safety_stops;
  bool has_food = false;               // the scene had food (food.volume_ml > 0)
  MealStats meal;                      // food fates, bites, regroupings (meal_recorder.hpp)
  struct Expectation {
    std::string name;                  // e.g. "no_contact(j2n6s300_link_*, head)"
    bool ok = false;
    std::string detail;                // what was found
  };
  std::vector<Expectation> expectations;  // declared by the scenario (expect.*), checked at the end
  int steps = 0;                       // steps completed ("end" events)
  int cycles = 0;                      // eating cycles completed (to_mouth ended)
  // No error and every expectation met.
  bool ok() const;
};

// The expectations a scenario can declare (expect.NAME in scripts/session/scenario.lua), each
// declared once here; what it takes and how it is checked is in run.cpp's table.
enum class ExpectKind {
  NoContact,             // no_contact(a, b): no pair matching (a, b) ever touched
  Contact,               // contact(a, b[, during]): some pair touched (in that state)
  MaxForce,              // max_force(a, b, N): the pairs' sensor-style force stayed at most N
  MaxPenetration,        // max_penetration(a, b, m)
  NoSafetyStop,          // no_safety_stop()
  SafetyStop,            // safety_stop(): at least one
  FoodDeliveredAtLeast,  // food_delivered_at_least(n): particles
  MaxSpilled,            // max_spilled(share) of the initial food
  MaxLeft,               // max_left(share)
  MinSuccessfulBites,    // min_successful_bites(share) of the bites attempted
};
struct ExpectKindDef {
  ExpectKind kind;
  const char* name;  // as scenarios spell it: "max_force"
  bool pair;         // takes two name patterns (a, b)
  bool limit;        // takes a number, shown in the expectation's name
};
// Every kind, in the order above.
const std::vector<ExpectKindDef>& expectKinds();

// Runs scenario script `path`. Errors before the simulation can start (scene, sequencer) and
// errors of the scenario itself all land in RunResult::errors: the caller always gets a report.
RunResult runScenario(const std::string& path, const RunOptions& options = {});
// Replays a key log: events at their times, then until the log's duration (its "# duration:"
// header) or, without one, until the arm rests after the last event. `source` names the log.
RunResult replayKeys(const KeyLog& log, const std::string& source, const RunOptions& options = {});
// The scene file a key log's "# scene:" header names, resolved from the log's folder (then the
// data folder); "" without the header. Without allow_io it must be a relative path without '..'
// that stays in one of those folders: "k.keys:2: # scene: '/x.lua': must be a relative path ...".
Result<std::string> keyLogScene(const KeyLog& log, const std::string& source, bool allow_io);
// A key log's "# set:" headers, parsed. Without allow_io a file they name stays confined: a
// scene's file field as in a scene, a user.profile (read unless the log has "# profile:") in the
// log's folder. Errors name the line: "k.keys:3: # set: user.profile '/x': must be a relative path ...".
Result<std::vector<SceneSetting>> keyLogSettings(const KeyLog& log, const std::string& source, bool allow_io);

}  // namespace feedsim
