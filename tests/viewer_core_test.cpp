// The viewer's window-free core: key names, bindings and the scene's viewer fields, cameras, and
// a synthetic key sequence through ViewerCore::keyboard() (the path the window's key callback
// takes) recorded as a key log that replays headless to the same trace.
#include <gtest/gtest.h>

#include <cmath>

#include "feedsim/data_dir.hpp"
#include "feedsim/run.hpp"
#include "test_util.hpp"
#include "viewer/core/camera.hpp"
#include "viewer/core/default_view.hpp"
#include "viewer/core/keyboard.hpp"
#include "viewer/core/viewer_core.hpp"

namespace feedsim {
namespace {

using viewer::ActionKind;
using viewer::Bindings;
namespace keycode = viewer::keycode;

TEST(ViewerKeyboard, NamesAndCodes) {
  EXPECT_EQ(viewer::keyCodeFromName("E"), 'E');
  EXPECT_EQ(viewer::keyCodeFromName("e"), 'E');
  EXPECT_EQ(viewer::keyCodeFromName("space"), keycode::Space);
  EXPECT_EQ(viewer::keyCodeFromName("PageUp"), keycode::PageUp);
  EXPECT_EQ(viewer::keyCodeFromName("F12"), keycode::F1 + 11);
  EXPECT_EQ(viewer::keyCodeFromName("KP8"), keycode::KP0 + 8);
  EXPECT_FALSE(viewer::keyCodeFromName("Ee"));
  for (const std::string& name : viewer::keyCodeNames()) EXPECT_EQ(viewer::keyCodeName(*viewer::keyCodeFromName(name)), name);
}

TEST(ViewerBindings, DefaultsOverridesAndErrors) {
  const Bindings d;
  EXPECT_EQ(d.action('E'), (viewer::Action{ActionKind::Button, Key::Eat}));
  EXPECT_EQ(d.action('G'), (viewer::Action{ActionKind::Button, Key::Gather}));
  EXPECT_EQ(d.action('R'), (viewer::Action{ActionKind::Button, Key::Record}));
  EXPECT_EQ(d.action(keycode::Space)->kind, ActionKind::Pause);
  EXPECT_EQ(d.action(keycode::Escape)->kind, ActionKind::Quit);
  EXPECT_FALSE(d.action('X'));
  // every Session key has a default key
  for (Key k : kAllKeys) EXPECT_TRUE(std::any_of(d.all().begin(), d.all().end(), [&](const viewer::Binding& b) {
    return b.action == viewer::Action{ActionKind::Button, k};
  })) << keyName(k);

  auto b = Bindings::make({{"eat", "Enter"}, {"jog+x", "W"}}, "s.lua");
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_EQ(b->action(keycode::Enter), (viewer::Action{ActionKind::Button, Key::Eat}));
  EXPECT_FALSE(b->action('E'));
  EXPECT_EQ(b->action('W'), (viewer::Action{ActionKind::Button, Key::JogPosX}));
  // a swap is fine, a clash is not
  EXPECT_TRUE(Bindings::make({{"eat", "G"}, {"gather", "E"}}, "s.lua"));
  auto clash = Bindings::make({{"eat", "G"}}, "s.lua");
  ASSERT_FALSE(clash);
  EXPECT_EQ(clash.error().message, "s.lua: viewer.keys: key G is bound to both eat and gather");
  auto action = Bindings::make({{"eta", "E"}}, "s.lua");
  ASSERT_FALSE(action);
  EXPECT_NE(action.error().message.find("s.lua: viewer.keys.eta: unknown action (actions: eat, gather, record,"), std::string::npos);
  auto key = Bindings::make({{"eat", "Ee"}}, "s.lua");
  ASSERT_FALSE(key);
  EXPECT_NE(key.error().message.find("s.lua: viewer.keys.eat: unknown key 'Ee'"), std::string::npos);
}

TEST(ViewerBindings, SceneFields) {
  const std::string dir = test::tempDir();
  const std::string ok = test::writeFile(dir + "/ok.lua", "return { viewer = { camera = 'top', keys = { eat = 'Enter', ['jog+x'] = 'W' } } }\n");
  auto def = loadSceneFile(ok);
  ASSERT_TRUE(def) << def.error().message;
  EXPECT_EQ(def->viewer.camera, "top");
  const std::vector<std::pair<std::string, std::string>> keys{{"eat", "Enter"}, {"jog+x", "W"}};
  EXPECT_EQ(def->viewer.keys, keys);
  auto set = loadSceneFile(defaultScenePath(), {{"viewer.keys.gather", std::string("X")}});
  ASSERT_TRUE(set) << set.error().message;
  EXPECT_EQ(set->viewer.camera, "side");
  ASSERT_EQ(set->viewer.keys.size(), 1u);
  EXPECT_EQ(set->viewer.keys[0].second, "X");
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {"return { viewer = { camera = 'front' } }", "viewer.camera must be \"side\", \"top\" or \"user\" (got \"front\")"},
           {"return { viewer = { keys = { eat = 1 } } }", "viewer.keys.eat must be a string (got number)"},
           {"return { viewer = { keys = 'E' } }", "viewer.keys must be a table"},
           {"return { viewer = { zoom = 2 } }", "unknown field 'viewer.zoom'"}}) {
    auto bad = loadSceneFile(test::writeFile(dir + "/bad.lua", text));
    ASSERT_FALSE(bad) << text;
    EXPECT_NE(bad.error().message.find(message), std::string::npos) << bad.error().message;
  }
}

