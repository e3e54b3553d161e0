// The scenario script's bindings (private to the engine): a simulated user's view of a run —
// the scene to use, the keys, the clock, the robot, the sequencer's state and events, what was
// recorded, and the scene's true geometry. scripts/session/scenario.lua builds the documented
// scenario API (press, hold, wait_event, ...) on these sim_* globals.
#pragma once

#include <cstdint>
#include <string>

#include "feedsim/error.hpp"
#include "feedsim/scene.hpp"
#include "feedsim/session.hpp"
#include "lua/lua_state.hpp"

namespace feedsim::lua {

class ScenarioHost {
 public:
  virtual ~ScenarioHost() = default;
  // Before start(): the scene file (scenario-relative, else project-relative) and settings.
  virtual Status useScene(const std::string& path) = 0;
  virtual Status setScene(const SceneSetting& setting) = 0;
  // Loads the scene and starts the session (once); returns the run's seed.
  virtual Result<std::uint64_t> start() = 0;
  virtual Session* session() = 0;  // null before start()
  virtual void log(const std::string& line) = 0;  // the scenario's log() output
  // An expectation to check at the end of the run: kind "no_contact", "contact", "max_force",
  // "max_penetration", "no_safety_stop", "safety_stop"; a, b name patterns; value a limit;
  // state a sequencer state ("" = any). Error for an unknown kind.
  virtual Status expect(const std::string& kind, const std::string& a, const std::string& b, double value,
                        const std::string& state) = 0;
};

// Registers the sim_* globals; `host` must outlive `lua`.
Status bindScenario(LuaState& lua, ScenarioHost& host);

}  // namespace feedsim::lua
