// Sessions and runs (engine/src/session, src/commands/run.cpp): the sequencer's Lua errors stop
// the arm and are reported; scenario errors still give a report and a non-zero exit; the same
// scene, seed and keys give the same trace bytes (twice, and run vs replay of its --keys-out);
// the user profile keeps the recorded mouth for the next session; key logs and scene settings
// are checked with messages naming the file, line or field.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>

#include "feedsim/golden.hpp"
#include "feedsim/keys.hpp"
#include "feedsim/profile.hpp"
#include "feedsim/run.hpp"
#include "feedsim/scene_model.hpp"
#include "feedsim/session.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

SceneModel defaultScene() { return compileScene(loadSceneFile(defaultScenePath()).value()).value(); }

// A profile with the mouth and the plate, as the initialization would have saved them.
std::string profileFile(const std::string& dir) {
  UserProfile p;
  // The recorded mouth of scripts/session/user.lua's record_mouth(): spoon level, forward +y.
  Eigen::Isometry3d mouth = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R.col(2) = Eigen::Vector3d::UnitY();                 // forward
  R.col(1) = Eigen::Vector3d::UnitZ();                 // up
  R.col(0) = R.col(1).cross(R.col(2));                 // x = up x forward
  mouth.linear() = R;
  mouth.translation() = Eigen::Vector3d(0.045, 0.0, 1.155);
  p.mouth = mouth;
  p.plate_centre = Eigen::Vector3d(0.50, -0.05, 0.749);
  p.plate_radius = 0.105;
  const std::string path = dir + "/me.profile";
  EXPECT_TRUE(test::ok(saveProfile(path, p)));
  return path;
}

// A one-bite scenario from a profile in its folder; the wait at the mouth is random (seeded).
std::string oneBite(const std::string& dir, const std::string& profile) {
  return test::writeFile(dir + "/bite.lua",
                         "set_scene('user.profile', '" + std::filesystem::path(profile).filename().string() + "')\n"
                         "for _, name in ipairs({'to_plate', 'scoop', 'to_mouth'}) do\n"
                         "  local e = step('eat')\n"
                         "  assert(e.kind == 'end' and e.detail == name, e.kind .. ' ' .. e.detail)\n"
                         "end\n"
                         "wait(0.5 + math.random())\n"
                         "press('gather', 0.5)\n");
}

std::string field(const std::string& json, const std::string& key) {
  std::smatch m;
  std::regex re("\"" + key + "\": \"([^\"]*)\"");
  return std::regex_search(json, m, re) ? m[1].str() : "";
}

TEST(Session, SequencerErrorStopsTheArmAndIsReported) {
  const std::string dir = test::tempDir();
  // An entry script that starts a move, then fails in the middle of it.
  const std::string entry = test::writeFile(dir + "/broken.lua",
                                            "local arm = require('feeding.arm')\n"
                                            "local n = 0\n"
                                            "return { key = function() end, tick = function()\n"
                                            "  n = n + 1\n"
                                            "  if n == 1 then local t = arm.tip('spoon')\n"
                                            "    assert(arm.move_to{xyz = {t.xyz[1], t.xyz[2], t.xyz[3] + 0.1}, speed = 0.1}) end\n"
                                            "  if n == 60 then local x = nil; return x.field end\n"
                                            "end }\n");
  SessionOptions o;
  o.entry = entry;
  auto s = Session::create(defaultScene(), o);
  ASSERT_TRUE(s) << s.error().message;
  Session& session = *s.value();
  for (int k = 0; k < 59; ++k) session.tick();
  EXPECT_FALSE(session.failed());
  EXPECT_GT(session.tipSpeed(), 0.05) << "moving when the error comes";
  session.tick();
  ASSERT_TRUE(session.failed());
  EXPECT_NE(session.errors()[0].find("broken.lua:7: attempt to index a nil value"), std::string::npos) << session.errors()[0];
  EXPECT_NE(session.errors()[0].find("stack traceback:"), std::string::npos);
  EXPECT_EQ(session.events().back().kind, "error");
  // decelerate and hold: at rest within the acceleration-limited time (0.1 m/s / 0.64 m/s^2 ~ 0.16 s)
  for (int k = 0; k < 100; ++k) session.tick();
  EXPECT_TRUE(session.atRest());
  EXPECT_EQ(session.errors().size(), 1u) << "the sequencer is not called again";
}