TEST(ViewerCamera, NamedCamerasLookAtTheScene) {
  auto def = loadSceneFile(defaultScenePath());
  ASSERT_TRUE(def);
  for (const char* name : {"side", "top", "user"}) {
    auto c = viewer::namedCamera(name, *def);
    ASSERT_TRUE(c) << name;
    // the target is straight ahead of the eye: on the view's -z axis
    const Eigen::Vector4f t = c->view() * Eigen::Vector4f(c->target.x(), c->target.y(), c->target.z(), 1.0f);
    EXPECT_NEAR(t.x(), 0.0f, 1e-4f) << name;
    EXPECT_NEAR(t.y(), 0.0f, 1e-4f) << name;
    EXPECT_NEAR(t.z(), -static_cast<float>(c->distance), 1e-4f) << name;
  }
  const auto top = viewer::namedCamera("top", *def);
  EXPECT_GT(top->eye().z(), def->plate.pose.xyz.z() + 0.3);
  EXPECT_NEAR(top->eye().x(), def->plate.pose.xyz.x(), 0.01);
  EXPECT_LT(viewer::namedCamera("user", *def)->eye().x(), def->plate.pose.xyz.x());
  EXPECT_FALSE(viewer::namedCamera("front", *def));
  viewer::Camera c = *top;
  c.zoom(1);
  EXPECT_NEAR(c.distance, 0.9 * top->distance, 1e-12);
}

std::unique_ptr<viewer::ViewerCore> makeCore(viewer::Pacing pacing, const std::string& trace = "") {
  viewer::LiveOptions o;
  o.trace_path = trace;
  auto live = viewer::LiveSession::start(o);
  EXPECT_TRUE(live) << (live ? "" : live.error().message);
  if (!live) return nullptr;
  return std::make_unique<viewer::ViewerCore>(std::move(live.value()), Bindings(), pacing);
}

TEST(ViewerCore, RealTimePacingPauseAndSteps) {
  auto core = makeCore({});
  ASSERT_TRUE(core);
  int ticks = 0;
  for (int i = 0; i < 60; ++i) ticks += core->frame(1.0 / 60);  // one second of frames at 60 Hz
  EXPECT_NEAR(ticks, 100, 1);
  EXPECT_NEAR(core->session().time(), 1.0, 0.011);
  core->keyboard(keycode::Space, true);  // pause
  core->keyboard(keycode::Space, false);
  EXPECT_TRUE(core->paused());
  EXPECT_EQ(core->frame(0.5), 0);
  core->keyboard('N', true);  // one step
  core->keyboard('N', false);
  EXPECT_EQ(core->frame(0.5), 1);
  EXPECT_EQ(core->frame(0.5), 0);
  core->keyboard(keycode::Space, true);  // resume, twice as fast
  core->keyboard(keycode::Equal, true);
  EXPECT_FALSE(core->paused());
  EXPECT_EQ(core->speed(), 2.0);
  ticks = 0;
  for (int i = 0; i < 10; ++i) ticks += core->frame(0.01);
  EXPECT_EQ(ticks, 20);
  // a long stall does not make the simulation run away: at most max_lag of simulated time
  EXPECT_LE(core->frame(5.0), 21);
  core->keyboard(keycode::Escape, true);
  EXPECT_TRUE(core->quitRequested());
  EXPECT_EQ(core->keyboard('X', true), std::nullopt);

  auto fixed = makeCore({1.0, 3});
  ASSERT_TRUE(fixed);
  EXPECT_EQ(fixed->frame(0.0), 3);
  EXPECT_EQ(fixed->frame(10.0), 3);
}

