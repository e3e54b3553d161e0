// The viewer's default keys and the scene's overrides.
#include "viewer/core/bindings.hpp"

#include <map>

#include "viewer/core/keyboard.hpp"

namespace feedsim::viewer {
namespace {

struct Default {
  const char* name;
  ActionKind kind;
  Key key;
  int code;
  const char* help;
};

std::vector<Default> defaults() {
  using namespace keycode;
  const ActionKind B = ActionKind::Button;
  return {
      {"eat", B, Key::Eat, 'E', "Eat: held = button held (hold-to-move); toggle mode: press to start or stop"},
      {"gather", B, Key::Gather, 'G', "Gather: go back, to the bottom, regroup"},
      {"record", B, Key::Record, 'R', "Record: plate centre, edge points, mouth"},
      {"jog+x", B, Key::JogPosX, Up, "jog +x (the scene's jog frame: tool or world)"},
      {"jog-x", B, Key::JogNegX, Down, "jog -x"},
      {"jog+y", B, Key::JogPosY, Left, "jog +y"},
      {"jog-y", B, Key::JogNegY, Right, "jog -y"},
      {"jog+z", B, Key::JogPosZ, PageUp, "jog +z"},
      {"jog-z", B, Key::JogNegZ, PageDown, "jog -z"},
      {"jog+rx", B, Key::JogPosRx, 'I', "turn about +x"},
      {"jog-rx", B, Key::JogNegRx, 'K', "turn about -x"},
      {"jog+ry", B, Key::JogPosRy, 'J', "turn about +y"},
      {"jog-ry", B, Key::JogNegRy, 'L', "turn about -y"},
      {"jog+rz", B, Key::JogPosRz, 'U', "turn about +z"},
      {"jog-rz", B, Key::JogNegRz, 'O', "turn about -z"},
      {"pause", ActionKind::Pause, Key::Eat, Space, "pause / resume the simulation"},
      {"step", ActionKind::Step, Key::Eat, 'N', "one control tick (10 ms), paused"},
      {"faster", ActionKind::Faster, Key::Eat, Equal, "twice the real-time factor"},
      {"slower", ActionKind::Slower, Key::Eat, Minus, "half the real-time factor"},
      {"camera_side", ActionKind::CameraSide, Key::Eat, '1', "side camera"},
      {"camera_top", ActionKind::CameraTop, Key::Eat, '2', "top camera (over the plate)"},
      {"camera_user", ActionKind::CameraUser, Key::Eat, '3', "user camera (from the head)"},
      {"reset_camera", ActionKind::ResetCamera, Key::Eat, 'C', "reset the camera"},
      {"contacts", ActionKind::Contacts, Key::Eat, 'F', "contact points and force arrows on / off"},
      {"help", ActionKind::Help, Key::Eat, 'H', "this help on / off"},
      {"quit", ActionKind::Quit, Key::Eat, Escape, "quit (writes --record, --trace)"},
  };
}

}  // namespace

Bindings::Bindings() {
  for (const Default& d : defaults()) bindings_.push_back({d.name, {d.kind, d.key}, d.code, d.help});
}

Result<Bindings> Bindings::make(const std::vector<std::pair<std::string, std::string>>& overrides, const std::string& source) {
  Bindings b;
  for (const auto& [name, key] : overrides) {
    const std::string field = source + ": viewer.keys." + name;
    Binding* target = nullptr;
    std::string names;
    for (Binding& x : b.bindings_) {
      if (x.name == name) target = &x;
      names += (names.empty() ? "" : ", ") + x.name;
    }
    if (!target) return Error{field + ": unknown action (actions: " + names + ")"};
    const auto code = keyCodeFromName(key);
    if (!code) return Error{field + ": unknown key '" + key + "' (keys are named A..Z, 0..9, Space, Up, PageUp, F1, KP8, ...: docs/viewer.md)"};
    target->code = *code;
  }
  std::map<int, const Binding*> used;
  for (const Binding& x : b.bindings_) {
    auto [it, fresh] = used.emplace(x.code, &x);
    if (!fresh)
      return Error{source + ": viewer.keys: key " + keyCodeName(x.code) + " is bound to both " + it->second->name + " and " + x.name};
  }
  return b;
}

std::optional<Action> Bindings::action(int code) const {
  for (const Binding& x : bindings_)
    if (x.code == code) return x.action;
  return std::nullopt;
}

}  // namespace feedsim::viewer
