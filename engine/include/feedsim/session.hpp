// A feeding session: one scene in a physics world, the arm's controller, and the feeding-mode
// sequencer (Lua, scripts/feeding/mode.lua) driven by the three buttons and the jog keys. Each
// tick() is one control tick (10 ms): the key events queued since the last tick go to the
// sequencer, the sequencer runs its step coroutines, the controller moves the arm, and one
// trace row is written (the motion trace plus button_eat,button_gather,button_record). A Lua
// error stops the arm (it decelerates along its path within the acceleration limit and holds),
// is kept in errors(), and the sequencer is not called again. Deterministic: the same scene, seed and key events give the same trace bytes.
// Frames: world, z up; m, rad, s.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "feedsim/controller.hpp"
#include "feedsim/data_dir.hpp"
#include "feedsim/error.hpp"
#include "feedsim/food_state.hpp"
#include "feedsim/keys.hpp"
#include "feedsim/meal_recorder.hpp"
#include "feedsim/profile.hpp"
#include "feedsim/scene_model.hpp"
#include "feedsim/world_log.hpp"

namespace feedsim {

struct SessionOptions {
  std::uint64_t seed = 1;            // math.random's seed in the sequencer's Lua
  std::string entry = dataPath("scripts/feeding/mode.lua");  // the sequencer's entry script
  long long instruction_budget = 50'000'000;  // Lua instructions per sequencer call (per key event, per tick)
  std::string trace_path;            // trace CSV file to write; empty = none (the hash is kept anyway)
  // The user profile to start from instead of reading the scene's profile file (replays), and
  // whether recordings are saved to that file (replays never write it).
  std::optional<UserProfile> initial_profile;
  bool write_profile = true;
  // Records every change the session makes to its world, and every physics step, from when the
  // world is built (arm at home, food heaped) to the session's end (world_log.hpp; `feedsim
  // bench`'s floor). nullptr: nothing is recorded. Must outlive the session.
  WorldLog* world_log = nullptr;
};

// Something the sequencer reported: a step's start/pause/resume/end, a refusal, a recording...
struct SessionEvent {
  double t = 0.0;        // simulated time (s)
  std::string kind;      // "start", "pause", "resume", "end", "stopped", "interrupted", "refused", "skipped", "recorded", "fitted", "profile", "cleared", "via", "safety_stop", "retreat", "error"
  std::string detail;    // the step's name, or a message
};

// Steps completed ("end" events) and eating cycles completed (to_mouth ended) among `events`.
struct StepCounts {
  int steps = 0, cycles = 0;
};
StepCounts countSteps(const std::vector<SessionEvent>& events);

// What the user recorded (paper Section III.A); empty = not yet.
struct SessionRecord {
  std::optional<Eigen::Vector3d> mouth;         // mouth position (world, m)
  std::optional<Eigen::Vector3d> plate_centre;  // plate centre (world, m)
  std::optional<double> plate_radius;           // plate inner radius (m), from the circle fit
  int edge_points = 0;                          // inner-edge points recorded
};

// The safety monitor stopped the arm (SceneDef::safety).
struct SafetyStop {
  double t = 0.0;       // simulated time (s)
  std::string a, b;     // the pair (contacts.hpp names)
  double force_n = 0.0; // normal force then (N)
  std::string rule;     // "arm touches the head", "utensil presses the head", "utensil presses the mouth"
};

class Session {
 public:
  // Builds the world from `scene`, loads the user profile named by the scene (if any) and starts
  // the sequencer. Errors: the scene's, the profile's ("me.profile:3: ..."), the entry script's
  // ("scripts/feeding/mode.lua:12: ..."), the trace file's.
  static Result<std::unique_ptr<Session>> create(const SceneModel& scene, const SessionOptions& options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Queues a press (down) or release of `key` for the next tick, at time(). A press of a key
  // already down, or a release of a key that is up, is ignored (returns false).
  bool key(Key key, bool down);
  // One control tick (see the header comment).
  void tick();

  double time() const;                            // simulated time (s)
  bool isDown(Key key) const;                     // the key's state as the sequencer saw it
  bool isHeld(Key key) const;                     // as key() last set it, this tick's calls included (isDown sees them next tick)
  const std::vector<KeyEvent>& keyEvents() const; // every key event delivered, with its time
  const std::vector<SessionEvent>& events() const;
  // The sequencer's states in the order they were first entered ("idle", "to_plate", ...).
  const std::vector<std::string>& statesVisited() const;
  const std::string& state() const;               // the sequencer's state now
  const SessionRecord& record() const;
  const std::vector<std::string>& errors() const; // Lua errors ("scripts/feeding/x.lua:3: ..." + traceback)
  bool failed() const { return !errors().empty(); }
  // Speed of the active tip (m/s) over the last tick.
  double tipSpeed() const;
  // The arm has stopped: nothing moves (idle, or paused and slowed down, ArmController::atRest())
  // and the tip went slower than 0.1 mm/s over the last tick.
  bool atRest() const;
  // SHA-256 of the trace text written so far (64 hex digits).
  std::string traceSha256() const;
  // Flushes and closes the trace file (if any); error when writing failed.
  Status finish();

  // Contacts (PhysicsWorld::trackContacts, on for every session): begin/end events, per-pair
  // summaries, and which pairs touched in which sequencer state ({a, b, state}).
  const std::vector<ContactEvent>& contactEvents() const;
  std::vector<ContactPairSummary> contactSummaries() const;
  const std::set<std::tuple<std::string, std::string, std::string>>& contactStates() const;
  const std::vector<SafetyStop>& safetyStops() const;

  // The food (nullptr when the scene has none: food.volume_ml = 0) and the meal's numbers.
  const FoodState* food() const;
  const MealStats& meal() const;

  // The user profile the session started from; nullopt when the scene names none.
  const std::optional<UserProfile>& initialProfile() const;
  const SceneModel& scene() const;
  const ArmController& arm() const;
  const PhysicsWorld& world() const;
  // Records `message` as an error (a scenario script failed, say): as a sequencer error, the
  // arm decelerates and holds and the sequencer is not called again.
  void abort(const std::string& message);

  struct Impl;

 private:
  explicit Session(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace feedsim
