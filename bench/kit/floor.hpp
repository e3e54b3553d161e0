// The floor (docs/performance.md): a timed run's world built again the same way (its scene,
// settings and seed: the arm at home, the food heaped and frozen) and its world log replayed
// into it: the same bodies, solver settings, steps and changes, and nothing but
// PhysicsWorld::step — no Lua, no controller, no food tracking, no contact reporting unless asked.
#pragma once

#include <memory>
#include <optional>

#include "feedsim/error.hpp"
#include "feedsim/food_state.hpp"
#include "feedsim/physics.hpp"
#include "feedsim/scene_model.hpp"
#include "kit/timed_run.hpp"

namespace feedsim::bench {

// A world as a session builds it: the scene in it (populateWorld) and its food (FoodState).
struct RunWorld {
  SceneModel scene;
  std::unique_ptr<PhysicsWorld> world;
  std::optional<FoodState> food;
};
// Builds the world a session of scene file `scene` with `settings` (and `seed`, when given)
// starts from; contact tracking as `track_contacts` says.
Result<std::unique_ptr<RunWorld>> buildWorld(const std::string& scene, const std::vector<SceneSetting>& settings,
                                             std::optional<int> seed, bool track_contacts);
// The world `run` started from (its scene, settings and seed).
Result<std::unique_ptr<RunWorld>> buildRunWorld(const RunResult& run, bool track_contacts);

struct FloorRun {
  PhaseTable phases;       // the replay's steps, wall and CPU time by the run's phases
  double wall_s = 0.0;     // wall time of the whole replay (s)
  double cpu_s = 0.0;      // CPU time of the whole replay (s)
  long long steps = 0;     // physics steps replayed
  bool identical = false;  // the world ended in the recorded world's state, bit for bit (worldDigest)
};
// Replays the whole of `run`'s log into a world built for it (buildRunWorld), timing each
// stretch of the run's phases (TimedRun::step_phases).
Result<FloorRun> replayFloor(const TimedRun& run, bool track_contacts);

}  // namespace feedsim::bench
