// The sequencer's host bindings (private to the engine): what the feeding mode's Lua needs
// besides the arm (scripts/feeding/host.lua gathers them): events, the clock, its state, the
// scene's user settings, the recorded points (saved to the user profile), and the plate
// geometry helpers (circle fit, scoop heading, plate bottom, regroup direction).
#pragma once

#include <string>

#include <Eigen/Core>

#include "feedsim/error.hpp"
#include "feedsim/profile.hpp"
#include "feedsim/scene.hpp"
#include "feedsim/session.hpp"
#include "lua/lua_state.hpp"

namespace feedsim::lua {

// What the bindings call; the Session implements it.
class FeedingHost {
 public:
  virtual ~FeedingHost() = default;
  virtual void emit(const std::string& kind, const std::string& detail) = 0;  // one SessionEvent now
  virtual double now() const = 0;                                            // simulated time (s)
  virtual void setState(const std::string& state) = 0;                       // the sequencer's state
  virtual const SceneDef& sceneDef() const = 0;                              // user settings, table
  virtual Eigen::Vector3d armBase() const = 0;                               // arm base (world, m)
  virtual const UserProfile& profile() const = 0;                            // loaded at start
  // The recorded points changed: keep them, and save the profile (when the scene names one).
  virtual Status setRecord(const SessionRecord& record, const UserProfile& profile) = 0;
};

// Registers the feeding_* globals; `host` must outlive `lua`.
Status bindFeeding(LuaState& lua, FeedingHost& host);

}  // namespace feedsim::lua
