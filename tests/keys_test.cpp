// Tests for feedsim/keys.hpp: the .keys grammar, every error message, header, round trips.
#include <bit>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "test_util.hpp"

#include "feedsim/keys.hpp"

namespace {

using feedsim::Key;
using feedsim::KeyEvent;
using feedsim::KeyLog;
using feedsim::parseKeys;

// The error message of parsing `text` as "lunch.keys" ("" if it parsed).
std::string errorOf(const std::string& text) {
  const auto r = parseKeys(text, "lunch.keys");
  return r ? "" : r.error().message;
}

TEST(Keys, NamesRoundTrip) {
  for (Key k : feedsim::kAllKeys) {
    const auto back = feedsim::keyFromName(feedsim::keyName(k));
    ASSERT_TRUE(back.has_value()) << feedsim::keyName(k);
    EXPECT_EQ(*back, k);
  }
  EXPECT_STREQ(feedsim::keyName(Key::Eat), "eat");
  EXPECT_STREQ(feedsim::keyName(Key::JogNegRz), "jog-rz");
  EXPECT_FALSE(feedsim::keyFromName("EAT").has_value());
  EXPECT_FALSE(feedsim::keyFromName("").has_value());
}

TEST(Keys, JogDirections) {
  EXPECT_FALSE(feedsim::isJog(Key::Eat));
  EXPECT_FALSE(feedsim::isJog(Key::Gather));
  EXPECT_FALSE(feedsim::isJog(Key::Record));
  EXPECT_TRUE(feedsim::jogDirection(Key::Record).isZero());
  const std::pair<Key, int> cases[] = {{Key::JogPosX, 1},  {Key::JogNegX, -1},  {Key::JogPosY, 2},  {Key::JogNegY, -2},
                                       {Key::JogPosZ, 3},  {Key::JogNegZ, -3},  {Key::JogPosRx, 4}, {Key::JogNegRx, -4},
                                       {Key::JogPosRy, 5}, {Key::JogNegRy, -5}, {Key::JogPosRz, 6}, {Key::JogNegRz, -6}};
  for (const auto& [key, signed_axis] : cases) {
    EXPECT_TRUE(feedsim::isJog(key));
    Eigen::Matrix<double, 6, 1> want = Eigen::Matrix<double, 6, 1>::Zero();
    want[std::abs(signed_axis) - 1] = signed_axis > 0 ? 1.0 : -1.0;
    EXPECT_EQ(feedsim::jogDirection(key), want) << feedsim::keyName(key);
  }
}

TEST(Keys, ParsesEventsCommentsAndBlankLines) {
  const auto r = parseKeys(
      "# a comment\n"
      "\n"
      "0 eat down\n"
      "  0.5\teat   up   # released\n"
      "\t\n"
      "0.5 jog+rz down\r\n"
      "2 jog+rz up\n"
      "1e1 gather down",
      "lunch.keys");
  ASSERT_TRUE(r) << r.error().message;
  const auto& e = r->events;
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ(e[0], (KeyEvent{0.0, Key::Eat, true, 0}));
  EXPECT_EQ(e[1], (KeyEvent{0.5, Key::Eat, false, 0}));
  EXPECT_EQ(e[2], (KeyEvent{0.5, Key::JogPosRz, true, 0}));
  EXPECT_EQ(e[3], (KeyEvent{2.0, Key::JogPosRz, false, 0}));
  EXPECT_EQ(e[4], (KeyEvent{10.0, Key::Gather, true, 0}));
  EXPECT_EQ(e[0].line, 3);
  EXPECT_EQ(e[1].line, 4);
  EXPECT_EQ(e[4].line, 8);
  EXPECT_FALSE(r->scene.has_value());
  EXPECT_FALSE(r->seed.has_value());
  EXPECT_TRUE(parseKeys("", "x.keys")->events.empty());
}

TEST(Keys, EveryErrorNamesFileAndLine) {
  EXPECT_EQ(errorOf("0 eat down\n1 eat up\n2 eta down\n"), "lunch.keys:3: unknown key 'eta' (did you mean 'eat'?)");
  EXPECT_EQ(errorOf("1 jog+w down\n"), "lunch.keys:1: unknown key 'jog+w' (did you mean 'jog+x'?)");
  EXPECT_EQ(errorOf("1 GATHER down\n"), "lunch.keys:1: unknown key 'GATHER' (did you mean 'gather'?)");
  EXPECT_EQ(errorOf("1 recrod down\n"), "lunch.keys:1: unknown key 'recrod' (did you mean 'record'?)");
  EXPECT_EQ(errorOf("1 sandwich down\n"), "lunch.keys:1: unknown key 'sandwich'");
  EXPECT_EQ(errorOf("0 eat down\n1 eat up\n\n# c\n1.5 gather down\n1.2 gather up\n"),
            "lunch.keys:6: time 1.2 is before the previous event's 1.5");
  EXPECT_EQ(errorOf("1 eat press\n"), "lunch.keys:1: unknown action 'press' (expected down or up)");
  EXPECT_EQ(errorOf("1 eat\n"), "lunch.keys:1: expected TIME KEY ACTION");
  EXPECT_EQ(errorOf("1 eat down now\n"), "lunch.keys:1: expected TIME KEY ACTION");
  EXPECT_EQ(errorOf("\n\neat\n"), "lunch.keys:3: expected TIME KEY ACTION");
  EXPECT_EQ(errorOf("x eat down\n"), "lunch.keys:1: bad time 'x'");
  EXPECT_EQ(errorOf("1.5s eat down\n"), "lunch.keys:1: bad time '1.5s'");
  EXPECT_EQ(errorOf("inf eat down\n"), "lunch.keys:1: bad time 'inf'");
  EXPECT_EQ(errorOf("nan eat down\n"), "lunch.keys:1: bad time 'nan'");
  EXPECT_EQ(errorOf("+1 eat down\n"), "lunch.keys:1: bad time '+1'");
  EXPECT_EQ(errorOf("-1 eat down\n"), "lunch.keys:1: bad time '-1' (must be >= 0)");
  EXPECT_EQ(errorOf("0 eat down\n1 eat down\n"), "lunch.keys:2: 'eat down' while eat is already down");
  EXPECT_EQ(errorOf("0 jog-ry up\n"), "lunch.keys:1: 'jog-ry up' while jog-ry is not down");
  EXPECT_EQ(errorOf("0 eat down\n1 eat up\n2 eat up\n"), "lunch.keys:3: 'eat up' while eat is not down");
}

TEST(Keys, PressStateIsPerKeyAndHeldKeysMayEndTheLog) {
  EXPECT_EQ(errorOf("0 eat down\n0 gather down\n0 eat up\n0 eat down\n"), "");
}

TEST(Keys, NegativeZeroReadsAsZero) {
  const auto r = parseKeys("-0 eat down\n", "x.keys");
  ASSERT_TRUE(r);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(r->events[0].t), 0u);
}

