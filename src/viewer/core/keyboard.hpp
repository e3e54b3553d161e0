// Keyboard keys as the viewer names them, independent of the window toolkit: a key is an int
// code equal to GLFW's key code (letters and digits are their ASCII upper-case code, Space 32,
// Escape 256, ...; the GLFW glue checks the values at compile time), and has one name used in
// scene files ("E", "Space", "PageUp", "F1", "KP8").
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace feedsim::viewer {

namespace keycode {
inline constexpr int Space = 32, Apostrophe = 39, Comma = 44, Minus = 45, Period = 46, Slash = 47, Semicolon = 59,
                     Equal = 61, LeftBracket = 91, Backslash = 92, RightBracket = 93, Grave = 96;
inline constexpr int Escape = 256, Enter = 257, Tab = 258, Backspace = 259, Insert = 260, Delete = 261, Right = 262,
                     Left = 263, Down = 264, Up = 265, PageUp = 266, PageDown = 267, Home = 268, End = 269;
inline constexpr int F1 = 290;       // F1 .. F12 = 290 .. 301
inline constexpr int KP0 = 320;      // keypad 0 .. 9 = 320 .. 329
inline constexpr int KPSubtract = 333, KPAdd = 334;
}  // namespace keycode

// The code of the key named `name` ("E", "e", "Space", "PageUp", "F5", "KP8"; case-insensitive), or nullopt.
std::optional<int> keyCodeFromName(std::string_view name);
// The name of a key code ("E", "Space"); "key CODE" for a code without a name.
std::string keyCodeName(int code);
// Every key name, for error messages ("A".."Z", "0".."9", "Space", ...).
std::vector<std::string> keyCodeNames();

}  // namespace feedsim::viewer
