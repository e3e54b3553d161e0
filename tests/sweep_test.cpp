// feedsim sweep (src/commands/sweep.cpp, src/cli/sweep_*.cpp, docs/sweeps.md): spec errors name the
// file and the key, the expansion and the emitted commands are the same for the same spec, runs
// resume (a finished report is kept, a truncated one rerun), the summary's intervals, collect
// merging folders, SIGTERM, and the heat map's bytes. The runs are tests/sweeps/tiny.lua: half a
// second with nothing pressed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "feedsim/data_file.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

namespace fs = std::filesystem;

std::string tiny() { return fs::absolute("tests/sweeps/tiny.lua").string(); }

std::string spec(const std::string& dir, const std::string& body, const std::string& name = "spec.lua") {
  return test::writeFile(dir + "/" + name, "return {\n  scenario = 'tests/sweeps/tiny.lua',\n" + body + "\n}\n");
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SweepSpec, ErrorsNameTheFileAndTheKey) {
  const std::string dir = test::tempDir();
  const struct {
    const char* body;
    const char* error;
  } cases[] = {
      {"gird = {}", "spec.lua: unknown key 'gird'"},
      {"grid = { ['plate.inner_radius'] = {} }", "spec.lua: grid.plate.inner_radius: expected a non-empty list of values"},
      {"grid = {}", "spec.lua: grid: expected a non-empty table of FIELD = {values...}"},
      {"grid = { ['plate.inner_radius'] = { 0.1, {} } }", "spec.lua: grid.plate.inner_radius[2]: a list value must be a non-empty list of numbers"},
      {"grid = { ['plate..x'] = { 1 } }", "spec.lua: grid.plate..x: 'plate..x' is not a scene field name"},
      {"seeds = 0", "spec.lua: seeds: must be a whole number in 1..10000"},
      {"seeds = { 1, 1 }", "spec.lua: seeds[2]: repeats seed 1"},
      {"random = { n = 2, fields = { ['head.pose.xyz'] = { lo = { 0, 0 }, hi = { 1, 1, 1 } } } }",
       "spec.lua: random.fields.head.pose.xyz: lo and hi must both be numbers or lists of one length"},
      {"random = { n = 2, fields = { ['plate.inner_radius'] = { lo = 0.2, hi = 0.1 } } }",
       "spec.lua: random.fields.plate.inner_radius: lo must not be above hi (component 1: 0.2 > 0.1)"},
      {"random = { fields = { ['plate.inner_radius'] = { lo = 0.1, hi = 0.2 } } }", "spec.lua: random.n: missing"},
      {"random = { n = 1, fields = { x = { lo = 1, hi = 2, mid = 1 } } }", "spec.lua: unknown key 'random.fields.x.mid'"},
      {"grid = { ['plate.inner_radius'] = { 0.1 } }, set = { ['plate.inner_radius'] = 0.1 }",
       "spec.lua: set.plate.inner_radius: also varied by the grid or the random sample"},
      {"grid = { ['plate.inner_radius'] = { 0.09, -1 } }", "spec.lua: configuration 2 (plate.inner_radius = -1): "},
      {"grid = { ['plate.raduis'] = { 0.1 } }", "spec.lua: configuration 1 (plate.raduis = 0.1): "},
      {"grid = { ['plate.inner_radius'] = { 0.1, 0.1 } }", "spec.lua: configurations 1 and 2 are the same (plate.inner_radius = 0.1)"},
      {"grid = { x = io.open('/etc/passwd') }", "spec.lua:3: "},
  };
  for (const auto& c : cases) {
    const std::string file = spec(dir, c.body);
    const auto r = test::run("feedsim", "sweep " + file + " --out " + dir + "/out --quiet");
    EXPECT_EQ(r.exit_code, 1) << c.body;
    EXPECT_NE(r.err.find(c.error), std::string::npos) << c.body << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir + "/out/summary.json")) << c.body;
  }
  const auto missing = test::run("feedsim", "sweep " + test::writeFile(dir + "/m.lua", "return { scenario = 'nope.lua' }") + " --quiet");
  EXPECT_NE(missing.err.find("m.lua: scenario: no such file 'nope.lua'"), std::string::npos) << missing.err;
  const auto plate = test::run("feedsim", "sweep " + spec(dir, "grid = { ['plate.inner_radius'] = { 0.09, -1 } }") + " --out " + dir + "/out --quiet");
  EXPECT_NE(plate.err.find("plate.inner_radius must be > 0"), std::string::npos) << plate.err;
  const auto jobs = test::run("feedsim", "sweep " + spec(dir, "") + " --jobs 0");
  EXPECT_NE(jobs.err.find("--jobs: expected a whole number 1..1024 (got '0')"), std::string::npos) << jobs.err;
}