TEST(Session, EntryScriptErrorsNameTheFile) {
  const std::string dir = test::tempDir();
  SessionOptions o;
  o.entry = test::writeFile(dir + "/nothing.lua", "return 42\n");
  auto s = Session::create(defaultScene(), o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("nothing.lua: must return a table with functions key(name, down) and tick()"),
            std::string::npos)
      << s.error().message;
  o.entry = test::writeFile(dir + "/syntax.lua", "return {\n  key = function( end\n}\n");
  s = Session::create(defaultScene(), o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("syntax.lua:2:"), std::string::npos) << s.error().message;
}

// The expectation kinds are declared once (expectKinds()); the scenario API and the docs offer
// exactly those: an expect.NAME in scripts/session/scenario.lua and in docs/lua-api.md for each.
TEST(Run, EveryExpectationKindIsOfferedAndDocumented) {
  const std::string lua = test::readFile(std::string(FEEDSIM_SOURCE_DIR) + "/scripts/session/scenario.lua");
  const std::string doc = test::readFile(std::string(FEEDSIM_SOURCE_DIR) + "/docs/lua-api.md");
  std::set<std::string> offered;
  const std::regex fn(R"(function expect\.([a-z_]+)\()");
  for (auto it = std::sregex_iterator(lua.begin(), lua.end(), fn); it != std::sregex_iterator(); ++it) offered.insert((*it)[1]);
  std::set<std::string> declared;
  for (const ExpectKindDef& k : expectKinds()) {
    declared.insert(k.name);
    EXPECT_NE(doc.find(std::string("`expect.") + k.name + "("), std::string::npos) << k.name << " is not in docs/lua-api.md";
  }
  EXPECT_EQ(offered, declared);
}

