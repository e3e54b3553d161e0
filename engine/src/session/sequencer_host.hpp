// The feeding-mode sequencer's host (private to the session layer): the sandboxed Lua state that
// runs the entry script (scripts/feeding/mode.lua) and keeps the table it returned, the calls
// into that table (each key event, each tick, a safety stop), each with the instruction budget,
// and what the sequencer reports back through its bindings (lua::FeedingHost): events, its state
// and the states visited, the recorded points, the user profile (loaded at the start, saved when
// a recording changes it). A Lua error is kept, reported as an "error" event, brings the arm to
// rest along its path, and the sequencer is not called again.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "feedsim/arm_interface.hpp"
#include "feedsim/keys.hpp"
#include "feedsim/session.hpp"
#include "session/feeding_bindings.hpp"

namespace feedsim {

class SequencerHost final : public lua::FeedingHost {
 public:
  // What the host asks of its session: the simulated time (s), and who hears each event after
  // it is kept (the meal counts bites from them; may be empty).
  struct Links {
    std::function<double()> clock;
    std::function<void(const SessionEvent&)> on_event;
  };

  // Loads the user profile the scene names (options.initial_profile instead, when set), starts
  // the sandbox (options.seed, options.instruction_budget) with the arm's and the feeding
  // bindings, and runs options.entry, which must return a table with functions key(name, down)
  // and tick(). `scene` and `arm` must outlive the host. Errors: the profile's ("me.profile:3:
  // ..."), the entry script's ("mode.lua:12: ..."), "ENTRY: must return a table ...".
  static Result<std::unique_ptr<SequencerHost>> create(const SceneDef& scene, const SessionOptions& options,
                                                       ArmInterface& arm, Links links);
  ~SequencerHost() override;
  SequencerHost(const SequencerHost&) = delete;
  SequencerHost& operator=(const SequencerHost&) = delete;

  void key(Key key, bool down);                // mode.key(name, down)
  void tick();                                 // mode.tick()
  void safetyStop(const std::string& detail);  // mode.safety_stop(detail), when the table has it
  // Keeps `message` as an error, reports its first line as an "error" event, and the arm
  // decelerates along its path (as a paused step does) and holds; no call reaches Lua again.
  void fail(const std::string& message);

  const std::vector<SessionEvent>& events() const { return events_; }
  const std::vector<std::string>& visited() const { return visited_; }  // states in first-entered order
  const std::string& state() const { return state_; }                   // the sequencer's state now
  const SessionRecord& record() const { return recorded_; }
  const std::vector<std::string>& errors() const { return errors_; }    // Lua errors, with traceback
  bool failed() const { return dead_; }                                 // after fail(): nothing is called
  // The user profile as the session started; nullopt when the scene names none.
  const std::optional<UserProfile>& initialProfile() const { return initial_profile_; }

  // lua::FeedingHost
  void emit(const std::string& kind, const std::string& detail) override;
  double now() const override { return links_.clock(); }
  void setState(const std::string& s) override;
  const SceneDef& sceneDef() const override { return scene_; }
  Eigen::Vector3d armBase() const override { return scene_.arm.mount.xyz; }
  const UserProfile& profile() const override { return user_profile_; }
  Status setRecord(const SessionRecord& r, const UserProfile& p) override;

 private:
  SequencerHost(const SceneDef& scene, ArmInterface& arm, Links links);
  Status loadUserProfile(const SessionOptions& options);
  Status start(const SessionOptions& options);
  // Calls mode[fn] with `nargs` arguments pushed by `push`, within the budget; a Lua error
  // fail()s. `optional`: the table may leave `fn` out (then nothing is called).
  template <typename Push>
  void call(const char* fn, int nargs, Push push, bool optional = false);

  const SceneDef& scene_;
  ArmInterface& arm_;
  Links links_;
  bool write_profile_ = true;
  std::string profile_path_;  // resolved; empty = none
  UserProfile user_profile_;
  std::optional<UserProfile> initial_profile_;
  SessionRecord recorded_;
  std::vector<SessionEvent> events_;
  std::vector<std::string> visited_;
  std::string state_ = "idle";
  std::vector<std::string> errors_;
  bool dead_ = false;         // the sequencer failed: it is not called again
  int mode_ref_ = LUA_NOREF;  // registry reference of the table the entry script returned
  std::unique_ptr<lua::LuaState> lua_;  // last: closed first, while what its bindings reach still lives
};

}  // namespace feedsim
