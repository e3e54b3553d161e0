// The sequencer's host (engine/src/session/sequencer_host.hpp) with small entry scripts and an
// arm that only counts what it is told: the entry table is called for keys, ticks and safety
// stops, its events, states and recordings are kept; a Lua error is reported with file:line,
// stops the arm and ends the calls; entry scripts that return no usable table are named; a
// recording saves the user profile unless the session is told not to.
#include <gtest/gtest.h>

#include <filesystem>

#include "feedsim/profile.hpp"
#include "session/sequencer_host.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

// An arm that moves nowhere and counts pause() and jog() (the host's way to stop it).
class CountingArm final : public ArmInterface {
 public:
  Status moveTo(const std::string&, const std::vector<MoveLeg>&) override { return {}; }
  Status checkMove(const std::string&, const std::vector<MoveLeg>&) const override { return {}; }
  Status scoop(const ScoopPlan&) override { return {}; }
  Status regroup(const std::vector<RegroupPlan>&) override { return {}; }
  void pause() override { ++pauses; }
  void resume() override {}
  void stop(const std::string&) override {}
  void jog(const Twist& twist, TwistFrame frame) override {
    ++jogs;
    last_jog_zero = twist.v.isZero() && twist.w.isZero() && frame == TwistFrame::World;
  }
  bool busy() const override { return false; }
  bool paused() const override { return pauses > 0; }
  bool atRest() const override { return true; }
  std::string state() const override { return "hold"; }
  Result<Eigen::Isometry3d> tipPose(const std::string&) const override { return Eigen::Isometry3d::Identity(); }
  std::optional<std::string> stopReason() const override { return std::nullopt; }
  Eigen::Vector3d basePosition() const override { return Eigen::Vector3d::Zero(); }

  int pauses = 0, jogs = 0;
  bool last_jog_zero = false;
};

// Keys and ticks reported as events; the third tick fails at line 9.
constexpr const char* kEntry =
    "local host = require('feeding.host')\n"
    "local n = 0\n"
    "return {\n"
    "  key = function(name, down) host.emit('key', name .. (down and ' down' or ' up')) end,\n"
    "  tick = function()\n"
    "    n = n + 1\n"
    "    host.emit('tick', tostring(n))\n"
    "    host.set_state(n % 2 == 1 and 'odd' or 'even')\n"
    "    if n == 3 then error('boom') end\n"
    "  end,\n"
    "  safety_stop = function(detail) host.emit('heard', detail) end,\n"
    "}\n";

struct Fixture {
  SceneDef scene;
  CountingArm arm;
  double clock = 0.0;
  std::vector<SessionEvent> heard;  // what the session's listener got
  std::string dir = test::tempDir();

  Result<std::unique_ptr<SequencerHost>> host(const std::string& entry_text, SessionOptions o = {}) {
    o.entry = test::writeFile(dir + "/entry.lua", entry_text);
    SequencerHost::Links links;
    links.clock = [this] { return clock; };
    links.on_event = [this](const SessionEvent& e) { heard.push_back(e); };
    return SequencerHost::create(scene, o, arm, std::move(links));
  }
};

TEST(SequencerHost, CallsTheEntryTableAndKeepsWhatItReports) {
  Fixture f;
  auto h = f.host(kEntry);
  ASSERT_TRUE(h) << h.error().message;
  SequencerHost& host = *h.value();
  EXPECT_EQ(host.visited(), std::vector<std::string>{"idle"}) << "the state it starts in";
  f.clock = 0.25;
  host.key(Key::Eat, true);
  host.tick();
  f.clock = 0.5;
  host.key(Key::Eat, false);
  host.tick();
  host.safetyStop("arm touches the head: head / link_3 (1 N)");
  ASSERT_EQ(host.events().size(), 5u);
  EXPECT_EQ(host.events()[0].kind, "key");
  EXPECT_EQ(host.events()[0].detail, "eat down");
  EXPECT_EQ(host.events()[0].t, 0.25) << "stamped with the session's clock";
  EXPECT_EQ(host.events()[1].detail, "1");
  EXPECT_EQ(host.events()[2].detail, "eat up");
  EXPECT_EQ(host.events()[3].t, 0.5);
  EXPECT_EQ(host.events()[4].kind, "heard");
  EXPECT_EQ(host.events()[4].detail, "arm touches the head: head / link_3 (1 N)");
  EXPECT_EQ(f.heard.size(), host.events().size()) << "the session hears every event";
  EXPECT_EQ(host.state(), "even");
  EXPECT_EQ(host.visited(), (std::vector<std::string>{"idle", "odd", "even"}));
  EXPECT_TRUE(host.errors().empty());
  EXPECT_EQ(f.arm.pauses, 0);
}

