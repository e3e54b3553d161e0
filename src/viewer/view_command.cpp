// feedsim view [SCENE_OR_SCENARIO.lua | FILE.keys]: the interactive viewer (docs/viewer.md).
#include <cstdio>
#include <cstdlib>

#include "cli/common.hpp"
#include "commands/commands.hpp"
#include "commands/run_options.hpp"
#include "feedsim/atomic_file.hpp"
#include "viewer/app.hpp"
#include "viewer/core/default_view.hpp"
#include "viewer/core/viewer_core.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kViewSpec{
    "view", "[SCENE.lua | SCENARIO.lua | FILE.keys] [options]",
    "Opens a window on a scene (default: the default meal's, scripts/scenarios/default_meal.lua, with\n"
    "its food on the plate and none of its keys) and lets you drive the feeding mode with the\n"
    "keyboard: E Eat, G Gather, R Record (held = button held), the jog keys, Space pause, N one\n"
    "tick, Esc quit (docs/viewer.md lists every key and how a scene changes them). A key log is played\n"
    "at its times; a scenario is run headless first and its key log played. With --frames and\n"
    "--screenshot it draws that many frames off screen and writes the last as a PNG (under xvfb-run\n"
    "on a machine without a display).",
    {{"scene", "SCENE.lua", "scene file for a key log or a scenario (default: theirs)"},
     {"set", "FIELD=VALUE", "set a scene field, VALUE as Lua text", true},
     {"seed", "N", "seed of everything random (default: the scene's)"},
     {"allow-io", "", "trusted scenario: io, os and require from anywhere"},
     {"record", "FILE.keys", "write every key event of the session as a key log that `feedsim replay` reproduces"},
     {"trace", "FILE.csv", "write the trace (as `feedsim run --trace`)"},
     {"speed", "X", "real-time factor (default 1; the = and - keys double and halve it)"},
     {"frames", "N", "stop after N frames (each runs --ticks-per-frame ticks instead of real time)"},
     {"ticks-per-frame", "K", "control ticks (10 ms) per frame with --frames (default 2)"},
     {"screenshot", "FILE.png", "with --frames: draw off screen and write the last frame as a PNG"},
     {"camera", "NAME", "starting camera: side, top or user (default: the scene's viewer.camera, side)"},
     {"size", "WxH", "window or picture size in pixels (default 1280x800)"},
     {"no-hud", "", "no HUD or key help over the scene"},
     {"no-progress", "", "no progress line while a scenario runs headless"},
     {"quiet", "", "print only errors"}},
    0, 1};

Result<long> integerOption(const ParsedArgs& args, const char* name, long lo, long hi, long fallback) {
  if (!args.has(name)) return fallback;
  const std::string text = args.get(name);
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo || v > hi)
    return Error{std::string("--") + name + ": expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + " (got '" + text + "')"};
  return v;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The source of the session: a key log, a scenario's run, or a scene.
Result<viewer::LiveOptions> liveOptions(const ParsedArgs& args, const RunOptions& run) {
  viewer::LiveOptions live;
  live.trace_path = args.get("trace");
  live.seed = run.seed;
  live.allow_io = run.allow_io;
  const std::string path = args.positional.empty() ? "" : args.positional[0];
  if (endsWith(path, ".keys")) {
    auto log = loadKeysFile(path);
    if (!log) return log.error();
    live.playback = log.value();
    live.playback_source = path;
    live.scene = run.scene;
    live.settings = run.settings;
    return live;
  }
  if (!path.empty()) {
    SceneLoadOptions load;
    load.allow_io = run.allow_io;
    for (const SceneSetting& s : run.settings) load.trusted_fields.push_back(s.field);
    auto scene = loadSceneFile(path, run.settings, load);
    if (scene) {
      if (!run.scene.empty()) return Error{"--scene: " + path + " is a scene already"};
      live.scene = path;
      live.settings = run.settings;
      return live;
    }
    // not a scene: a scenario, run headless first; its key log (settings and seed included) is played
    RunOptions o = run;
    o.trace_path.clear();
    const RunResult r = runScenario(path, o);
    if (o.progress) std::printf("\n");
    if (r.scene.empty()) {
      std::string why = r.errors.empty() ? "it did not start a simulation" : r.errors.front();
      return Error{path + " is neither a scene (" + scene.error().message + ") nor a scenario that runs (" + why + ")"};
    }
    for (const auto& e : r.errors) std::fprintf(stderr, "feedsim view: the scenario failed headless (its key events up to there are played): %s\n", e.c_str());
    if (!args.has("quiet"))
      std::printf("feedsim view: ran %s headless (%.1f s simulated in %.1f s); playing its %zu key events\n", path.c_str(),
                  r.sim_time, r.wall_time, r.keys.events.size());
    live.playback = r.keys;
    live.playback_source = path;
    return live;
  }
  if (run.scene.empty()) {  // no file, no --scene: the default meal, food on the plate
    auto meal = viewer::defaultMeal();
    if (!meal) return meal.error();
    meal->trace_path = live.trace_path;
    if (run.seed) meal->seed = run.seed;
    meal->settings.insert(meal->settings.end(), run.settings.begin(), run.settings.end());
    return meal;
  }
  live.scene = run.scene;
  live.settings = run.settings;
  return live;
}

}  // namespace