TEST(SweepSpec, ItsFilesStayInsideTheAllowedFoldersWithoutAllowIo) {
  const std::string dir = test::tempDir();
  auto sweep = [&](const std::string& text, const std::string& options = "") {
    return test::run("feedsim", "sweep " + test::writeFile(dir + "/spec.lua", text) + " --out " + dir + "/out --quiet --emit-jobs " + dir +
                                    "/jobs.txt " + options);
  };
  const struct {
    std::string text, error;
  } cases[] = {
      {"return { scenario = '" + tiny() + "' }\n", "spec.lua: scenario '" + tiny() + "': must be a relative path without '..'"},
      {"return { scenario = 'tests/sweeps/tiny.lua', scene = '/etc/passwd' }\n", "spec.lua: scene '/etc/passwd': must be a relative path"},
      {"return { scenario = 'tests/sweeps/tiny.lua', set = { ['user.profile'] = '/tmp/evil.profile' } }\n",
       "spec.lua: set.user.profile '/tmp/evil.profile': must be a relative path"},
      {"return { scenario = 'tests/sweeps/tiny.lua', grid = { ['arm.urdf'] = { 'assets/jaco/j2n6s300.urdf', '../x.urdf' } } }\n",
       "spec.lua: grid.arm.urdf[2] '../x.urdf': must be a relative path"},
      {"return { scenario = 'tests/sweeps/tiny.lua', random = { n = 1, fields = { ['head.mesh'] = { values = { '/etc/passwd' } } } } }\n",
       "spec.lua: random.fields.head.mesh.values[1] '/etc/passwd': must be a relative path"},
      {"return { scenario = 'tests/sweeps/tiny.lua', set = { ['user.profile'] = 'elsewhere/p.profile' } }\n",
       "spec.lua: set.user.profile 'elsewhere/p.profile': leads outside its folder"},
  };
  fs::create_directory_symlink(test::tempDir(), dir + "/elsewhere");
  for (const auto& c : cases) {
    const auto r = sweep(c.text);
    EXPECT_EQ(r.exit_code, 1) << c.text;
    EXPECT_NE(r.err.find(c.error), std::string::npos) << c.text << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir + "/jobs.txt"));
  // trusted: the runs get --allow-io too
  const auto ok = sweep("return { scenario = '" + tiny() + "' }\n", "--allow-io");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(test::readFile(dir + "/jobs.txt").find(" --allow-io "), std::string::npos);
}

TEST(SweepSpec, DataFilesAreSandboxedAndSorted) {
  const std::string dir = test::tempDir();
  auto d = loadDataFile(test::writeFile(dir + "/d.lua", "return { b = 2, a = { 1, 'x', true }, c = { z = 1 } }"));
  ASSERT_TRUE(d) << d.error().message;
  ASSERT_EQ(d->fields.size(), 3u);
  EXPECT_EQ(d->fields[0].first, "a");
  EXPECT_EQ(d->fields[0].second.items.size(), 3u);
  EXPECT_EQ(d->fields[0].second.items[1].text, "x");
  EXPECT_EQ(d->find("b")->number, 2.0);
  auto f = loadDataFile(test::writeFile(dir + "/f.lua", "return { a = print }"));
  ASSERT_FALSE(f);
  EXPECT_NE(f.error().message.find("f.lua: a: a function is not data"), std::string::npos) << f.error().message;
  auto k = loadDataFile(test::writeFile(dir + "/k.lua", "return { [0.5] = 1 }"));
  ASSERT_FALSE(k);
  EXPECT_NE(k.error().message.find("keys must be strings"), std::string::npos) << k.error().message;
  auto n = loadDataFile(test::writeFile(dir + "/n.lua", "return 3"));
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().message.find("n.lua: must return a table (got number)"), std::string::npos);
  auto io = loadDataFile(test::writeFile(dir + "/io.lua", "local f = io.open('/etc/passwd')\nreturn {}"));
  ASSERT_FALSE(io);
  EXPECT_NE(io.error().message.find("io.lua:1:"), std::string::npos) << io.error().message;
}