TEST(Keys, Header) {
  const auto r = parseKeys(
      "# feedsim keys\n# scene: assets/scenes/default.lua  \n# seed: 1\n0 eat down\n# seed: 7\n# scene: other\n",
      "x.keys");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->scene, "assets/scenes/default.lua");
  EXPECT_EQ(r->seed, 1u);  // header comments after the first event are plain comments
  const auto big = parseKeys("# seed: 18446744073709551615\n", "x.keys");
  ASSERT_TRUE(big);
  EXPECT_EQ(big->seed, UINT64_MAX);
  EXPECT_FALSE(parseKeys("# scenery: x\n# seedling: y\n", "x.keys")->scene.has_value());
}

TEST(Keys, HeaderErrors) {
  EXPECT_EQ(errorOf("# feedsim keys\n# seed: -1\n"), "lunch.keys:2: bad seed '-1' (expected a non-negative integer)");
  EXPECT_EQ(errorOf("# seed: one\n"), "lunch.keys:1: bad seed 'one' (expected a non-negative integer)");
  EXPECT_EQ(errorOf("# seed: 1.5\n"), "lunch.keys:1: bad seed '1.5' (expected a non-negative integer)");
  EXPECT_EQ(errorOf("# seed:\n"), "lunch.keys:1: bad seed '' (expected a non-negative integer)");
  EXPECT_EQ(errorOf("# seed: 18446744073709551616\n"),
            "lunch.keys:1: bad seed '18446744073709551616' (expected a non-negative integer)");
  EXPECT_EQ(errorOf("# seed: 1\n# seed: 2\n"), "lunch.keys:2: second '# seed:' header (first on line 1)");
  EXPECT_EQ(errorOf("# scene: a\n\n# scene: b\n"), "lunch.keys:3: second '# scene:' header (first on line 1)");
  EXPECT_EQ(errorOf("# scene: \n"), "lunch.keys:1: empty scene in the '# scene:' header");
}

TEST(Keys, FormatWritesHeaderAndEvents) {
  KeyLog log;
  log.scene = "assets/scenes/default.lua";
  log.seed = 1;
  log.events = {{0.0, Key::Eat, true, 0}, {0.1 + 0.2, Key::Eat, false, 0}, {1e-7, Key::JogNegRx, true, 0}};
  EXPECT_EQ(feedsim::formatKeys(log),
            "# feedsim keys\n# scene: assets/scenes/default.lua\n# seed: 1\n"
            "0 eat down\n0.30000000000000004 eat up\n1e-07 jog-rx down\n");
  EXPECT_EQ(feedsim::formatKeys(KeyLog{}), "# feedsim keys\n");
}

