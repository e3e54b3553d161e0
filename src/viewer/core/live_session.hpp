// The viewer's session: a Session started the way `feedsim replay` starts one (scene, "# set:"
// settings, seed and "# profile:" of a key log being played, then the command line's), and the
// key log that replays it headless (`--record`): the same header fields, every key event the
// session took, and its duration.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "feedsim/error.hpp"
#include "feedsim/keys.hpp"
#include "feedsim/scene.hpp"
#include "feedsim/scene_model.hpp"
#include "feedsim/session.hpp"

namespace feedsim::viewer {

struct LiveOptions {
  std::string scene;                   // scene file; empty = the played key log's "# scene:", else the default scene
  std::vector<SceneSetting> settings;  // applied after the played key log's "# set:" lines
  std::optional<std::uint64_t> seed;   // overrides the scene's and the key log's seed
  bool allow_io = false;               // --allow-io: the scene's files may be anywhere (SceneLoadOptions)
  std::string trace_path;              // trace CSV to write; empty = none (the hash is kept anyway)
  std::optional<KeyLog> playback;      // key events to deliver at their times (a .keys file, a scenario's run)
  std::string playback_source;         // names the key log in errors; its folder resolves "# scene:"
};

class LiveSession {
 public:
  // Loads and compiles the scene and starts the Session. Errors: the scene's, a "# set:" line's
  // ("lunch.keys:4: ..."), the profile's, the sequencer's, a seed above 2^31-1.
  static Result<std::unique_ptr<LiveSession>> start(const LiveOptions& options);

  Session& session() { return *session_; }
  const Session& session() const { return *session_; }
  const SceneModel& scene() const { return scene_; }
  // The key events to play back, in order (empty without a key log).
  const std::vector<KeyEvent>& playback() const { return playback_; }
  // The session as a key log: the header (absolute scene path, seed, settings, starting profile),
  // every key event delivered so far, and the duration = the simulated time now.
  KeyLog recording() const;

 private:
  LiveSession() = default;
  SceneModel scene_;
  std::unique_ptr<Session> session_;
  std::vector<KeyEvent> playback_;
  KeyLog header_;
};

}  // namespace feedsim::viewer