TEST(Sweep, TheSameSpecEmitsTheSameCommands) {
  const std::string dir = test::tempDir();
  const std::string file = spec(dir,
                                "seeds = 2,\n"
                                "grid = { ['plate.inner_radius'] = { 0.08, 0.105 }, ['user.mode'] = { 'hold', 'toggle' } },\n"
                                "random = { n = 3, seed = 7, fields = { ['head.pose.xyz'] = { lo = { -0.12, -0.01, 1.19 }, hi = { -0.08, 0.01, 1.21 } } } }");
  const auto a = test::run("feedsim", "sweep " + file + " --out " + dir + "/o --emit-jobs " + dir + "/a.txt");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.out.find("12 configurations x 2 seeds: 24 commands"), std::string::npos) << a.out;
  ASSERT_EQ(test::run("feedsim", "sweep " + file + " --out " + dir + "/o --emit-jobs " + dir + "/b.txt --quiet").exit_code, 0);
  const std::string jobs = test::readFile(dir + "/a.txt");
  EXPECT_EQ(jobs, test::readFile(dir + "/b.txt"));
  EXPECT_EQ(count(jobs, "\n"), 24u);
  EXPECT_EQ(count(jobs, std::string(FEEDSIM_BIN_DIR) + "/feedsim run " + tiny() + " --seed 1 "), 12u);
  EXPECT_EQ(count(jobs, "--set 'plate.inner_radius = 0.08' --set 'user.mode = \"hold\"' --set 'head.pose.xyz = {"), 6u) << jobs;
  EXPECT_EQ(count(jobs, "mkdir -p " + dir + "/o/runs && "), 24u);
  EXPECT_EQ(count(jobs, "--report " + dir + "/o/runs/"), 24u);
  // every random value within its range, to 1e-6
  for (size_t at = jobs.find("head.pose.xyz = {"); at != std::string::npos; at = jobs.find("head.pose.xyz = {", at + 1)) {
    double x, y, z;
    ASSERT_EQ(std::sscanf(jobs.c_str() + at, "head.pose.xyz = {%lf, %lf, %lf}", &x, &y, &z), 3);
    EXPECT_TRUE(x >= -0.12 && x <= -0.08 && y >= -0.01 && y <= 0.01 && z >= 1.19 && z <= 1.21) << x << " " << y << " " << z;
  }
  // one line runs as is
  const std::string first = jobs.substr(0, jobs.find('\n'));
  ASSERT_EQ(test::shell(first).exit_code, 0);
  const std::string report = first.substr(first.find("--report ") + 9, first.find(" --quiet") - first.find("--report ") - 9);
  EXPECT_TRUE(fs::exists(report)) << report;
  // --sample: a deterministic subset, in order
  const auto s = test::run("feedsim", "sweep " + file + " --out " + dir + "/o --sample 4 --emit-jobs " + dir + "/s.txt");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string sample = test::readFile(dir + "/s.txt");
  EXPECT_EQ(count(sample, "\n"), 8u);
  for (size_t at = 0, end; (end = sample.find('\n', at)) != std::string::npos; at = end + 1)
    EXPECT_NE(jobs.find(sample.substr(at, end - at + 1)), std::string::npos);
}

