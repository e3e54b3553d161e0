// Starting the viewer's session and writing its key log.
#include "viewer/core/live_session.hpp"

#include <filesystem>
#include <limits>
#include <sstream>

#include "feedsim/data_dir.hpp"
#include "feedsim/profile.hpp"
#include "feedsim/run.hpp"

namespace fs = std::filesystem;

namespace feedsim::viewer {

Result<std::unique_ptr<LiveSession>> LiveSession::start(const LiveOptions& o) {
  std::unique_ptr<LiveSession> live(new LiveSession());
  std::string scene_path = o.scene;
  if (scene_path.empty() && o.playback) {
    auto scene = keyLogScene(*o.playback, o.playback_source, o.allow_io);
    if (!scene) return scene.error();
    scene_path = scene.value();
  }
  if (scene_path.empty()) scene_path = defaultScenePath();

  std::vector<SceneSetting> settings;
  SessionOptions so;
  so.trace_path = o.trace_path;
  std::optional<std::uint64_t> seed = o.seed;
  if (o.playback) {
    const KeyLog& log = *o.playback;
    auto from_log = keyLogSettings(log, o.playback_source, o.allow_io);
    if (!from_log) return from_log.error();
    settings = std::move(from_log.value());
    if (!seed) seed = log.seed;
    if (log.profile) {
      std::string text;
      for (const std::string& line : *log.profile) text += line + "\n";
      auto p = parseProfile(text, o.playback_source + " (# profile:)");
      if (!p) return p.error();
      so.initial_profile = p.value();
    }
    so.write_profile = false;  // as a replay: the user's files are not changed
    live->playback_ = log.events;
  }
  for (const SceneSetting& s : o.settings) settings.push_back(s);

  SceneLoadOptions load;
  load.allow_io = o.allow_io;
  for (const SceneSetting& s : o.settings) load.trusted_fields.push_back(s.field);
  auto def = loadSceneFile(scene_path, settings, load);
  if (!def) return def.error();
  if (seed) {
    if (*seed > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
      return Error{"seed " + std::to_string(*seed) + " is too large (at most " + std::to_string(std::numeric_limits<int>::max()) + ")"};
    def->seed = static_cast<int>(*seed);
  }
  auto scene = compileScene(def.value());
  if (!scene) return scene.error();
  live->scene_ = std::move(scene.value());
  so.seed = static_cast<std::uint64_t>(live->scene_.def.seed);
  auto session = Session::create(live->scene_, so);
  if (!session) return session.error();
  live->session_ = std::move(session.value());

  KeyLog& h = live->header_;
  h.scene = displayPath(scene_path);
  h.seed = so.seed;
  for (const SceneSetting& s : settings) h.settings.push_back(formatSceneSetting(s));
  if (const auto& profile = live->session_->initialProfile()) {
    auto text = formatProfile(*profile, "profile");
    if (!text) return text.error();
    h.profile.emplace();
    std::istringstream lines(text.value());
    for (std::string line; std::getline(lines, line);)
      if (!line.empty() && line[0] != '#') h.profile->push_back(line);
  }
  return live;
}

KeyLog LiveSession::recording() const {
  KeyLog log = header_;
  log.events = session_->keyEvents();
  log.duration = session_->time();
  return log;
}

}  // namespace feedsim::viewer