// Keys held over uneven frames through keyboard(), as from the window: a jog, Record, Eat and
// a pause with single steps; then the session's key log replays headless to the same trace.
TEST(ViewerCore, SyntheticKeysRecordAndReplayToTheSameTrace) {
  const std::string dir = test::tempDir();
  auto core = makeCore({}, dir + "/view.csv");
  ASSERT_TRUE(core);
  const Eigen::Vector3d tip0 = core->session().arm().tipPose().translation();
  const double frame_dts[] = {1.0 / 60, 1.0 / 30, 0.013, 0.021};
  int f = 0;
  auto run = [&](double seconds) {
    for (double t = 0; t < seconds; t += frame_dts[f % 4], ++f) core->frame(frame_dts[f % 4]);
  };
  run(0.2);
  core->keyboard(keycode::Up, true);  // jog +x
  run(0.6);
  core->keyboard(keycode::PageDown, true);  // jog -z too
  run(0.3);
  core->keyboard(keycode::Up, false);
  core->keyboard(keycode::PageDown, false);
  run(0.4);
  core->keyboard('R', true);  // Record
  run(0.15);
  core->keyboard('R', false);
  run(0.3);
  core->keyboard(keycode::Space, true);  // pause, and step a few ticks with Eat held
  core->keyboard('E', true);
  for (int i = 0; i < 5; ++i) {
    core->keyboard('N', true);
    core->keyboard('N', false);
    core->frame(0.02);
  }
  core->keyboard(keycode::Space, false);
  core->keyboard(keycode::Space, true);  // resume
  run(0.5);
  core->keyboard('E', false);
  run(0.3);
  core->releaseAll();  // nothing held: no event

  Session& s = core->session();
  EXPECT_GT((s.arm().tipPose().translation() - tip0).norm(), 0.01) << "the jog keys moved the tip";
  ASSERT_EQ(s.keyEvents().size(), 8u);  // jog+x, jog-z, record and eat, each down and up
  ASSERT_TRUE(feedsim::test::ok(s.finish()));
  const KeyLog log = core->live().recording();
  EXPECT_EQ(log.duration, s.time());
  auto parsed = parseKeys(formatKeys(log), dir + "/view.keys");
  ASSERT_TRUE(parsed) << parsed.error().message;
  const RunResult replay = replayKeys(parsed.value(), dir + "/view.keys");
  ASSERT_TRUE(replay.ok()) << (replay.errors.empty() ? "" : replay.errors[0]);
  EXPECT_EQ(replay.trace_sha256, s.traceSha256());
  EXPECT_EQ(replay.sim_time, s.time());
  EXPECT_FALSE(test::readFile(dir + "/view.csv").empty());
}

// A played key log's "# set:" lines are confined as `feedsim replay` confines them (keyLogSettings).
TEST(ViewerCore, APlayedKeyLogsProfileStaysInItsFolderWithoutAllowIo) {
  const std::string dir = test::tempDir();
  auto log = parseKeys("# feedsim keys\n# set: user.profile = \"/etc/passwd\"\n0.1 eat down\n", dir + "/k.keys");
  ASSERT_TRUE(log) << log.error().message;
  viewer::LiveOptions o;
  o.playback = log.value();
  o.playback_source = dir + "/k.keys";
  auto refused = viewer::LiveSession::start(o);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find(dir + "/k.keys:2: # set: user.profile '/etc/passwd': must be a relative path"),
            std::string::npos) << refused.error().message;
  o.allow_io = true;  // trusted: the file is read (and is no profile)
  auto read = viewer::LiveSession::start(o);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message.find("must be a relative path"), std::string::npos) << read.error().message;
}

// `feedsim view` without a file: the default meal's scene and settings, its food on the plate.
TEST(ViewerDefault, NoFileOpensTheDefaultMealWithItsFood) {
  auto meal = viewer::defaultMeal();
  ASSERT_TRUE(meal) << meal.error().message;
  EXPECT_EQ(meal->scene, dataPath("assets/scenes/default.lua"));
  EXPECT_FALSE(meal->playback) << "the meal's key events are the user's to press";
  bool food = false;
  for (const SceneSetting& s : meal->settings)
    if (s.field == "food.volume_ml") food = std::get<double>(s.value) == 350.0;
  EXPECT_TRUE(food) << "the default meal's 350 mL";
  auto live = viewer::LiveSession::start(meal.value());
  ASSERT_TRUE(live) << live.error().message;
  const FoodState* f = live.value()->session().food();
  ASSERT_NE(f, nullptr) << "no food in the viewer's scene";
  const FoodCounts& n = live.value()->session().meal().food;
  EXPECT_EQ(n.initial, 1857);
  EXPECT_GT(n.on_plate, 1800);
}

}  // namespace
}  // namespace feedsim
