// The benchmark kit (bench/kit) and `feedsim bench`: the power-law fit, the sweep's heaps, a
// timed run whose floor replays it bit for bit phase by phase, and the command's JSON with every
// figure (values present and of the right type; no timings are asserted).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "feedsim/scene_model.hpp"
#include "kit/floor.hpp"
#include "kit/scaling.hpp"
#include "test_util.hpp"

namespace feedsim::bench {
namespace {

TEST(BenchKit, PowerLawExponentIsTheLogLogSlope) {
  std::vector<std::pair<double, double>> xy;
  for (double x : {300.0, 1000.0, 3000.0}) xy.emplace_back(x, 7.0 * std::pow(x, 1.1));
  EXPECT_NEAR(powerLawExponent(xy), 1.1, 1e-12);
  xy = {{300, 10}, {1000, 10}, {3000, 10}};
  EXPECT_NEAR(powerLawExponent(xy), 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(powerLawExponent({{300, 10}})));
  EXPECT_TRUE(std::isnan(powerLawExponent({{300, 10}, {300, 20}})));
  EXPECT_TRUE(std::isnan(powerLawExponent({{0, 10}, {300, 20}})));  // x = 0 has no logarithm: left out
}

TEST(BenchKit, TheSweepsHeapsHaveTheirCountsAndStayLow) {
  for (int n : {0, 1, 100, 300, 1000, 1857, 3000}) {
    FoodDef f;
    f.volume_ml = foodVolumeMl(f, n);
    EXPECT_EQ(foodParticleCount(f), n);
  }
  auto def = loadSceneFile(defaultScenePath(), heapSettings(3000));
  ASSERT_TRUE(def.ok()) << def.error().message;
  EXPECT_EQ(foodParticleCount(def->food), 3000);
  const Eigen::Isometry3d T = def->plate.pose.transform();
  double top = 0;
  for (const Eigen::Vector3d& p : foodLayout(def->food, def->plate.shape, T, 1)) top = std::max(top, (T.inverse() * p).z());
  EXPECT_LT(top, 0.03);  // five layers, as the default meal on the default plate
}

TEST(BenchKit, TheFloorReplaysATimedRunBitForBitPhaseByPhase) {
  RunOptions o;
  o.write_profile = false;
  o.settings = heapSettings(100);
  int ticks = 0;
  o.after_tick = [&](const Session&) { return ++ticks < 250; };  // 2.5 s
  auto run = runTimed(FEEDSIM_SOURCE_DIR "/bench/scenarios/bite.lua", o);
  ASSERT_TRUE(run->result.errors.empty()) << run->result.errors.front();
  EXPECT_EQ(run->result.meal.food.initial, 100);
  const long per_s = std::lround(1.0 / ControllerDef{}.physics_dt);  // physics steps a simulated second
  EXPECT_EQ(run->log.steps(), 5 * per_s / 2);
  EXPECT_EQ(run->phases.get("idle").steps, per_s);  // the bite's first second
  EXPECT_GT(run->phases.get("to_plate").steps, 0);
  EXPECT_EQ(run->phases.total().steps, run->log.steps());
  EXPECT_GT(run->tick_wall_s, 0.0);
  EXPECT_GT(run->rtfCpu(), 0.0);
  auto floor = replayFloor(*run, false);
  ASSERT_TRUE(floor.ok()) << floor.error().message;
  EXPECT_TRUE(floor->identical);
  EXPECT_EQ(floor->steps, run->log.steps());
  for (const PhaseTime& p : run->phases.phases()) EXPECT_EQ(floor->phases.get(p.name).steps, p.steps) << p.name;
  auto tracked = replayFloor(*run, true);  // contact reporting does not change the physics
  ASSERT_TRUE(tracked.ok());
  EXPECT_TRUE(tracked->identical);
}

// The value of "key" in JSON text: the text after the colon up to the end of the line.
std::string value(const std::string& json, const std::string& key) {
  std::smatch m;
  return std::regex_search(json, m, std::regex("\n  \"" + key + "\": ([^\n]*)\n")) ? m[1].str() : "(missing)";
}

TEST(BenchCommand, QuickWritesEveryFigure) {
  const std::string json = test::tempDir() + "/bench.json";
  const auto r = test::run("feedsim", "bench --quick --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("meal real-time factor"), std::string::npos) << r.out;
  const std::string text = test::readFile(json);
  const std::regex number("-?[0-9][0-9.e+-]*,?");
  for (const char* k : {"meal_rtf", "floor_rtf", "overhead_ratio", "scaling_exponent", "load_ms", "contacts_idle_us",
                        "contacts_scoop_us", "physics_step_s", "meal_rtf_cpu", "overhead_ratio_cpu"})
    EXPECT_TRUE(std::regex_match(value(text, k), number)) << k << ": " << value(text, k);
  EXPECT_EQ(value(text, "physics_step_s"), "0.0033333333333333335,");
  EXPECT_EQ(value(text, "step_us"), "{");
  for (const char* n : {"0", "100", "300"})
    EXPECT_TRUE(std::regex_search(text, std::regex("\"step_us\": \\{[^}]*\"" + std::string(n) + "\": -?[0-9]"))) << n;
  EXPECT_NE(text.find("\"floor_identical\": true"), std::string::npos);
  // A shortened meal and a sweep that misses 300..3000 are not the targets' runs: no verdict.
  EXPECT_NE(r.out.find("(partial meal)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(counts miss 300..3000)"), std::string::npos) << r.out;
  for (const char* k : {"meal_rtf", "overhead_ratio", "scaling_exponent", "fidelity"})
    EXPECT_TRUE(std::regex_search(text, std::regex("\"targets\": \\{[^}]*\"" + std::string(k) + "\": \"no verdict\""))) << k;
  // The fidelity figure: two seeds (one process each) of a bite, each seed's metrics and their
  // means with intervals.
  for (const char* k : {"\"seed\": 1", "\"seed\": 2", "\"spilled\": ", "\"left\": ", "\"particles_per_bite\": ", "\"bites_per_min\": ",
                        "\"safety_stops\": 0", "\"max_plate_force_n\": ", "\"max_mouth_force_n\": ", "\"rtf\": ", "\"lo\": ", "\"hi\": "})
    EXPECT_NE(text.find(k), std::string::npos) << k;
  EXPECT_TRUE(std::regex_search(text, std::regex("\"summary\": \\{\\s*\"spilled\": \\{\\s*\"mean\": [0-9]")));
  EXPECT_TRUE(std::regex_search(text, std::regex("\"targets\": \\{[^}]*\"load_ms\": \"(met|short)\"")));
}

TEST(BenchCommand, OnlyMeasuresWhatIsAskedAndBadOptionsAreErrors) {
  const std::string json = test::tempDir() + "/load.json";
  const auto r = test::run("feedsim", "bench --only load --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = test::readFile(json);
  EXPECT_TRUE(std::regex_match(value(text, "load_ms"), std::regex("[0-9][0-9.e+-]*,")));
  EXPECT_EQ(value(text, "meal_rtf"), "null,");
  EXPECT_EQ(value(text, "step_us"), "null,");
  const auto bad = test::run("feedsim", "bench --only dinner");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--only: unknown figure 'dinner'"), std::string::npos) << bad.err;
  const auto counts = test::run("feedsim", "bench --counts 10,x");
  EXPECT_EQ(counts.exit_code, 1);
  EXPECT_NE(counts.err.find("--counts: item 2 'x' is not a number"), std::string::npos) << counts.err;
  const auto time = test::run("feedsim", "bench --meal-time -3");
  EXPECT_EQ(time.exit_code, 1);
  EXPECT_NE(time.err.find("--meal-time"), std::string::npos) << time.err;
  const auto soak = test::run("feedsim", "bench --only soak --soak-minutes 0");
  EXPECT_EQ(soak.exit_code, 1);
  EXPECT_NE(soak.err.find("--soak-minutes: expected one number of minutes in (0, 1440]"), std::string::npos) << soak.err;
}

// A one-minute soak (the figure's plumbing; the 2-hour figures are in docs/reliability.md §4):
// memory sampled, the trace scanned, the limits checked, no verdict for a shortened soak.
TEST(BenchCommand, ASoakWritesItsFigures) {
  const std::string json = test::tempDir() + "/soak.json";
  const auto r = test::run("feedsim", "bench --only soak --soak-minutes 1 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("soak: memory growth after baseline"), std::string::npos) << r.out;
  const std::string text = test::readFile(json);
  EXPECT_EQ(value(text, "soak_non_finite"), "0,");
  EXPECT_EQ(value(text, "soak_outside_limits"), "0,");
  EXPECT_TRUE(std::regex_match(value(text, "soak_rss_growth"), std::regex("-?[0-9][0-9.e+-]*,"))) << value(text, "soak_rss_growth");
  for (const char* k : {"\"meals\": 1,", "\"rss_baseline_kb\": ", "\"rss_samples\": [", "\"trace_rows\": ", "\"errors\": []"})
    EXPECT_NE(text.find(k), std::string::npos) << k << "\n" << text;
  EXPECT_TRUE(std::regex_search(text, std::regex("\"trace_rows\": [1-9][0-9]{3}"))) << text;  // 6000 ticks in a minute
  EXPECT_TRUE(std::regex_search(text, std::regex("\"targets\": \\{[^}]*\"soak\": \"no verdict\""))) << text;
}

}  // namespace
}  // namespace feedsim::bench
