// Key logs (.keys): the user's button presses as a replayable script, one event a line:
//   TIME KEY ACTION      e.g.  "1.25 jog+z down"
// TIME is simulated time in seconds (a decimal number >= 0, exponent allowed, non-decreasing
// through the file); KEY is one of keyName()'s names (eat, gather, record, jog+x ... jog-rz);
// ACTION is `down` or `up`. Fields are separated by spaces or tabs; `#` starts a comment (whole
// line or after an event); blank lines are allowed. A key may not go down twice without an up,
// nor up while it is not down; keys still down at the end of the file are allowed.
// Header: a log written by the simulator starts with comment lines
//   # feedsim keys
//   # scene: assets/scenes/default.lua
//   # seed: 1
//   # set: user.mode = "toggle"       (scene settings the run used, in order; any number)
//   # duration: 42.5                   (simulated seconds the run lasted)
//   # profile: mouth.xyz = 0.045 0 1.155  (the user profile the run started from, a line each;
//                                         a lone "# profile:" for an empty one)
// `# scene: `, `# seed: `, `# set: `, `# duration: ` and `# profile:` lines among the comments before the
// first event are read into the log (seed: a non-negative integer; duration: a time >= 0);
// later comments are plain comments.
// Errors read "FILE:LINE: message", e.g. "lunch.keys:3: unknown key 'eta' (did you mean 'eat'?)".
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "feedsim/error.hpp"

namespace feedsim {

// The feeding-mode buttons (paper Section IV) and the 12 Cartesian jog directions.
enum class Key {
  Eat,
  Gather,
  Record,
  JogPosX, JogNegX, JogPosY, JogNegY, JogPosZ, JogNegZ,        // linear jogs (world axes)
  JogPosRx, JogNegRx, JogPosRy, JogNegRy, JogPosRz, JogNegRz,  // angular jogs (world axes)
};

// Every key in declaration order.
inline constexpr Key kAllKeys[] = {Key::Eat,      Key::Gather,   Key::Record,   Key::JogPosX,  Key::JogNegX,
                                   Key::JogPosY,  Key::JogNegY,  Key::JogPosZ,  Key::JogNegZ,  Key::JogPosRx,
                                   Key::JogNegRx, Key::JogPosRy, Key::JogNegRy, Key::JogPosRz, Key::JogNegRz};

// The key's name in .keys files: "eat", "gather", "record", "jog+x", "jog-x", ..., "jog-rz".
const char* keyName(Key key);
// The key named `name` (exact, case-sensitive), or nullopt.
std::optional<Key> keyFromName(std::string_view name);
// "unknown key 'eta' (did you mean 'eat'?)": the message for a name that is no key.
std::string unknownKeyMessage(std::string_view name);
// True for the 12 jog keys.
bool isJog(Key key);
// Unit twist of a jog key in the world frame: (vx, vy, vz, wx, wy, wz), one entry +-1 with the
// key's sign (jog-ry -> (0,0,0,0,-1,0)); zero for the non-jog keys.
Eigen::Matrix<double, 6, 1> jogDirection(Key key);

// One press or release.
struct KeyEvent {
  double t = 0.0;      // simulated time (s), >= 0
  Key key = Key::Eat;  // which key
  bool down = true;    // true = pressed, false = released
  int line = 0;        // 1-based source line it was read from (0 if not read); not compared by ==
  // Same time (==), key and action; `line` is provenance only and is ignored.
  bool operator==(const KeyEvent& o) const { return t == o.t && key == o.key && down == o.down; }
};

// A whole key log: events in file order plus the simulator's header, when present.
struct KeyLog {
  std::vector<KeyEvent> events;       // non-decreasing t
  std::optional<std::string> scene;   // "# scene: " header: scene file as written (one line, trimmed)
  int scene_line = 0;                 // its 1-based line (0 if not read); not compared by ==
  std::optional<std::uint64_t> seed;  // "# seed: " header
  std::vector<std::string> settings;  // "# set: " headers, as written ("FIELD = VALUE", trimmed)
  std::vector<int> setting_lines;     // their 1-based lines (0 if not read); not compared by ==
  std::optional<double> duration;     // "# duration: " header (s)
  std::optional<std::vector<std::string>> profile;  // "# profile:" headers: the starting user profile's lines
  // Same events (see KeyEvent::operator==), scene, seed, settings and duration.
  bool operator==(const KeyLog& o) const {
    return events == o.events && scene == o.scene && seed == o.seed && settings == o.settings && duration == o.duration &&
           profile == o.profile;
  }
};

// Longest line a key log may have (bytes, the newline not counted): longer lines are errors.
inline constexpr std::size_t kMaxKeyLineBytes = 64 * 1024;

// Parses .keys text; `source` names it in errors ("source:LINE: message").
Result<KeyLog> parseKeys(const std::string& text, const std::string& source);
// Reads and parses a .keys file; a missing/unreadable file is "PATH: cannot read key log".
Result<KeyLog> loadKeysFile(const std::string& path);
// Writes `log` as .keys text: "# feedsim keys", "# scene: ...", "# seed: ...", "# set: ..." and
// "# duration: ...", "# profile: ..." when set, then
// one "TIME KEY ACTION" line per event, times as shortest round-trip text, so that
// parseKeys(formatKeys(log)) == log bit for bit. Precondition: `log` is valid (what parseKeys
// accepts: finite non-decreasing times >= 0, no double press or stray release, scene a
// non-empty trimmed single line).
std::string formatKeys(const KeyLog& log);

}  // namespace feedsim