// Random valid logs with awkward times read back bit for bit.
TEST(Keys, RoundTripIsExact) {
  std::mt19937 rng(20240611);
  const double awkward[] = {0.1 + 0.2, 1e-7, 12345.678901234567, 1.0 / 3.0, 5e-324, 0.7, 1e6 + 0.1};
  for (int trial = 0; trial < 50; ++trial) {
    KeyLog log;
    if (trial % 2) log.scene = "assets/scenes/s" + std::to_string(trial) + ".lua";
    if (trial % 3) log.seed = static_cast<std::uint64_t>(rng()) << 20;
    bool held[std::size(feedsim::kAllKeys)] = {};
    double t = 0.0;
    for (int i = 0; i < 40; ++i) {
      const int step = static_cast<int>(rng() % 4);
      if (step == 1) t += awkward[rng() % std::size(awkward)];
      if (step == 2) t += std::uniform_real_distribution<double>(0.0, 3.0)(rng);
      const std::size_t k = rng() % std::size(feedsim::kAllKeys);
      log.events.push_back({t, feedsim::kAllKeys[k], !held[k], 0});
      held[k] = !held[k];
    }
    const std::string text = feedsim::formatKeys(log);
    const auto back = parseKeys(text, "rt.keys");
    ASSERT_TRUE(back) << back.error().message << "\n" << text;
    EXPECT_TRUE(*back == log) << text;
    ASSERT_EQ(back->events.size(), log.events.size());
    const int header = 1 + (log.scene ? 1 : 0) + (log.seed ? 1 : 0);
    for (std::size_t i = 0; i < log.events.size(); ++i) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(back->events[i].t), std::bit_cast<std::uint64_t>(log.events[i].t));
      EXPECT_EQ(back->events[i].line, header + 1 + static_cast<int>(i));
    }
    EXPECT_EQ(feedsim::formatKeys(*back), text);
  }
}

TEST(Keys, EqualityIgnoresLineOnly) {
  EXPECT_EQ((KeyEvent{1.0, Key::Eat, true, 3}), (KeyEvent{1.0, Key::Eat, true, 9}));
  EXPECT_NE((KeyEvent{1.0, Key::Eat, true, 3}), (KeyEvent{1.0, Key::Eat, false, 3}));
  EXPECT_NE((KeyEvent{1.0, Key::Eat, true, 3}), (KeyEvent{1.0, Key::Gather, true, 3}));
  EXPECT_NE((KeyEvent{1.0, Key::Eat, true, 3}), (KeyEvent{std::nextafter(1.0, 2.0), Key::Eat, true, 3}));
  KeyLog a, b;
  b.seed = 0;
  EXPECT_FALSE(a == b);
}

TEST(Keys, LoadsFilesAndNamesThePath) {
  const std::string dir = feedsim::test::tempDir();
  const std::string good = feedsim::test::writeFile(dir + "/good.keys", "# seed: 3\n0 record down\n0.25 record up\n");
  const auto r = feedsim::loadKeysFile(good);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->seed, 3u);
  EXPECT_EQ(r->events.size(), 2u);
  const std::string bad = feedsim::test::writeFile(dir + "/bad.keys", "0 record down\n0.25 recor up\n");
  const auto e = feedsim::loadKeysFile(bad);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().message, bad + ":2: unknown key 'recor' (did you mean 'record'?)");
  const auto missing = feedsim::loadKeysFile(dir + "/missing.keys");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, dir + "/missing.keys: cannot read key log");
  const auto folder = feedsim::loadKeysFile(dir);
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().message, dir + ": cannot read key log");
}

TEST(Keys, AHugeKeyNameIsCutWithoutASuggestion) {
  const std::string name(100'000'000 / 1600, 'x');  // 62,500 bytes: under the line limit
  EXPECT_EQ(errorOf("0 " + name + " down\n"), "lunch.keys:1: unknown key '" + std::string(32, 'x') + "...' (62500 characters)");
  EXPECT_EQ(errorOf("0 eatt down\n"), "lunch.keys:1: unknown key 'eatt' (did you mean 'eat'?)");
}

TEST(Keys, LinesOverTheLimitAreRefused) {
  const std::string huge(100'000'000, 'k');  // the 100 MB key name of issue 18
  EXPECT_EQ(errorOf("# feedsim keys\n0 " + huge + " down\n"),
            "lunch.keys:2: line of 100000007 bytes is over the limit of 65536 bytes");
}

}  // namespace
