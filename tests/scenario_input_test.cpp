// What a scenario, a scene or a key log may not do, and the messages a user sees (issue 18):
// no file outside its folders without --allow-io (profiles, use_scene, the files a scene names), errors of the scenario
// API placed at the scenario's own line, durations that are not numbers, hangs and memory
// refused, options out of range.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_util.hpp"

namespace feedsim {
namespace {

namespace fs = std::filesystem;

struct ScenarioInput : ::testing::Test {
  std::string dir = test::tempDir();
  // Runs `text` as dir/x.lua with `options`.
  test::CommandResult run(const std::string& text, const std::string& options = "") {
    return test::run("feedsim", "run " + test::writeFile(dir + "/x.lua", text) + " --quiet " + options);
  }
  // Expects the run to fail (exit 1) with `message` among its errors.
  void expectError(const std::string& text, const std::string& message, const std::string& options = "") {
    const auto r = run(text, options);
    EXPECT_EQ(r.exit_code, 1) << text;
    EXPECT_NE(r.err.find(message), std::string::npos) << text << "\n" << r.err;
  }
};

TEST_F(ScenarioInput, ProfilesStayBelowTheScenariosFolder) {
  expectError("set_scene('user.profile', '" + dir + "/evil.profile')\nwait(0.1)\n",
              dir + "/x.lua:1: set_scene user.profile '" + dir + "/evil.profile': must be a relative path without '..'");
  expectError("set_scene('user.profile', '../evil.profile')\n", "x.lua:1: set_scene user.profile '../evil.profile'");
  EXPECT_FALSE(fs::exists(dir + "/evil.profile"));
  EXPECT_FALSE(fs::exists(fs::path(dir).parent_path() / "evil.profile"));
  // a scene's own profile likewise
  const std::string scene = test::writeFile(dir + "/s.lua", "return { user = { profile = '/tmp/p.profile' } }\n");
  expectError("wait(0.1)\n", scene + ": user.profile '/tmp/p.profile': must be a relative path", "--scene " + scene);
  // a key log's "# set:" without a "# profile:" header would read the file
  const std::string keys = test::writeFile(dir + "/k.keys", "# set: user.profile = \"/etc/passwd\"\n0 eat down\n");
  const auto k = test::run("feedsim", "replay " + keys + " --quiet");
  EXPECT_EQ(k.exit_code, 1);
  EXPECT_NE(k.err.find(keys + ":1: # set: user.profile '/etc/passwd': must be a relative path"), std::string::npos) << k.err;
}

TEST_F(ScenarioInput, UseSceneStaysInsideTheAllowedFoldersWithoutAllowIo) {
  expectError("use_scene('/etc/passwd')\nwait(0.1)\n",
              dir + "/x.lua:1: use_scene '/etc/passwd': must be a relative path without '..' (absolute paths and '..' need --allow-io)");
  expectError("\nuse_scene('../../etc/passwd')\n", "x.lua:2: use_scene '../../etc/passwd'");
  const auto ok = run("use_scene('" + std::string(FEEDSIM_SOURCE_DIR) + "/assets/scenes/default.lua')\nwait(0.1)\n", "--allow-io");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST_F(ScenarioInput, AKeyLogsSceneStaysInsideTheAllowedFoldersWithoutAllowIo) {
  const std::string scene = test::writeFile(dir + "/s.lua", test::readFile(std::string(FEEDSIM_SOURCE_DIR) + "/assets/scenes/default.lua"));
  auto replay = [&](const std::string& header, const std::string& options = "") {
    return test::run("feedsim", "replay " + test::writeFile(dir + "/k.keys", "# feedsim keys\n" + header + "0.1 eat down\n0.2 eat up\n") +
                                    " --quiet " + options);
  };
  const auto abs = replay("# scene: /etc/passwd\n");
  EXPECT_EQ(abs.exit_code, 1);
  EXPECT_NE(abs.err.find(dir + "/k.keys:2: # scene: '/etc/passwd': must be a relative path without '..'"), std::string::npos) << abs.err;
  EXPECT_NE(abs.err.find("--scene"), std::string::npos) << abs.err;
  const auto up = replay("# seed: 3\n# scene: ../" + fs::path(dir).filename().string() + "/s.lua\n");
  EXPECT_EQ(up.exit_code, 1);
  EXPECT_NE(up.err.find("k.keys:3: # scene: '../"), std::string::npos) << up.err;
  // the log's own folder, the data folder, --allow-io and --scene are accepted
  EXPECT_EQ(replay("# scene: s.lua\n").exit_code, 0);
  EXPECT_EQ(replay("# scene: assets/scenes/default.lua\n").exit_code, 0);
  EXPECT_EQ(replay("# scene: " + scene + "\n", "--allow-io").exit_code, 0);
  EXPECT_EQ(replay("# scene: /etc/passwd\n", "--scene " + scene).exit_code, 0);
}

TEST_F(ScenarioInput, SymbolicLinksLeadingOutAreRefused) {
  const std::string elsewhere = test::tempDir();
  test::writeFile(elsewhere + "/s.lua", "return {}\n");
  fs::create_directory_symlink(elsewhere, dir + "/out");
  expectError("use_scene('out/s.lua')\nwait(0.1)\n", dir + "/x.lua:1: use_scene 'out/s.lua': leads outside its folder (through a symbolic link)");
  expectError("set_scene('user.profile', 'out/p.profile')\n", "x.lua:1: set_scene user.profile 'out/p.profile': leads outside its folder");
  EXPECT_FALSE(fs::exists(elsewhere + "/p.profile"));
  // a profile that does not exist yet, below the folder, is fine
  const auto ok = run("set_scene('user.profile', 'mine/new.profile')\nwait(0.1)\n");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

// --allow-io reaches the scene loader: a scene's absolute URDF is refused by run, replay, demo
// and motion without it and loads with it; set_scene and "# set:" of a scene's file likewise.
TEST_F(ScenarioInput, TheFilesASceneNamesStayConfinedWithoutAllowIo) {
  const std::string urdf = std::string(FEEDSIM_SOURCE_DIR) + "/assets/jaco/j2n6s300.urdf";
  std::string text = test::readFile(std::string(FEEDSIM_SOURCE_DIR) + "/assets/scenes/default.lua");  // the default scene, its URDF absolute
  const std::string own = "\"assets/jaco/j2n6s300.urdf\"";
  ASSERT_NE(text.find(own), std::string::npos);
  text.replace(text.find(own), own.size(), "'" + urdf + "'");
  const std::string scene = test::writeFile(dir + "/s.lua", text);
  const std::string refused = scene + ": arm.urdf '" + urdf + "': must be a relative path without '..' (absolute paths and '..' need --allow-io)";
  expectError("wait(0.1)\n", refused, "--scene " + scene);
  const auto ok = run("wait(0.1)\n", "--scene " + scene + " --allow-io");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  for (const char* command : {"demo", "motion --scoop"}) {
    const auto r = test::run("feedsim", std::string(command) + " " + scene);
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_NE(r.err.find(refused), std::string::npos) << command << "\n" << r.err;
    EXPECT_EQ(test::run("feedsim", std::string(command) + " " + scene + " --allow-io").exit_code, 0) << command;
  }
  expectError("set_scene('arm.urdf', '" + urdf + "')\nwait(0.1)\n",
              dir + "/x.lua:1: set_scene arm.urdf '" + urdf + "': must be a relative path without '..'");
  expectError("set_scene('head.mesh', '../../etc/passwd')\n", dir + "/x.lua:1: set_scene head.mesh '../../etc/passwd'");
  const std::string keys = test::writeFile(dir + "/k.keys", "# set: arm.urdf = \"" + urdf + "\"\n0 eat down\n");
  const auto k = test::run("feedsim", "replay " + keys + " --quiet");
  EXPECT_EQ(k.exit_code, 1);
  EXPECT_NE(k.err.find(keys + ":1: # set: arm.urdf '" + urdf + "': must be a relative path"), std::string::npos) << k.err;
  EXPECT_EQ(test::run("feedsim", "replay " + keys + " --quiet --allow-io").exit_code, 0);
  // the command line's own --set is the user's: not confined
  const auto set = run("wait(0.1)\n", "--set arm.urdf='\"" + urdf + "\"'");
  EXPECT_EQ(set.exit_code, 0) << set.err;
}

TEST_F(ScenarioInput, ErrorsOfAScenarioInADeepFolderNameItsWholePath) {
  const std::string path = test::writeFile(dir + "/some-folders/with-rather-long-names/and-deeper/still/x.lua",
                                           "wait(0.1)\nlocal t = nil\nlocal y = t.x\n");
  ASSERT_GT(path.size(), 60u);
  const auto r = test::run("feedsim", "run " + path + " --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(path + ":3: attempt to index a nil value (local 't')"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("..." + path.substr(path.size() - 56)), std::string::npos) << r.err;  // Lua's cut name
}

TEST_F(ScenarioInput, ScenarioApiErrorsArePlacedAtTheScenariosLine) {
  expectError("wait(0.1)\npress('bogus')\n", dir + "/x.lua:2: key: unknown key 'bogus'");
  expectError("\nset_scene(5)\n", dir + "/x.lua:2: set_scene: expected a field name");
  expectError("wait(0.1)\nuse_scene('a.lua')\n", dir + "/x.lua:2: use_scene: the simulation has started");
  // Lua's own placeless messages get the scenario's line
  expectError("local function f() local ok, e = pcall(f) if not ok then error(e, 0) end end\nf()\n",
              dir + "/x.lua:1: C stack overflow");
  expectError("\ntable.sort({3, 2, 1}, function(a, b) wait(0.01) return a < b end)\n",
              dir + "/x.lua:2: attempt to yield across a C-call boundary");
}

TEST_F(ScenarioInput, AMissingSceneOptionIsNamedBeforeTheRun) {
  const auto r = run("wait(0.1)\n", "--scene " + dir + "/nothere.lua");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "feedsim: error: --scene " + dir + "/nothere.lua: no such scene file\n");
}

TEST_F(ScenarioInput, ABadSetOptionIsNamed) {
  expectError("wait(0.1)\n", "--set user.mode = \"press\": ", "--set user.mode='\"press\"'");
  expectError("wait(0.1)\n", "user.mode must be \"hold\" or \"toggle\" (got \"press\")", "--set user.mode='\"press\"'");
}

TEST_F(ScenarioInput, DurationsMustBeFiniteNumbers) {
  expectError("wait(0/0)\n", dir + "/x.lua:1: wait: seconds must be a finite number >= 0 (got ");
  expectError("wait(0.1)\npress('eat', 0/0)\n", dir + "/x.lua:2: press: seconds must be a finite number >= 0");
  expectError("wait(math.huge)\n", "wait: seconds must be a finite number >= 0 (got inf)");
  expectError("wait('1')\n", "wait: seconds must be a finite number >= 0 (got 1)");
}

TEST_F(ScenarioInput, AFolderIsNoScenario) {
  const auto r = test::run("feedsim", "run " + dir + " --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir + ": cannot open file: is a folder"), std::string::npos) << r.err;
}

TEST_F(ScenarioInput, HangsAndHugeAllocationsInSettingsAndScenesAreRefused) {
  // a --set value is Lua text: the backtracking pattern is refused before it runs (not hours later)
  expectError("wait(0.1)\n", "--set user.mode=('a'):rep(20000):match('.-.-.-.-.-b'): bad value for 'user.mode'",
              "--set \"user.mode=('a'):rep(20000):match('.-.-.-.-.-b')\"");
  const std::string scene = test::writeFile(dir + "/big.lua", "local s = ('x'):rep(2^32)\nreturn {}\n");
  expectError("wait(0.1)\n", scene + ":1: string.rep: a result of 4294967296 bytes is over the Lua memory limit", "--scene " + scene);
  expectError("setmetatable({}, { __gc = function() while true do end end })\n", "x.lua:1: setmetatable: __gc finalizers are not available");
}

TEST_F(ScenarioInput, ASeedOutOfRangeIsAnOptionError) {
  const auto r = run("wait(0.1)\n", "--seed 99999999999999999999");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "feedsim: error: --seed: 99999999999999999999 is too large (at most 2147483647)\n");
  const auto big = run("wait(0.1)\n", "--seed 2147483648");
  EXPECT_NE(big.err.find("--seed: 2147483648 is too large"), std::string::npos) << big.err;
}

}  // namespace
}  // namespace feedsim