TEST(SequencerHost, ALuaErrorIsReportedWithItsLineStopsTheArmAndEndsTheCalls) {
  Fixture f;
  auto h = f.host(kEntry);
  ASSERT_TRUE(h) << h.error().message;
  SequencerHost& host = *h.value();
  for (int k = 0; k < 3; ++k) host.tick();
  ASSERT_EQ(host.errors().size(), 1u);
  EXPECT_NE(host.errors()[0].find("entry.lua:9: boom"), std::string::npos) << host.errors()[0];
  EXPECT_NE(host.errors()[0].find("stack traceback:"), std::string::npos);
  EXPECT_EQ(host.events().back().kind, "error");
  EXPECT_EQ(host.events().back().detail.find('\n'), std::string::npos) << "the first line only";
  EXPECT_EQ(f.heard.back().kind, "error");
  EXPECT_EQ(f.arm.pauses, 1);
  EXPECT_EQ(f.arm.jogs, 1);
  EXPECT_TRUE(f.arm.last_jog_zero) << "the jog is ended as well";
  EXPECT_TRUE(host.failed());
  const std::size_t events = host.events().size();
  host.tick();
  host.key(Key::Gather, true);
  host.safetyStop("utensil presses the mouth");
  EXPECT_EQ(host.events().size(), events) << "the sequencer is not called again";
  EXPECT_EQ(host.errors().size(), 1u);
}

TEST(SequencerHost, TheInstructionBudgetEndsARunawayCall) {
  Fixture f;
  SessionOptions o;
  o.instruction_budget = 100'000;
  auto h = f.host("return { key = function() end, tick = function()\n  while true do end\nend }\n", o);
  ASSERT_TRUE(h) << h.error().message;
  h.value()->tick();
  ASSERT_EQ(h.value()->errors().size(), 1u);
  EXPECT_NE(h.value()->errors()[0].find("entry.lua:2: instruction budget of 100000 exceeded"), std::string::npos)
      << h.value()->errors()[0];
}

TEST(SequencerHost, AMissingSafetyStopFunctionIsNoError) {
  Fixture f;
  auto h = f.host("return { key = function() end, tick = function() end }\n");
  ASSERT_TRUE(h) << h.error().message;
  h.value()->safetyStop("arm touches the head");
  EXPECT_TRUE(h.value()->events().empty());
  EXPECT_TRUE(h.value()->errors().empty());
}

TEST(SequencerHost, EntryScriptsWithoutTheTableAreNamed) {
  Fixture f;
  auto h = f.host("return 42\n");
  ASSERT_FALSE(h);
  EXPECT_EQ(h.error().message, f.dir + "/entry.lua: must return a table with functions key(name, down) and tick()");
  h = f.host("return { key = function() end }\n");
  ASSERT_FALSE(h);
  EXPECT_EQ(h.error().message, f.dir + "/entry.lua: the returned table has no function 'tick'");
  h = f.host("return {\n  key = function( end\n}\n");
  ASSERT_FALSE(h);
  EXPECT_NE(h.error().message.find("entry.lua:2:"), std::string::npos) << h.error().message;
}

// Records a mouth from the key function, as the initialization does.
constexpr const char* kRecorder =
    "local host = require('feeding.host')\n"
    "return { tick = function() end, key = function()\n"
    "  assert(host.set_record{mouth = {0.05, 0.0, 1.15}, edge_points = 2})\n"
    "end }\n";

TEST(SequencerHost, ARecordingSavesTheProfileUnlessToldNotTo) {
  for (const bool write : {true, false}) {
    Fixture f;
    f.scene.dir = f.dir;
    f.scene.user.profile = "me.profile";
    SessionOptions o;
    o.write_profile = write;
    o.initial_profile = UserProfile{};  // not read from the file
    auto h = f.host(kRecorder, o);
    ASSERT_TRUE(h) << h.error().message;
    ASSERT_TRUE(h.value()->initialProfile());
    EXPECT_FALSE(h.value()->initialProfile()->mouth);
    h.value()->key(Key::Record, true);
    ASSERT_TRUE(h.value()->errors().empty()) << h.value()->errors()[0];
    ASSERT_TRUE(h.value()->record().mouth);
    EXPECT_EQ(*h.value()->record().mouth, Eigen::Vector3d(0.05, 0.0, 1.15));
    EXPECT_EQ(h.value()->record().edge_points, 2);
    ASSERT_TRUE(h.value()->profile().mouth) << "the profile now has the mouth";
    EXPECT_EQ(std::filesystem::exists(f.dir + "/me.profile"), write);
    if (!write) continue;
    auto saved = loadProfile(f.dir + "/me.profile");
    ASSERT_TRUE(saved) << saved.error().message;
    EXPECT_TRUE(saved.value() == h.value()->profile());
  }
}

TEST(SequencerHost, ABrokenProfileIsAnErrorNamingIt) {
  Fixture f;
  f.scene.dir = f.dir;
  f.scene.user.profile = "me.profile";
  test::writeFile(f.dir + "/me.profile", "mouth = what\n");
  auto h = f.host(kEntry);
  ASSERT_FALSE(h);
  EXPECT_NE(h.error().message.find("me.profile:1:"), std::string::npos) << h.error().message;
}

TEST(SequencerHost, WithoutAProfileNoneIsKeptOrWritten) {
  Fixture f;
  auto h = f.host(kRecorder);
  ASSERT_TRUE(h) << h.error().message;
  EXPECT_FALSE(h.value()->initialProfile());
  h.value()->key(Key::Record, true);
  EXPECT_TRUE(h.value()->record().mouth);
  EXPECT_FALSE(h.value()->profile().mouth) << "no profile file: nothing to keep it in";
}

}  // namespace
}  // namespace feedsim
