// What the viewer's keys do: the three buttons and the 12 jog keys (Session keys: held down =
// button held), and the viewer's own actions (pause, single step, quit, help, cameras, contact
// arrows, speed). Defaults below; a scene's viewer.keys table overrides them by action name
// (docs/viewer.md).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "feedsim/error.hpp"
#include "feedsim/keys.hpp"

namespace feedsim::viewer {

enum class ActionKind {
  Button,       // a Session key (Eat, Gather, Record, a jog): down and up go to Session::key
  Pause,        // pause / resume the simulation
  Step,         // one control tick (10 ms), pausing first
  Quit,
  Help,         // show / hide the key list
  ResetCamera,  // back to the scene's starting camera
  CameraSide, CameraTop, CameraUser,
  Contacts,     // show / hide contact points and force arrows
  Faster, Slower,  // double / halve the real-time factor
};

struct Action {
  ActionKind kind = ActionKind::Button;
  Key key = Key::Eat;  // the Session key, for Button
  bool operator==(const Action&) const = default;
};

// One action with its key.
struct Binding {
  std::string name;  // action name in scene files: "eat", "jog+x", "pause", "camera_top", ...
  Action action;
  int code = 0;      // keyboard code (keyboard.hpp)
  std::string help;  // one line for the on-screen help
};

class Bindings {
 public:
  // The defaults (docs/viewer.md).
  Bindings();
  // The defaults with `overrides` ({action name, key name}, a scene's viewer.keys) applied.
  // Errors name `source` and the field: "scene.lua: viewer.keys.eta: unknown action (actions:
  // eat, ...)", "... viewer.keys.eat: unknown key 'Ee' ...", "... viewer.keys: key E is bound
  // to both eat and gather".
  static Result<Bindings> make(const std::vector<std::pair<std::string, std::string>>& overrides, const std::string& source);
  // The action bound to keyboard code `code`, if any.
  std::optional<Action> action(int code) const;
  // Every binding, in the help's order.
  const std::vector<Binding>& all() const { return bindings_; }

 private:
  std::vector<Binding> bindings_;
};

}  // namespace feedsim::viewer