int cmdView(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kViewSpec, argc, argv, first, args, code)) return code;
  auto run = runOptions(args);
  if (!run) return reportError(run.error().message);
  viewer::AppOptions app;
  viewer::Pacing pacing;
  auto frames = integerOption(args, "frames", 1, 1'000'000, 0);
  if (!frames) return reportError(frames.error().message);
  app.frames = static_cast<int>(frames.value());
  auto tpf = integerOption(args, "ticks-per-frame", 0, 10'000, 2);
  if (!tpf) return reportError(tpf.error().message);
  if (app.frames > 0) pacing.ticks_per_frame = static_cast<int>(tpf.value());
  if (args.has("speed")) {
    char* end = nullptr;
    const std::string text = args.get("speed");
    pacing.speed = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(pacing.speed >= 1.0 / 64 && pacing.speed <= 64))
      return reportError("--speed: expected a factor in [1/64, 64] (got '" + text + "')");
  }
  app.screenshot = args.get("screenshot");
  if (!app.screenshot.empty() && app.frames == 0) return reportError("--screenshot needs --frames N (the frame to write)");
  app.camera = args.get("camera");
  if (!app.camera.empty() && app.camera != "side" && app.camera != "top" && app.camera != "user")
    return reportError("--camera: expected side, top or user (got '" + app.camera + "')");
  if (args.has("size")) {
    const std::string text = args.get("size");
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
      return reportError("--size: expected WIDTHxHEIGHT in pixels, 16..8192 each (got '" + text + "')");
    app.width = w;
    app.height = h;
  }
  app.hud = !args.has("no-hud");
  // outputs found unwritable now, not after the session
  if (args.has("record"))
    if (Status s = checkWritable(args.get("record"), "the key log"); !s.ok()) return reportError(s.error().message);
  if (!app.screenshot.empty())
    if (Status s = checkWritable(app.screenshot, "the picture"); !s.ok()) return reportError(s.error().message);

  auto live_options = liveOptions(args, run.value());
  if (!live_options) return reportError(live_options.error().message);
  auto live = viewer::LiveSession::start(live_options.value());
  if (!live) return reportError(live.error().message);
  auto bindings = viewer::Bindings::make(live.value()->scene().def.viewer.keys, live.value()->scene().def.source);
  if (!bindings) return reportError(bindings.error().message);
  viewer::ViewerCore core(std::move(live.value()), std::move(bindings.value()), pacing);

  const Status shown = viewer::runApp(core, app);
  Session& session = core.session();
  if (Status s = session.finish(); !s.ok()) code = reportError(s.error().message);
  if (args.has("record")) {
    if (Status s = writeFileAtomically(args.get("record"), formatKeys(core.live().recording()), "the key log"); !s.ok())
      code = reportError(s.error().message);
  }
  if (!shown.ok()) return reportError(shown.error().message);
  if (!args.has("quiet")) {
    std::printf("feedsim view: %.2f s simulated, %zu key events, %zu events\n", session.time(), session.keyEvents().size(),
                session.events().size());
    if (!app.screenshot.empty()) std::printf("  picture %s (%dx%d)\n", app.screenshot.c_str(), app.width, app.height);
    if (args.has("record")) std::printf("  key log %s (feedsim replay %s)\n", args.get("record").c_str(), args.get("record").c_str());
    std::printf("  trace sha256 %s\n", session.traceSha256().c_str());
  }
  for (const auto& e : session.errors()) reportError(e);
  return code;
}

}  // namespace feedsim::cli