TEST(Sweep, RunsResumeAndSummarize) {
  const std::string dir = test::tempDir();
  const std::string file = spec(dir, "seeds = { 1, 2 },\ngrid = { ['plate.inner_radius'] = { 0.08, 0.13 } }");
  const auto r = test::run("feedsim", "sweep " + file + " --jobs 2 --out " + dir + "/o");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("2 configurations x 2 seeds = 4 runs (0 done before), 2 at once"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("runs done"), std::string::npos) << "no progress line without a terminal";
  const std::string json = test::readFile(dir + "/o/summary.json");
  EXPECT_NE(json.find("\"configurations_ok\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"runs\": 4"), std::string::npos) << json;
  EXPECT_NE(json.find("\"fields\": {\n        \"plate.inner_radius\": 0.08\n      }"), std::string::npos) << json;
  EXPECT_NE(json.find("plate too large for this test"), std::string::npos) << json;
  EXPECT_NE(json.find("\"sim_time_s\": {\n        \"mean\": 0.5"), std::string::npos) << json;
  const std::string csv = test::readFile(dir + "/o/summary.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')).substr(0, 58), "plate.inner_radius,runs,ok,spilled_mean,spilled_lo,spilled");
  EXPECT_NE(csv.find("\n0.08,2,true,,,,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0.13,2,false,"), std::string::npos) << csv;

  // resume: one report truncated, one removed, the others kept as they are
  std::vector<fs::path> reports;
  for (const auto& e : fs::directory_iterator(dir + "/o/runs"))
    if (e.path().extension() == ".json") reports.push_back(e.path());
  std::sort(reports.begin(), reports.end());
  ASSERT_EQ(reports.size(), 4u);
  const std::string whole = test::readFile(reports[0].string());
  test::writeFile(reports[0].string(), whole.substr(0, whole.size() / 2));
  fs::remove(reports[1]);
  const auto kept = fs::last_write_time(reports[2]);
  const auto again = test::run("feedsim", "sweep " + file + " --jobs 2 --out " + dir + "/o");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("4 runs (2 done before)"), std::string::npos) << again.out;
  EXPECT_EQ(fs::last_write_time(reports[2]), kept);
  // rewritten whole (its wall-clock times, and so its length, may differ from the first run's)
  const std::string rewritten = test::readFile(reports[0].string());
  EXPECT_GT(rewritten.size(), whole.size() / 2 + 1);
  EXPECT_EQ(rewritten.substr(rewritten.size() - 2), "}\n");
  EXPECT_TRUE(fs::exists(reports[1]));
  EXPECT_NE(test::readFile(dir + "/o/summary.json").find("\"runs\": 4"), std::string::npos);
}

// A report as `feedsim run` writes it, with the fields the summary reads.
std::string report(int seed, double sim_time, bool ok, const std::string& radius, bool interrupted = false) {
  return "{\"source\": \"x.lua\", \"scene\": \"s.lua\", \"seed\": " + std::to_string(seed) + ", \"settings\": [\"plate.inner_radius = " + radius +
         "\"], \"ok\": " + (ok ? "true" : "false") + ", \"interrupted\": " + (interrupted ? "true" : "false") +
         ", \"sim_time_s\": " + std::to_string(sim_time) +
         ", \"wall_time_s\": 1, \"contacts\": [{\"a\": \"pusher\", \"b\": \"plate/floor\", \"max_force_n\": 3}], \"safety_stops\": [], "
         "\"food\": {\"initial\": 100, \"on_plate\": 10, \"spilled\": 5}, \"bites\": {\"attempted\": 2, \"successful\": 1}, "
         "\"particles_per_bite\": [4, 6], \"bites_per_min\": 3, \"expectations\": [{\"name\": \"no_safety_stop()\", \"ok\": " +
         (ok ? "true" : "false") + ", \"detail\": \"a stop\"}], \"errors\": []}\n";
}

TEST(Sweep, CollectMergesFoldersWithIntervalsOverSeeds) {
  const std::string a = test::tempDir(), b = test::tempDir(), out = test::tempDir();
  test::writeFile(a + "/runs/1.json", report(1, 1.0, true, "0.1"));
  test::writeFile(a + "/runs/2.json", report(2, 2.0, true, "0.1"));
  test::writeFile(b + "/3.json", report(3, 3.0, true, "0.1"));
  test::writeFile(b + "/dup.json", report(3, 3.0, true, "0.1"));
  test::writeFile(b + "/other.json", report(1, 9.0, false, "0.12"));
  test::writeFile(b + "/half.json", report(4, 4.0, true, "0.1").substr(0, 100));
  test::writeFile(b + "/stopped.json", report(5, 4.0, true, "0.1", true));
  const auto r = test::run("feedsim", "sweep collect " + a + " " + b + " --out " + out + "/new");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 configurations, 4 runs (3 ok), 3 reports skipped"), std::string::npos) << r.out;
  const std::string json = test::readFile(out + "/new/summary.json");
  // seeds 1, 2, 3 at 1, 2, 3 s: mean 2, half width t(0.975, 2) s / sqrt(3) = 4.303 / sqrt(3)
  EXPECT_NE(json.find("\"sim_time_s\": {\n        \"mean\": 2,\n        \"lo\": -0.48433"), std::string::npos) << json;
  EXPECT_NE(json.find("\"hi\": 4.48433"), std::string::npos) << json;
  EXPECT_NE(json.find("\"spilled\": {\n        \"mean\": 0.05,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"particles_per_bite\": {\n        \"mean\": 5,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"max_pusher_plate_force_n\": {\n        \"mean\": 3,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"why\": \"no_safety_stop(): a stop\""), std::string::npos) << json;
  EXPECT_NE(json.find("a second report of seed 3"), std::string::npos) << json;
  EXPECT_NE(json.find("interrupted (the run did not finish)"), std::string::npos) << json;
  EXPECT_NE(json.find("unreadable report"), std::string::npos) << json;
  const auto none = test::run("feedsim", "sweep collect " + a + "/nowhere");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("nowhere: no such folder of run reports"), std::string::npos) << none.err;
}

