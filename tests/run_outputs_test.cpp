// The files `feedsim run` and `replay` write (src/cli/outputs.cpp): checked before the simulation
// starts, no file named twice or replacing an input, earlier files removed, each written
// atomically, and SIGINT/SIGTERM ending the run at the next tick with an interrupted report.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_util.hpp"

namespace feedsim {
namespace {

namespace fs = std::filesystem;

const char* kShort = "scripts/scenarios/refused.lua";  // a short scenario without food

TEST(RunOutputs, AnUnwritableOutputIsRefusedBeforeTheSimulation) {
  const std::string dir = test::tempDir();
  const auto r = test::run("feedsim", std::string("run ") + kShort + " --quiet --report " + dir + "/none/r.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "feedsim: error: --report " + dir + "/none/r.json: cannot write the report: the folder '" + dir +
                       "/none' does not exist\n");
  const auto f = test::run("feedsim", std::string("run ") + kShort + " --quiet --trace " + dir);
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_NE(f.err.find("--trace " + dir + ": cannot write the trace: is a folder"), std::string::npos) << f.err;
}

// The other commands' outputs: found unwritable before the work, and written through a
// temporary and a rename (an earlier file is replaced whole or not at all).
TEST(RunOutputs, BenchPlotAndViewOutputsAreCheckedFirstAndWrittenAtomically) {
  const std::string dir = test::tempDir();
  const auto b = test::run("feedsim", "bench --quick --only load --json " + dir + "/none/b.json");
  EXPECT_EQ(b.exit_code, 1);
  EXPECT_NE(b.err.find(dir + "/none/b.json: cannot write the figures: the folder '" + dir + "/none' does not exist"), std::string::npos)
      << b.err;
  EXPECT_EQ(b.out.find("load_ms"), std::string::npos) << "refused before any figure";
  const auto v = test::run("feedsim", "view --frames 1 --record " + dir + " --quiet");
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_NE(v.err.find(dir + ": cannot write the key log: is a folder"), std::string::npos) << v.err;
  const std::string svg = test::writeFile(dir + "/f.svg", "old");
  const auto p = test::run("feedsim", "plot scoop --svg " + svg);
  EXPECT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(test::readFile(svg).find("</svg>"), std::string::npos) << "replaced whole";
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"f.svg"}) << "no temporary left beside it";
}

TEST(RunOutputs, OneFileForTwoOutputsOrForAnInputIsRefused) {
  const std::string dir = test::tempDir();
  const auto r = test::run("feedsim", std::string("run ") + kShort + " --quiet --trace " + dir + "/x --report " + dir + "/./x");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--trace " + dir + "/x: the same file as --report (give each output its own file)"), std::string::npos)
      << r.err;
  const std::string keys = test::writeFile(dir + "/k.keys", "0 eat down\n0.2 eat up\n");
  const auto k = test::run("feedsim", "replay " + keys + " --quiet --keys-out " + keys);
  EXPECT_EQ(k.exit_code, 1);
  EXPECT_NE(k.err.find("the same file as the key log (an output may not replace an input)"), std::string::npos) << k.err;
  EXPECT_EQ(test::readFile(keys), "0 eat down\n0.2 eat up\n");
}

TEST(RunOutputs, AReportFromAnEarlierRunIsNeverLeftBehind) {
  const std::string dir = test::tempDir();
  const std::string report = test::writeFile(dir + "/r.json", "{\"ok\": true}\n");
  // refused before it starts: the earlier report is gone too
  auto r = test::run("feedsim", std::string("run ") + kShort + " --quiet --report " + report + " --trace " + dir + "/no/t.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(fs::exists(report));
  // a run that fails at its scene: this run's report, not the old one
  test::writeFile(report, "{\"ok\": true}\n");
  const std::string bad = test::writeFile(dir + "/bad.lua", "use_scene('missing.lua')\nwait(1)\n");
  r = test::run("feedsim", "run " + bad + " --quiet --report " + report);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(test::readFile(report).find("\"ok\": false"), std::string::npos);
  // outputs are written through a temporary beside them: none is left
  r = test::run("feedsim", std::string("run ") + kShort + " --quiet --report " + report + " --trace " + dir + "/t.csv --keys-out " +
                               dir + "/k.keys");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"bad.lua", "k.keys", "r.json", "t.csv"}));
}

TEST(RunOutputs, SigtermEndsTheRunAtTheNextTickWithAnInterruptedReport) {
  const std::string dir = test::tempDir();
  const std::string slow = test::writeFile(dir + "/slow.lua", "hold('eat')\nwait(3000)\n");
  const auto r = test::shell("(" + std::string(FEEDSIM_BIN_DIR) + "/feedsim run " + slow + " --quiet --report " + dir +
                             "/r.json --trace " + dir + "/t.csv --keys-out " + dir + "/k.keys & pid=$!; sleep 3; kill -TERM $pid; wait $pid; echo exit=$?)");
  EXPECT_NE(r.out.find("exit=143"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.err.find("interrupted by SIGTERM after "), std::string::npos) << r.err;
  const std::string json = test::readFile(dir + "/r.json");
  EXPECT_NE(json.find("\"ok\": false"), std::string::npos) << json;
  EXPECT_NE(json.find("\"interrupted\": true"), std::string::npos) << json;
  EXPECT_NE(test::readFile(dir + "/k.keys").find("eat down"), std::string::npos);
  const std::string trace = test::readFile(dir + "/t.csv");
  ASSERT_FALSE(trace.empty());
  EXPECT_EQ(trace.back(), '\n');  // complete rows
}

}  // namespace
}  // namespace feedsim
