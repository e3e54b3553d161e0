// The viewer without a window: keyboard events -> actions (bindings.hpp), the Session's buttons
// held while their keys are down, key-log playback, pause and single steps, and the pacing of
// control ticks (10 ms each) against the frames: real time times a factor with a fixed-tick
// accumulator, or a fixed number of ticks per frame (deterministic pictures). The window's key
// callback and the tests call the same keyboard(); the renderer reads session() and asks for
// the view requests (cameras, help, contacts).
#pragma once

#include <set>
#include <memory>
#include <optional>
#include <vector>

#include "viewer/core/bindings.hpp"
#include "viewer/core/live_session.hpp"

namespace feedsim::viewer {

struct Pacing {
  double speed = 1.0;       // simulated seconds per wall second in real-time mode, in [1/64, 64]
  int ticks_per_frame = 0;  // > 0: exactly this many ticks per frame (wall time ignored); 0: real time
  double max_lag = 0.1;     // wall s the real-time mode may fall behind (then it drops the rest): at most max_lag * speed / 10 ms ticks a frame
};

class ViewerCore {
 public:
  ViewerCore(std::unique_ptr<LiveSession> live, Bindings bindings, Pacing pacing);

  // A keyboard key (keyboard.hpp code) went down (true) or up (false). A Button key goes to
  // Session::key as is; the viewer's actions act on the press. Returns the action bound to
  // the key (nullopt: none). Auto-repeat is the caller's to drop.
  std::optional<Action> keyboard(int code, bool down);
  // One frame after `wall_dt` seconds of wall time: runs the ticks due (none while paused, plus
  // a requested single step), each after delivering the key-log events due. Returns the ticks run.
  int frame(double wall_dt);
  // Releases every key keyboard() saw go down and not up (the window lost the focus), through keyboard().
  void releaseAll();

  // The view requests (Help, ResetCamera, Camera*, Contacts) since the last call.
  std::vector<ActionKind> takeViewRequests();
  bool paused() const { return paused_; }
  double speed() const { return pacing_.speed; }
  const Pacing& pacing() const { return pacing_; }
  bool quitRequested() const { return quit_; }
  // Simulated seconds per wall second over about the last second (0 before a second has passed).
  double realTimeFactor() const { return rtf_; }
  // Key-log events not yet delivered.
  std::size_t playbackLeft() const { return live_->playback().size() - next_; }

  Session& session() { return live_->session(); }
  const Session& session() const { return live_->session(); }
  const LiveSession& live() const { return *live_; }
  const Bindings& bindings() const { return bindings_; }

 private:
  void tick();
  std::unique_ptr<LiveSession> live_;
  Bindings bindings_;
  Pacing pacing_;
  bool paused_ = false, quit_ = false;
  int steps_ = 0;            // single steps requested
  double lag_ = 0.0;         // simulated time owed (s)
  std::size_t next_ = 0;     // next playback event
  std::vector<ActionKind> requests_;
  std::set<int> down_;       // keyboard codes down now
  double rtf_ = 0.0, rtf_wall_ = 0.0, rtf_sim0_ = 0.0;
};

}  // namespace feedsim::viewer