TEST(Run, ScenarioErrorWritesTheReportAndExitsNonZero) {
  const std::string dir = test::tempDir();
  const std::string script = test::writeFile(dir + "/oops.lua", "hold('eat')\nwait(0.5)\nerror('the user fell asleep')\n");
  const auto r = test::run("feedsim", "run " + script + " --report " + dir + "/r.json --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("oops.lua:3: the user fell asleep"), std::string::npos) << r.err;
  const std::string json = test::readFile(dir + "/r.json");
  EXPECT_NE(json.find("\"ok\": false"), std::string::npos) << json;
  EXPECT_NE(json.find("oops.lua:3: the user fell asleep"), std::string::npos);
  for (const char* key : {"sim_time_s", "wall_time_s", "events", "states_visited", "recorded", "errors", "trace_sha256"})
    EXPECT_NE(json.find(std::string("\"") + key + "\""), std::string::npos) << key;
  // refused Eat (nothing recorded) is in the events
  EXPECT_NE(json.find("Eat needs the plate"), std::string::npos) << json;
  // a syntax error, a runaway loop: file:line, exit 1, a report
  const std::string bad = test::writeFile(dir + "/bad.lua", "wait(1)\nif then\n");
  auto b = test::run("feedsim", "run " + bad + " --report " + dir + "/b.json --quiet");
  EXPECT_EQ(b.exit_code, 1);
  EXPECT_NE(b.err.find("bad.lua:2:"), std::string::npos) << b.err;
  EXPECT_NE(test::readFile(dir + "/b.json").find("\"ok\": false"), std::string::npos);
  const std::string loop = test::writeFile(dir + "/loop.lua", "wait(0.5)\nwhile true do end\n");
  auto l = test::run("feedsim", "run " + loop + " --quiet");
  EXPECT_EQ(l.exit_code, 1);
  EXPECT_NE(l.err.find("loop.lua:2: instruction budget of 50000000 exceeded (runaway script?)"), std::string::npos) << l.err;
}

// The simulated user sets its jog keys twice in one tick (a servo that ends, and the next that
// starts): the second call sees the first one's keys (is_held), so a key it releases goes up. With
// is_down (a press seen only from the next tick) the jog+x pressed first stayed down, and a later
// release of it was an error ("release: 'jog+x' is not down", 2026-12-24 in the workspace sweep).
TEST(Run, TheUsersJogKeysSetTwiceInOneTickEndAsTheSecondCallSays) {
  const std::string dir = test::tempDir();
  const std::string script = test::writeFile(dir + "/keys.lua",
                                             "local user = require('session.user')\n"
                                             "wait(0.1)\n"
                                             "user.set_keys({'x', 'y', 'z'}, {1, 0, -1})\n"
                                             "assert(is_held('jog+x') and not is_down('jog+x'))\n"
                                             "user.set_keys({'x', 'y', 'z'}, {0, 1, -1})\n"
                                             "wait(0.05)\n"
                                             "assert(not is_down('jog+x'), 'jog+x is still down')\n"
                                             "assert(is_down('jog+y') and is_down('jog-z'))\n"
                                             "user.set_keys({'x', 'y', 'z'}, {0, 0, 0})\n"
                                             "user.set_keys({'x', 'y', 'z'}, {0, 0, 0})\n"
                                             "wait(0.05)\n"
                                             "assert(not is_down('jog+y') and not is_down('jog-z'))\n");
  const auto r = test::run("feedsim", "run " + script + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(Run, SameSeedSameTraceAndReplayOfItsKeyLogToo) {
  const std::string dir = test::tempDir();
  const std::string script = oneBite(dir, profileFile(dir));
  const std::string out = " --seed 7 --quiet --report " + dir + "/";
  auto a = test::run("feedsim", "run " + script + out + "a.json --trace " + dir + "/a.csv --keys-out " + dir + "/a.keys");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  auto b = test::run("feedsim", "run " + script + out + "b.json --trace " + dir + "/b.csv");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string sha = field(test::readFile(dir + "/a.json"), "trace_sha256");
  ASSERT_EQ(sha.size(), 64u);
  EXPECT_EQ(field(test::readFile(dir + "/b.json"), "trace_sha256"), sha);
  EXPECT_EQ(test::readFile(dir + "/a.csv"), test::readFile(dir + "/b.csv"));
  // the key log names the scene, the seed and the settings, so the replay needs nothing else
  const std::string keys = test::readFile(dir + "/a.keys");
  EXPECT_NE(keys.find("# scene: assets/scenes/default.lua"), std::string::npos) << keys;
  EXPECT_NE(keys.find("# seed: 7"), std::string::npos) << keys;
  EXPECT_NE(keys.find("# set: user.profile = \""), std::string::npos) << keys;
  auto c = test::run("feedsim", "replay " + dir + "/a.keys --quiet --report " + dir + "/c.json --trace " + dir + "/c.csv");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(field(test::readFile(dir + "/c.json"), "trace_sha256"), sha);
  EXPECT_EQ(test::readFile(dir + "/c.csv"), test::readFile(dir + "/a.csv"));
  auto big = test::run("feedsim", "run " + script + " --seed 99999999999 --quiet");
  EXPECT_EQ(big.exit_code, 1);
  EXPECT_NE(big.err.find("--seed: 99999999999 is too large (at most 2147483647)"), std::string::npos) << big.err;
  // another seed: another random wait, another trace
  auto d = test::run("feedsim", "run " + script + " --seed 8 --quiet --report " + dir + "/d.json");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(field(test::readFile(dir + "/d.json"), "trace_sha256"), sha);
  // the trace is the motion trace plus the three buttons, which show Eat held
  const std::string csv = test::readFile(dir + "/a.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",tool,fx,fy,fz,tx,ty,tz,button_eat,button_gather,button_record"), std::string::npos) << header;
  EXPECT_TRUE(std::regex_search(csv, std::regex(",spoon(,-?[0-9][0-9.e+-]*){6},1,0,0\n"))) << "the wrench, then Eat held";
  EXPECT_NE(csv.find(",0,1,0\n"), std::string::npos) << "Gather pressed at the end";
}

TEST(Run, SetAndAllowIoOptions) {
  const std::string dir = test::tempDir();
  const std::string mode = test::writeFile(dir + "/mode.lua", "assert(scene().mode == 'toggle', scene().mode)\n");
  EXPECT_EQ(test::run("feedsim", "run " + mode + " --quiet").exit_code, 1);
  auto r = test::run("feedsim", "run " + mode + " --quiet --set 'user.mode=\"toggle\"'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = test::run("feedsim", "run " + mode + " --quiet --set 'user.mode=toggle('");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--set user.mode=toggle(: bad value for 'user.mode': toggle("), std::string::npos) << r.err;
  r = test::run("feedsim", "run " + mode + " --quiet --set 'user.mdoe=\"toggle\"'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown field 'user.mdoe'"), std::string::npos) << r.err;
  // io only for trusted scenarios
  const std::string io = test::writeFile(dir + "/io.lua", "local f = assert(io.open('" + dir + "/out.txt', 'w'))\nf:write('hi')\nf:close()\n");
  r = test::run("feedsim", "run " + io + " --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("io.lua:1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'io' is not available in the sandbox"), std::string::npos) << r.err;
  r = test::run("feedsim", "run " + io + " --quiet --allow-io");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::readFile(dir + "/out.txt"), "hi");
}

// The collision regression scenarios fail when what they guard is broken: the same script with
// the safety monitor switched off, or with the head moved into the spoon's way.
TEST(Collisions, BrokenVariantsFail) {
  const std::string dir = test::tempDir();
  const std::string face = test::readFile("tests/collisions/spoon_into_face.lua");
  ASSERT_FALSE(face.empty());
  const std::string off = test::writeFile(dir + "/no_monitor.lua", "set_scene('safety.enabled', false)\n" + face);
  auto r = test::run("feedsim", "run " + off + " --quiet --report " + dir + "/a.json");
  EXPECT_EQ(r.exit_code, 1);
  std::string json = test::readFile(dir + "/a.json");
  EXPECT_NE(json.find("\"name\": \"safety_stop()\",\n      \"ok\": false"), std::string::npos) << json.substr(0, 2000);
  const std::string meal = test::readFile("tests/collisions/normal_meal.lua");
  ASSERT_FALSE(meal.empty());
  test::writeFile(dir + "/profiles/default.profile", test::readFile("tests/collisions/profiles/default.profile"));
  // the mouth of the profile, the head 4 cm closer: the meal's bites push into the face
  const std::string moved = test::writeFile(
      dir + "/head_moved.lua", "set_scene('user.profile', 'profiles/default.profile')\nset_scene('head.pose.xyz', {-0.06, 0, 1.2})\n" +
                                   std::regex_replace(meal, std::regex("user.initialize\\(\\)"), "user.record_plate_centre(); user.record_edges(user.DEFAULT_EDGES)"));
  r = test::run("feedsim", "run " + moved + " --quiet --report " + dir + "/b.json");
  EXPECT_EQ(r.exit_code, 1);
  json = test::readFile(dir + "/b.json");
  EXPECT_NE(json.find("\"name\": \"no_safety_stop()\",\n      \"ok\": false"), std::string::npos) << json.substr(0, 2000);
}

TEST(Golden, ComparesWithinTolerancesAndPrintsADiff) {
  ContactPairSummary c;
  c.a = "spoon";
  c.b = "table";
  c.count = 2;
  c.duration_s = 2.0;
  c.max_force_n = 70.0;
  c.max_impulse_ns = 0.07;
  c.max_penetration_m = 1e-4;
  const std::vector<SafetyStop> stops = {SafetyStop{1.0, "head/face", "spoon", 12.0, "utensil presses the head"}};
  auto g = parseGolden(formatGolden({c}, stops, "x.lua"), "x.golden");
  ASSERT_TRUE(g) << g.error().message;
  EXPECT_TRUE(compareGolden(g.value(), {c}, stops).empty());
  ContactPairSummary near = c;
  near.max_force_n = 85.0;   // +21 %: within 30 %
  near.duration_s = 2.4;     // +20 %: within 25 %
  EXPECT_TRUE(compareGolden(g.value(), {near}, stops).empty());
  ContactPairSummary harder = c;
  harder.max_impulse_ns = 0.2;
  const auto impulse = compareGolden(g.value(), {harder}, stops);
  ASSERT_EQ(impulse.size(), 1u);
  EXPECT_EQ(impulse[0], "~ spoon / table: max_impulse_ns 0.2 (golden 0.07, tolerance max(0.005, 30 %))");
  ContactPairSummary far = c;
  far.max_force_n = 120.0;
  ContactPairSummary extra = c;
  extra.a = "pusher";
  const auto diff = compareGolden(g.value(), {far, extra}, {});
  ASSERT_EQ(diff.size(), 3u);
  EXPECT_EQ(diff[0], "~ spoon / table: max_force_n 120 (golden 70, tolerance max(2, 30 %))");
  EXPECT_EQ(diff[1], "+ pusher / table: touches now (2x, max 70 N), not in the golden run");
  EXPECT_EQ(diff[2], "- safety stop head/face / spoon: utensil presses the head (1 fewer now)");
  auto bad = parseGolden("pair spoon table count x\n", "y.golden");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "y.golden:1: expected 'pair A B count N duration_s D max_force_n F max_impulse_ns I max_penetration_m P'");
  // through feedsim run: a golden that no longer matches fails the run with the diff
  const std::string dir = test::tempDir();
  const std::string golden = test::writeFile(dir + "/table.golden", "pair spoon table count 1 duration_s 0.1 max_force_n 5 max_impulse_ns 0.005 max_penetration_m 0\n");
  auto r = test::run("feedsim", "run tests/collisions/jog_into_table.lua --quiet --golden " + golden + " --report " + dir + "/r.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "") << "--quiet prints only errors (to stderr), also while the report is written";
  EXPECT_NE(r.err.find("table.golden: the contacts differ from the golden run"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("~ spoon / table: max_force_n"), std::string::npos) << r.err;
}

TEST(Run, TheProfileKeepsTheMouthForTheNextSession) {
  const std::string dir = test::tempDir();
  const std::string profile = dir + "/new.profile";
  const std::string first = test::writeFile(dir + "/first.lua",
                                            "set_scene('user.profile', 'new.profile')\n"
                                            "local user = require('session.user')\n"
                                            "user.record_mouth()\n"
                                            "assert(recorded().mouth)\n");
  auto a = test::run("feedsim", "run " + first + " --quiet --keys-out " + dir + "/first.keys --report " + dir + "/first.json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  // the key log holds the (empty) profile the run started from: its replay starts from it too,
  // though the file now holds the mouth, and leaves the file as it is
  const std::string keys = test::readFile(dir + "/first.keys");
  EXPECT_NE(keys.find("# profile:\n"), std::string::npos) << keys;
  const std::string saved_text = test::readFile(profile);
  auto rep = test::run("feedsim", "replay " + dir + "/first.keys --quiet --report " + dir + "/replay.json");
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  EXPECT_EQ(field(test::readFile(dir + "/replay.json"), "trace_sha256"), field(test::readFile(dir + "/first.json"), "trace_sha256"));
  EXPECT_EQ(test::readFile(profile), saved_text);
  EXPECT_EQ(test::readFile(dir + "/replay.json").find("\"kind\": \"profile\""), std::string::npos)
      << "the replay started from the empty profile, not from the file's mouth";
  auto saved = loadProfile(profile);
  ASSERT_TRUE(saved) << saved.error().message;
  ASSERT_TRUE(saved->mouth) << test::readFile(profile);
  EXPECT_LT((saved->mouth->translation() - Eigen::Vector3d(0.045, 0.0, 1.155)).norm(), 0.002);
  EXPECT_FALSE(saved->plate_centre);
  // next time: the mouth is known from the start; recording the plate is enough to eat
  const std::string second = test::writeFile(dir + "/second.lua",
                                             "set_scene('user.profile', 'new.profile')\n"
                                             "local user = require('session.user')\n"
                                             "assert(recorded().mouth, 'mouth from the profile')\n"
                                             "assert(events()[1].kind == 'profile', events()[1].kind)\n"
                                             "user.record_plate_centre()\n"
                                             "assert(step('eat').detail == 'to_plate')\n");
  auto b = test::run("feedsim", "run " + second + " --quiet");
  EXPECT_EQ(b.exit_code, 0) << b.err;
  // a broken profile is an error naming its line
  test::writeFile(profile, "mouth.xyz = 1 2\n");
  auto c = test::run("feedsim", "run " + second + " --quiet");
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.err.find("new.profile:1: mouth.xyz needs 3 numbers (got 2)"), std::string::npos) << c.err;
}

TEST(Replay, HandWrittenKeyLogsAndTheirErrors) {
  const std::string dir = test::tempDir();
  const std::string log = test::writeFile(dir + "/lunch.keys", "# a user who presses Eat too early\n0.5 eat down\n1.5 eat up\n");
  auto r = test::run("feedsim", "replay " + log + " --report " + dir + "/r.json --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string json = test::readFile(dir + "/r.json");
  EXPECT_NE(json.find("Eat needs the plate"), std::string::npos) << json;
  EXPECT_NE(json.find("\"scene\": \"assets/scenes/default.lua\""), std::string::npos) << json;
  test::writeFile(log, "0.5 eat down\n1 eat up\n2 eta down\n");
  r = test::run("feedsim", "replay " + log + " --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("lunch.keys:3: unknown key 'eta' (did you mean 'eat'?)"), std::string::npos) << r.err;
  test::writeFile(log, "# set: user.mode = \"press\"\n0.5 eat down\n");
  r = test::run("feedsim", "replay " + log + " --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("user.mode must be \"hold\" or \"toggle\" (got \"press\")"), std::string::npos) << r.err;
  test::writeFile(log, "# set: user.mode = toggle(\n0.5 eat down\n");
  r = test::run("feedsim", "replay " + log + " --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("lunch.keys:1: bad value for 'user.mode': toggle("), std::string::npos) << r.err;
}

TEST(SceneSettings, RoundTripAndErrorsNameTheField) {
  for (const SceneSetting& s : {SceneSetting{"user.mode", std::string("toggle")}, SceneSetting{"plate.inner_radius", 0.1 + 0.03},
                                SceneSetting{"user.regroup_passes", 2.0}, SceneSetting{"plate.pose.xyz", std::vector<double>{0.5, -0.05, 0.746}},
                                SceneSetting{"name", std::string("a \"quoted\"\tname\\")}}) {
    auto back = parseSceneSetting(formatSceneSetting(s));
    ASSERT_TRUE(back) << formatSceneSetting(s) << ": " << back.error().message;
    EXPECT_TRUE(back.value() == s) << formatSceneSetting(s);
  }
  EXPECT_FALSE(parseSceneSetting("user.mode"));
  EXPECT_FALSE(parseSceneSetting("1user = 2"));
  EXPECT_FALSE(parseSceneSetting("user..mode = 2"));
  auto s = loadSceneFile(defaultScenePath(), {SceneSetting{"user.mdoe", std::string("toggle")}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("unknown field 'user.mdoe'"), std::string::npos) << s.error().message;
  s = loadSceneFile(defaultScenePath(), {SceneSetting{"user.mode.x", 1.0}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("set 'user.mode.x': 'user.mode' is not a table"), std::string::npos) << s.error().message;
  s = loadSceneFile(defaultScenePath(), {SceneSetting{"user.mode", std::string("toggle")}, SceneSetting{"plate.inner_radius", 0.13}});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->user.mode, "toggle");
  EXPECT_EQ(s->plate.shape.inner_radius, 0.13);
}

TEST(Keys, SettingsAndDurationHeadersRoundTrip) {
  KeyLog log;
  log.scene = "assets/scenes/default.lua";
  log.seed = 3;
  log.settings = {"user.mode = \"toggle\"", "plate.inner_radius = 0.13"};
  log.duration = 12.345;
  log.profile = std::vector<std::string>{"mouth.xyz = 0.045 0 1.155", "plate.radius = 0.105"};
  log.events = {KeyEvent{0.5, Key::Eat, true, 0}, KeyEvent{1.25, Key::Eat, false, 0}};
  auto back = parseKeys(formatKeys(log), "x.keys");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_TRUE(back.value() == log) << formatKeys(log);
  EXPECT_EQ(back->setting_lines, (std::vector<int>{4, 5}));
  auto bad = parseKeys("# duration: -1\n", "x.keys");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "x.keys:1: bad duration '-1' (expected seconds >= 0)");
}

}  // namespace
}  // namespace feedsim

namespace feedsim {
namespace {

// Food expectations: a scene without food fails them by name; a limit that is not a number is
// an error at its line; a small meal reports its food in the JSON report.
TEST(Run, FoodExpectationsAndTheFoodReport) {
  const std::string dir = test::tempDir();
  const std::string none = test::writeFile(dir + "/none.lua", "expect.food_delivered_at_least(1)\nwait(0.1)\n");
  auto r = test::run("feedsim", "run " + none + " --no-progress");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("food_delivered_at_least(1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the scene has no food"), std::string::npos) << r.out;
  const std::string bad = test::writeFile(dir + "/bad.lua", "expect.max_spilled('a lot')\n");
  r = test::run("feedsim", "run " + bad + " --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.lua:1: expect.max_spilled: the limit must be a number (got string)"), std::string::npos) << r.err;
  const std::string small = test::writeFile(dir + "/small.lua",
                                            "set_scene('food.volume_ml', 10)\n"
                                            "expect.max_spilled(0)\nexpect.max_left(0.5)\nexpect.min_successful_bites(0.8)\n"
                                            "wait(0.5)\n"
                                            "assert(food().initial == 53 and food().on_plate == 53, food().on_plate)\n"
                                            "local ps, c = food_particles(), scene().plate_centre\n"
                                            "assert(#ps == 53, #ps)\n"
                                            "for _, p in ipairs(ps) do\n"
                                            "  assert(p.fate == 'on_plate', p.fate)\n"
                                            "  assert(math.sqrt((p.x - c[1])^2 + (p.y - c[2])^2) < 0.105, 'off the floor')\n"
                                            "  assert(p.z > c[3] and p.z < c[3] + 0.03, p.z)\n"
                                            "end\n");
  r = test::run("feedsim", "run " + small + " --quiet --report " + dir + "/s.json");
  EXPECT_EQ(r.exit_code, 1) << r.err;  // nothing eaten: max_left(0.5) fails
  EXPECT_EQ(r.err.find("small.lua"), std::string::npos) << "the script's own checks failed: " << r.err;
  std::string json = test::readFile(dir + "/s.json");
  std::erase_if(json, [](char c) { return c == ' ' || c == '\n'; });  // the report is pretty-printed
  EXPECT_NE(json.find("\"food\":{\"initial\":53,\"on_plate\":53,\"on_spoon\":0,\"delivered\":0,\"spilled\":0,\"on_face\":0}"),
            std::string::npos) << json;
  EXPECT_NE(json.find("\"bites\":{\"attempted\":0,\"successful\":0,\"at_mouth\":0}"), std::string::npos) << json;
  EXPECT_NE(json.find("\"pace\":{\"start_s\":null,\"bite_times_s\":[],"), std::string::npos) << json;
  EXPECT_NE(json.find("\"name\":\"max_spilled(0)\",\"ok\":true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"name\":\"max_left(0.5)\",\"ok\":false"), std::string::npos) << json;
  // No bite attempted: the share of successful bites is not met.
  EXPECT_NE(json.find("\"name\":\"min_successful_bites(0.8)\",\"ok\":false,\"detail\":\"0of0bitesdelivered(0)\""),
            std::string::npos) << json;
}

}  // namespace
}  // namespace feedsim
