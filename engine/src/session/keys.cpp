// .keys key logs: parsing (with file:line errors), writing, and the key table.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "feedsim/keys.hpp"
#include "core/text.hpp"
#include "feedsim/number_text.hpp"

namespace feedsim {

namespace {

struct KeyInfo {
  Key key;
  const char* name;
  int axis;   // twist component 0..5 (vx vy vz wx wy wz), -1 for non-jog keys
  int sign;   // +1 / -1 along that component
};

constexpr std::array<KeyInfo, 15> kKeys{{
    {Key::Eat, "eat", -1, 0},         {Key::Gather, "gather", -1, 0},     {Key::Record, "record", -1, 0},
    {Key::JogPosX, "jog+x", 0, 1},    {Key::JogNegX, "jog-x", 0, -1},     {Key::JogPosY, "jog+y", 1, 1},
    {Key::JogNegY, "jog-y", 1, -1},   {Key::JogPosZ, "jog+z", 2, 1},      {Key::JogNegZ, "jog-z", 2, -1},
    {Key::JogPosRx, "jog+rx", 3, 1},  {Key::JogNegRx, "jog-rx", 3, -1},   {Key::JogPosRy, "jog+ry", 4, 1},
    {Key::JogNegRy, "jog-ry", 4, -1}, {Key::JogPosRz, "jog+rz", 5, 1},    {Key::JogNegRz, "jog-rz", 5, -1},
}};

// kKeys is indexed by the enum's value.
static_assert([] {
  for (std::size_t i = 0; i < kKeys.size(); ++i)
    if (static_cast<std::size_t>(kKeys[i].key) != i || kAllKeys[i] != kKeys[i].key) return false;
  return sizeof kAllKeys / sizeof kAllKeys[0] == kKeys.size();
}());

const KeyInfo& info(Key key) { return kKeys[static_cast<std::size_t>(key)]; }

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// Optimal string alignment distance (Levenshtein plus adjacent transpositions), ignoring case.
int editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

// "unknown key 'eta'" plus " (did you mean 'eat'?)" when a key is within edit distance 2 (names
// of up to kMaxSuggestedName characters; a longer one is shown cut, without a suggestion).
std::string unknownKey(std::string_view name) {
  constexpr std::size_t kMaxSuggestedName = 32;
  if (name.size() > kMaxSuggestedName)
    return "unknown key '" + std::string(name.substr(0, kMaxSuggestedName)) + "...' (" + std::to_string(name.size()) +
           " characters)";
  std::string msg = "unknown key '" + std::string(name) + "'";
  int best = 3;
  const char* suggestion = nullptr;
  for (const KeyInfo& k : kKeys) {
    const int d = editDistance(name, k.name);
    if (d < best) best = d, suggestion = k.name;
  }
  if (suggestion) msg += std::string(" (did you mean '") + suggestion + "'?)";
  return msg;
}

using text::isBlank;
using text::trim;

std::vector<std::string_view> fields(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && isBlank(s[i])) ++i;
    std::size_t j = i;
    while (j < s.size() && !isBlank(s[j])) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

// A finite number >= 0 with nothing after it; -0 reads as 0.
std::optional<double> parseTime(std::string_view s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v + 0.0;
}

// Header comments: "# scene: X", "# seed: N", "# set: F = V", "# duration: T" before the first event. Returns an error
// message, or "" (also for ordinary comments).
std::string readHeader(std::string_view comment, KeyLog& log, int line, int& scene_line, int& seed_line) {
  auto value = [&](std::string_view prefix) -> std::optional<std::string_view> {
    if (comment.substr(0, prefix.size()) != prefix) return std::nullopt;
    const std::string_view rest = comment.substr(prefix.size());
    if (!rest.empty() && !isBlank(rest.front())) return std::nullopt;  // e.g. "# scenery"
    return trim(rest);
  };
  if (const auto scene = value("# scene:")) {
    if (scene_line) return "second '# scene:' header (first on line " + std::to_string(scene_line) + ")";
    if (scene->empty()) return "empty scene in the '# scene:' header";
    log.scene = std::string(*scene);
    log.scene_line = scene_line = line;
  } else if (const auto seed = value("# seed:")) {
    if (seed_line) return "second '# seed:' header (first on line " + std::to_string(seed_line) + ")";
    std::uint64_t v = 0;
    const auto r = std::from_chars(seed->data(), seed->data() + seed->size(), v);
    if (seed->empty() || r.ec != std::errc() || r.ptr != seed->data() + seed->size())
      return "bad seed '" + std::string(*seed) + "' (expected a non-negative integer)";
    log.seed = v;
    seed_line = line;
  } else if (const auto set = value("# set:")) {
    if (set->empty() || set->find('=') == std::string_view::npos) return "expected '# set: FIELD = VALUE'";
    log.settings.emplace_back(*set);
    log.setting_lines.push_back(line);
  } else if (const auto profile = value("# profile:")) {
    if (!log.profile) log.profile.emplace();
    if (!profile->empty()) log.profile->emplace_back(*profile);
  } else if (const auto duration = value("# duration:")) {
    if (log.duration) return "second '# duration:' header";
    const auto d = parseTime(*duration);
    if (!d || *d < 0.0) return "bad duration '" + std::string(*duration) + "' (expected seconds >= 0)";
    log.duration = *d;
  }
  return "";
}

}  // namespace

const char* keyName(Key key) { return info(key).name; }

std::optional<Key> keyFromName(std::string_view name) {
  for (const KeyInfo& k : kKeys)
    if (name == k.name) return k.key;
  return std::nullopt;
}

std::string unknownKeyMessage(std::string_view name) { return unknownKey(name); }

bool isJog(Key key) { return info(key).axis >= 0; }

Eigen::Matrix<double, 6, 1> jogDirection(Key key) {
  Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
  const KeyInfo& k = info(key);
  if (k.axis >= 0) v[k.axis] = k.sign;
  return v;
}

Result<KeyLog> parseKeys(const std::string& text, const std::string& source) {
  KeyLog log;
  std::array<bool, kKeys.size()> held{};
  int scene_line = 0, seed_line = 0;
  std::istringstream in(text);
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    if (raw.size() > kMaxKeyLineBytes)
      return fail(source, line, "line of " + std::to_string(raw.size()) + " bytes is over the limit of " +
                                    std::to_string(kMaxKeyLineBytes) + " bytes");
    std::string_view s(raw);
    const std::size_t hash = s.find('#');
    if (log.events.empty() && hash != std::string_view::npos && trim(s.substr(0, hash)).empty()) {
      const std::string msg = readHeader(trim(s), log, line, scene_line, seed_line);
      if (!msg.empty()) return fail(source, line, msg);
    }
    if (hash != std::string_view::npos) s = s.substr(0, hash);
    const auto f = fields(s);
    if (f.empty()) continue;
    if (f.size() != 3) return fail(source, line, "expected TIME KEY ACTION");
    const auto t = parseTime(f[0]);
    if (!t) return fail(source, line, "bad time '" + std::string(f[0]) + "'");
    if (*t < 0.0) return fail(source, line, "bad time '" + std::string(f[0]) + "' (must be >= 0)");
    const auto key = keyFromName(f[1]);
    if (!key) return fail(source, line, unknownKey(f[1]));
    if (f[2] != "down" && f[2] != "up")
      return fail(source, line, "unknown action '" + std::string(f[2]) + "' (expected down or up)");
    const bool down = f[2] == "down";
    if (!log.events.empty() && *t < log.events.back().t)
      return fail(source, line, "time " + shortestNumber(*t) + " is before the previous event's " +
                                    shortestNumber(log.events.back().t));
    bool& is_down = held[static_cast<std::size_t>(*key)];
    const std::string name = keyName(*key);
    if (down && is_down) return fail(source, line, "'" + name + " down' while " + name + " is already down");
    if (!down && !is_down) return fail(source, line, "'" + name + " up' while " + name + " is not down");
    is_down = down;
    log.events.push_back(KeyEvent{*t, *key, down, line});
  }
  return log;
}

Result<KeyLog> loadKeysFile(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec)) return fail(path, "cannot read key log");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return fail(path, "cannot read key log");
  return parseKeys(text.str(), path);
}

std::string formatKeys(const KeyLog& log) {
  std::string out = "# feedsim keys\n";
  if (log.scene) out += "# scene: " + *log.scene + "\n";
  if (log.seed) out += "# seed: " + std::to_string(*log.seed) + "\n";
  for (const std::string& setting : log.settings) out += "# set: " + setting + "\n";
  if (log.duration) out += "# duration: " + shortestNumber(*log.duration) + "\n";
  if (log.profile) {
    if (log.profile->empty()) out += "# profile:\n";
    for (const std::string& line : *log.profile) out += "# profile: " + line + "\n";
  }
  for (const KeyEvent& e : log.events)
    out += shortestNumber(e.t) + " " + keyName(e.key) + (e.down ? " down\n" : " up\n");
  return out;
}

}  // namespace feedsim