TEST(Sweep, SigtermStopsTheRunsAndWritesWhatFinished) {
  const std::string dir = test::tempDir();
  const std::string slow = test::writeFile(dir + "/slow.lua", "wait(3000)\n");
  const std::string file = test::writeFile(dir + "/spec.lua", "return { scenario = 'slow.lua', grid = { ['plate.inner_radius'] = { 0.08, 0.1, 0.12 } } }\n");
  const auto r = test::shell("(" + std::string(FEEDSIM_BIN_DIR) + "/feedsim sweep " + file + " --jobs 2 --no-check --out " + dir +
                             "/o & pid=$!; sleep 3; kill -TERM $pid; wait $pid; echo exit=$?)");
  EXPECT_NE(r.out.find("exit=143"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.out.find("interrupted by SIGTERM: run it again to go on"), std::string::npos) << r.out;
  const std::string json = test::readFile(dir + "/o/summary.json");
  EXPECT_NE(json.find("\"runs\": 0"), std::string::npos) << json;
  EXPECT_EQ(count(json, "interrupted (the run did not finish)"), 2u) << json;
  EXPECT_EQ(count(json, "no report (not run"), 1u) << json;
}

TEST(PlotSweep, AHeatMapIsByteStable) {
  const std::string dir = test::tempDir();
  for (int i = 0; i < 6; ++i) {
    const std::string x = i % 3 == 0 ? "0.4" : i % 3 == 1 ? "0.5" : "0.6";
    test::writeFile(dir + "/r" + std::to_string(i) + ".json",
                    report(1, 1.0 + i, i != 4, i < 3 ? "0.08" : "0.13").insert(std::string("{\"source\": \"x.lua\", \"scene\": \"s.lua\", \"seed\": 1, \"settings\": [").size(),
                                                                            "\"plate.pose.xyz = {" + x + ", 0, 0.746}\", "));
  }
  ASSERT_EQ(test::run("feedsim", "sweep collect " + dir + " --quiet").exit_code, 0);
  const std::string args = "plot sweep " + dir + "/summary.json --x plate.pose.xyz[1] --y plate.inner_radius --value sim_time_s --svg ";
  const auto a = test::run("feedsim", args + dir + "/a.svg");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.out.find("3 x 2 cells, 6 configurations"), std::string::npos) << a.out;
  ASSERT_EQ(test::run("feedsim", args + dir + "/b.svg").exit_code, 0);
  const std::string svg = test::readFile(dir + "/a.svg");
  EXPECT_EQ(svg, test::readFile(dir + "/b.svg"));
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find(">sim_time_s</text>"), std::string::npos);
  EXPECT_NE(svg.find(">6.00</text>"), std::string::npos);
  const auto ok = test::run("feedsim", "plot sweep " + dir + "/summary.json --x plate.pose.xyz[1] --y plate.inner_radius --value ok --svg " + dir + "/ok.svg");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  const auto whole = test::run("feedsim", "plot sweep " + dir + "/summary.json --x plate.pose.xyz --y plate.inner_radius --value ok --svg " + dir + "/w.svg");
  EXPECT_EQ(whole.exit_code, 1);
  EXPECT_NE(whole.err.find("summary.json: configurations[1]: 'plate.pose.xyz' is not a number: choose a component, e.g. plate.pose.xyz[1]"),
            std::string::npos) << whole.err;
  const auto metric = test::run("feedsim", "plot sweep " + dir + "/summary.json --x plate.pose.xyz[1] --y plate.inner_radius --value speed --svg " + dir + "/m.svg");
  EXPECT_NE(metric.err.find("no metric 'speed'"), std::string::npos) << metric.err;
  EXPECT_FALSE(fs::exists(dir + "/m.svg"));
}

}  // namespace
}  // namespace feedsim
