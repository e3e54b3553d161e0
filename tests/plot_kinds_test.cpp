// `feedsim plot bites|food|forces|joints|table1` on synthetic reports, traces and table1.json
// written here: the same inputs give the same bytes, the expected elements are where the inputs
// put them (the max window's band, one line a report, the threshold's y), and bad inputs (a
// missing key, a wrong type, an unreadable file, an empty trace) are refused naming the file and
// the key, exit 1, no plot written; and `feedsim plot headings` on the default scene.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "test_util.hpp"

namespace feedsim {
namespace {

using test::readFile;
using test::run;
using test::writeFile;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string list(int n, double (*f)(int)) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%g", i ? ", " : "", f(i));
    s += buf;
  }
  return s + "]";
}

// A run report of 300 s sampled each second: bites at `bites`, their maximum window from
// `window`, a regroup over [120, 160] s, a safety stop at 150.5 s (14 N), scene settings `settings`.
std::string report(const std::string& bites = "[20, 35, 50, 60, 70, 100, 200]", const std::string& window = "20",
                   const std::string& scene = "assets/scenes/default.lua", const std::string& settings = "[\"safety.head_force_n = 12\"]") {
  return "{\"source\": \"x.lua\", \"scene\": \"" + scene + "\", \"seed\": 1, \"settings\": " + settings +
         ", \"sim_time_s\": 300,\n"
         " \"safety_stops\": [{\"t\": 150.5, \"a\": \"head/face\", \"b\": \"spoon\", \"force_n\": 14, \"rule\": \"utensil presses the head\"}],\n"
         " \"pace\": {\"start_s\": 12, \"bite_times_s\": " + bites + ", \"bite_particles\": [], \"mean_per_min\": 1.5, \"max_per_min\": 4,"
         " \"max_window_start_s\": " + window + ", \"regrouping_s\": 40, \"regrouping\": [[120, 160]],"
         " \"max_per_min_excluding_regrouping\": 5, \"max_window_start_excluding_regrouping_s\": 20, \"finish_s\": null},\n"
         " \"series\": {\"period_s\": 1, \"t\": " + list(300, [](int i) { return i + 1.0; }) +
         ",\n  \"food\": {\"on_plate\": " + list(300, [](int i) { return 300.0 - i; }) +
         ", \"on_spoon\": " + list(300, [](int i) { return i % 10 * 1.0; }) +
         ", \"delivered\": " + list(300, [](int i) { return i / 2 * 1.0; }) +
         ", \"spilled\": " + list(300, [](int i) { return i / 30 * 1.0; }) +
         ", \"on_face\": " + list(300, [](int) { return 0.0; }) +
         "},\n  \"max_force_n\": {\"utensil_plate\": " + list(300, [](int i) { return i % 13 * 0.5; }) +
         ", \"arm_head\": " + list(300, [](int) { return 0.0; }) + ", \"arm_table\": " + list(300, [](int) { return 0.1; }) + "}}}\n";
}

// A trace of `rows` ticks: q1..q6 on a slow ramp, a wrist force of (3, 4, 0) N (|f| = 5 N).
std::string trace(int rows) {
  std::string csv = "t,state,q1,q2,q3,q4,q5,q6,tip_x,tip_y,tip_z,tip_qx,tip_qy,tip_qz,tip_qw,tool,fx,fy,fz,tx,ty,tz\n";
  for (int i = 0; i < rows; ++i) {
    char buf[256];
    const double t = 0.01 * i, s = 0.001 * i;
    std::snprintf(buf, sizeof buf, "%g,hold,%g,%g,%g,%g,%g,%g,0.5,0,0.8,0,0,0,1,spoon,3,4,0,0,0,0\n", t, 2.7 + s, 4.0 + s, 1.0 + s,
                  4.0, 1.9, 0.1 - s);
    csv += buf;
  }
  return csv;
}

std::string table1(const std::string& manual = "[1, 2, 2]") {
  return "{\"command\": \"feedsim experiment table1 --users 3\", \"code_version\": \"abc123\", \"users\": 3, \"quick\": false,\n"
         " \"paper\": {\"healthy\": [5, 10], \"manual\": [0, 4], \"feeding_no_regroup\": [5, 7], \"feeding_with_regroup\": [3, 5]},\n"
         " \"conditions\": {\n"
         "  \"feeding_no_regroup\": {\"users\": [1, 2, 3], \"max_bites_per_min\": {\"per_user\": [4, 5, 6], \"median\": 5, \"min\": 4, \"max\": 6}},\n"
         "  \"feeding_with_regroup\": {\"users\": [1, 2, 3], \"max_bites_per_min\": {\"per_user\": [3, 3, null], \"median\": 3, \"min\": 3, \"max\": 3}},\n"
         "  \"manual\": {\"users\": [1, 2, 3], \"max_bites_per_min\": {\"per_user\": " + manual + ", \"median\": 2, \"min\": 1, \"max\": 2}}}}\n";
}

// Runs `feedsim plot ARGS --svg DIR/p.svg` twice; expects success and the same bytes; returns them.
std::string plotTwice(const std::string& dir, const std::string& args) {
  const auto a = run("feedsim", "plot " + args + " --svg " + dir + "/a.svg");
  EXPECT_EQ(a.exit_code, 0) << a.err;
  const auto b = run("feedsim", "plot " + args + " --svg " + dir + "/b.svg");
  EXPECT_EQ(b.exit_code, 0) << b.err;
  const std::string s = readFile(dir + "/a.svg");
  EXPECT_EQ(s, readFile(dir + "/b.svg"));
  EXPECT_EQ(s.rfind("<svg", 0), 0u);
  EXPECT_NE(s.find("</svg>\n"), std::string::npos);
  return s;
}

// Runs a plot expected to fail: exit 1, `message` on stderr, no plot file.
void refused(const std::string& dir, const std::string& args, const std::string& message) {
  const auto r = run("feedsim", "plot " + args + " --svg " + dir + "/bad.svg");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("feedsim: error: " + message), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.svg"));
}

std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

TEST(PlotBites, TwoReportsOverlaidEachWithItsMaxWindowBand) {
  const std::string dir = test::tempDir();
  const std::string r1 = writeFile(dir + "/r1.json", report());
  const std::string r2 = writeFile(dir + "/r2.json", report("[30, 90, 100, 110, 120, 250]", "90"));
  const std::string s = plotTwice(dir, "bites " + r1 + " " + r2);
  EXPECT_EQ(count(s, "<polyline"), 2);  // one step line a report
  // The panel spans 0..300 s over x 80..830 px: the windows [20, 80) and [90, 150) s.
  EXPECT_NE(s.find("<rect x=\"" + px(80 + 20 * 2.5) + "\" y=\"50.000\" width=\"150.000\" height=\"360.000\""), std::string::npos);
  EXPECT_NE(s.find("<rect x=\"" + px(80 + 90 * 2.5) + "\" y=\"50.000\" width=\"150.000\" height=\"360.000\""), std::string::npos);
  EXPECT_NE(s.find(">r1: 7 bites, max 4/min (5 without regrouping), mean 1.50/min</text>"), std::string::npos);
  EXPECT_NE(s.find(">r2: 6 bites, max 4/min"), std::string::npos);
  EXPECT_NE(s.find(">its max&apos;s window [90.0, 150.0) s</text>"), std::string::npos);
  // r1's step line reaches 7 bites at 200 s and stays there to the end (300 s).
  EXPECT_EQ(count(s, "fill-opacity=\"0.150\""), 4);  // two bands and their legend boxes
}

TEST(PlotBites, BadReportsAreRefusedNamingFileAndKey) {
  const std::string dir = test::tempDir();
  const std::string good = writeFile(dir + "/good.json", report());
  const std::string missing = writeFile(dir + "/m.json", replaced(report(), "\"bite_times_s\"", "\"bites_s\""));
  refused(dir, "bites " + good + " " + missing, missing + ": pace.bite_times_s: missing");
  const std::string typed = writeFile(dir + "/t.json", report("\"twenty\""));
  refused(dir, "bites " + typed, typed + ": pace.bite_times_s: expected a list of numbers, got a string");
  const std::string item = writeFile(dir + "/i.json", report("[20, null]"));
  refused(dir, "bites " + item, item + ": pace.bite_times_s: expected a list of numbers (item 2 is null)");
  const std::string no_pace = writeFile(dir + "/p.json", replaced(report(), "\"pace\"", "\"old_pace\""));
  refused(dir, "bites " + no_pace, no_pace + ": pace: missing");
  refused(dir, "bites " + dir + "/absent.json", dir + "/absent.json: cannot open the run report");
  const std::string cut = writeFile(dir + "/cut.json", report().substr(0, 200));
  refused(dir, "bites " + cut, cut + ": not JSON (the run report)");
}

TEST(PlotBites, OutputCheckedBeforeTheInputsAndUsage) {
  const std::string dir = test::tempDir();
  auto r = run("feedsim", "plot bites " + dir + "/absent.json --svg " + dir + "/no/such/folder/p.svg");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--svg " + dir + "/no/such/folder/p.svg: cannot write the plot"), std::string::npos) << r.err;
  const std::string r1 = writeFile(dir + "/r1.json", report());
  r = run("feedsim", "plot bites " + r1 + " --svg " + r1);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("an output may not replace an input"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(r1), report());
  r = run("feedsim", "plot bites " + r1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("feedsim plot bites: missing --svg FILE.svg"), std::string::npos) << r.err;
  for (const char* kind : {"bites", "food", "forces", "joints", "table1"}) {
    r = run("feedsim", std::string("plot ") + kind + " --help");
    EXPECT_EQ(r.exit_code, 0) << kind;
    EXPECT_NE(r.out.find(std::string("usage: feedsim plot ") + kind), std::string::npos) << r.out;
  }
}

TEST(PlotFood, OneLineAFateAndNullFoodRefused) {
  const std::string dir = test::tempDir();
  const std::string r1 = writeFile(dir + "/r1.json", report());
  const std::string s = plotTwice(dir, "food " + r1);
  EXPECT_EQ(count(s, "<polyline"), 5);
  for (const char* fate : {"on_plate", "on_spoon", "delivered", "spilled", "on_face"})
    EXPECT_NE(s.find(std::string(">") + fate + "</text>"), std::string::npos) << fate;
  const std::string none = writeFile(dir + "/n.json", replaced(report(), "\"food\": {", "\"food\": null, \"old\": {"));
  refused(dir, "food " + none, none + ": series.food: null: the run had no food");
  const std::string shorter = writeFile(dir + "/s.json", replaced(report(), "\"spilled\": [0, ", "\"spilled\": ["));
  refused(dir, "food " + shorter, shorter + ": series.food.spilled: 299 values, series.t has 300");
}

TEST(PlotForces, ThresholdsOfTheReportsSceneAndSettingsStopsAndTheWristForce) {
  const std::string dir = test::tempDir();
  const std::string r1 = writeFile(dir + "/r1.json", report());
  const std::string csv = writeFile(dir + "/t.csv", trace(200));
  const std::string s = plotTwice(dir, "forces " + r1 + " --trace " + csv);
  EXPECT_EQ(count(s, "<polyline"), 4);  // the wrist and three pairs
  // y: 0..14 N (the stop's force) padded 5 % over 410..50 px; the setting made head/face 12 N.
  auto y = [](double f) { return 410.0 - (f + 0.7) / 15.4 * 360.0; };
  EXPECT_NE(s.find("<line x1=\"80.000\" y1=\"" + px(y(12)) + "\" x2=\"630.000\" y2=\"" + px(y(12)) + "\""), std::string::npos);
  EXPECT_NE(s.find("<line x1=\"80.000\" y1=\"" + px(y(2)) + "\" x2=\"630.000\" y2=\"" + px(y(2)) + "\""), std::string::npos);
  EXPECT_NE(s.find(">limit: utensil on head/face, 12 N</text>"), std::string::npos);
  EXPECT_NE(s.find("<circle cx=\"" + px(80 + 150.5 / 300 * 550) + "\" cy=\"" + px(y(14)) + "\""), std::string::npos);
  EXPECT_NE(s.find(">safety stop (1)</text>"), std::string::npos);
  // Without a scene: SceneDef's defaults (10 N).
  const std::string bare = writeFile(dir + "/bare.json", report("[20]", "20", "", "[]"));
  EXPECT_NE(plotTwice(dir, "forces " + bare).find(">limit: utensil on head/face, 10 N</text>"), std::string::npos);
}

TEST(PlotForces, BadSceneTraceAndStopsRefused) {
  const std::string dir = test::tempDir();
  const std::string r1 = writeFile(dir + "/r1.json", report());
  refused(dir, "forces " + r1 + " --trace " + writeFile(dir + "/e.csv", ""), dir + "/e.csv: empty trace: no header row");
  const std::string header = writeFile(dir + "/h.csv", trace(0));
  refused(dir, "forces " + r1 + " --trace " + header, header + ": empty trace: no data rows");
  const std::string nofx = writeFile(dir + "/f.csv", replaced(trace(3), ",fx,", ",force_x,"));
  refused(dir, "forces " + r1 + " --trace " + nofx, nofx + ":1: missing column 'fx' in the header");
  const std::string scene = writeFile(dir + "/s.json", report("[20]", "20", "assets/scenes/absent.lua"));
  refused(dir, "forces " + scene, scene + ": scene: 'assets/scenes/absent.lua': ");
  const std::string setting = writeFile(dir + "/set.json", report("[20]", "20", "assets/scenes/default.lua", "[\"safety.head_force_n 12\"]"));
  refused(dir, "forces " + setting, setting + ": settings: 'safety.head_force_n 12': ");
  const std::string stops = writeFile(dir + "/st.json", replaced(report(), "\"force_n\": 14", "\"force_n\": \"14\""));
  refused(dir, "forces " + stops, stops + ": safety_stops[1]: expected {t, a, b, force_n, rule}");
  const std::string forces = writeFile(dir + "/mf.json", replaced(report(), "\"arm_head\"", "\"arm_face\""));
  refused(dir, "forces " + forces, forces + ": series.max_force_n.arm_head: missing");
}

TEST(PlotJoints, APanelAJointWithTheDefaultArmsLimits) {
  const std::string dir = test::tempDir();
  const std::string csv = writeFile(dir + "/t.csv", trace(300));
  const std::string s = plotTwice(dir, "joints " + csv);
  EXPECT_EQ(count(s, "<polyline"), 6);
  EXPECT_EQ(count(s, "<clipPath id=\"panel-"), 6);
  // j2n6s300: joints 2 and 3 are limited (two dashed lines each), 1, 4, 5, 6 continuous.
  EXPECT_EQ(count(s, "stroke-dasharray=\"6 4\""), 4);
  EXPECT_EQ(count(s, "(continuous: no limits)</text>"), 4);
  EXPECT_NE(s.find(">q2: j2n6s300_joint_2</text>"), std::string::npos);
  EXPECT_NE(plotTwice(dir, "joints " + csv + " --degrees").find(">q1 (deg)</text>"), std::string::npos);
}

TEST(PlotJoints, BadTracesRefused) {
  const std::string dir = test::tempDir();
  const std::string header = writeFile(dir + "/h.csv", trace(0));
  refused(dir, "joints " + header, header + ": empty trace: no data rows");
  const std::string five = writeFile(dir + "/five.csv", replaced(trace(3), ",q6,", ",x6,"));
  refused(dir, "joints " + five, five + ": 5 joint columns (q1..q5), the scene's arm 'j2n6s300' has 6 actuated joints");
  const std::string bad = writeFile(dir + "/bad.csv", replaced(trace(3), "2.701", "abc"));
  refused(dir, "joints " + bad, bad + ":3: column 'q1': 'abc' is not a number");
  refused(dir, "joints " + dir + "/absent.csv", dir + "/absent.csv: cannot open the trace file");
  const auto r = run("feedsim", "plot joints " + header + " --scene " + dir + "/absent.lua --svg " + dir + "/x.svg");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir + "/absent.lua"), std::string::npos) << r.err;
}

TEST(PlotTable1, ConditionsAgainstThePapersBands) {
  const std::string dir = test::tempDir();
  const std::string t = writeFile(dir + "/table1.json", table1());
  const std::string s = plotTwice(dir, "table1 " + t);
  // y: 0..10 padded 5 % over 420..50 px; the four columns of 147.5 px from x 80; bands 100 px wide.
  auto y = [](double v) { return 420.0 - (v + 0.5) / 11.0 * 370.0; };
  const double cx = 80 + 147.5 * 2.5;  // feeding_no_regroup, the third column
  EXPECT_NE(s.find("<rect x=\"" + px(cx - 50) + "\" y=\"" + px(y(7)) + "\" width=\"100.000\" height=\"" + px(y(5) - y(7)) + "\""),
            std::string::npos);
  EXPECT_EQ(count(s, "<circle"), 8);  // 3 + 2 (a null) + 3 users
  EXPECT_NE(s.find(">paper 5-10</text>"), std::string::npos);
  EXPECT_NE(s.find(">(paper only)</text>"), std::string::npos);
  EXPECT_NE(s.find("3 simulated users a condition (code abc123)"), std::string::npos);
}

TEST(PlotTable1, BadTablesRefused) {
  const std::string dir = test::tempDir();
  const std::string typed = writeFile(dir + "/t.json", table1("[1, \"2\", 2]"));
  refused(dir, "table1 " + typed, typed + ": conditions.manual.max_bites_per_min.per_user: expected a list of numbers or nulls (item 2 is a string)");
  const std::string missing = writeFile(dir + "/m.json", replaced(table1(), "\"manual\": {\"users\"", "\"joystick\": {\"users\""));
  refused(dir, "table1 " + missing, missing + ": conditions.manual: missing");
  const std::string paper = writeFile(dir + "/p.json", replaced(table1(), "\"healthy\": [5, 10]", "\"healthy\": [10, 5]"));
  refused(dir, "table1 " + paper, paper + ": paper.healthy: expected [low, high] with low <= high");
}

// `feedsim plot headings`: the scoop headings the arm plans from home in the default scene, a
// rose of wedges at each start point; at the plate centre, by 45 deg from -180: through another
// configuration at -90 and -45, straight at 0 and 45 (docs/motion.md §3.4), the rest refused.
TEST(PlotHeadings, AWedgeAHeadingAtEachStartPointAndTheTable) {
  const std::string dir = test::tempDir();
  const std::string args = "headings --step 45 --rings 0.05 --spokes 4";
  const std::string s = plotTwice(dir, args);
  EXPECT_EQ(count(s, "<polyline"), 5 * 8) << "(1 + 4 points) x 8 headings";
  const auto r = run("feedsim", "plot " + args + " --svg " + dir + "/c.svg");
  EXPECT_NE(r.out.find("(0.500, -0.050) ..JJSS..\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("of 40 (5 points x 8 headings)"), std::string::npos) << r.out;
  refused(dir, "headings --step 7", "--step: expected one number of degrees in [1, 90]");
  refused(dir, "headings --rings 0.04,0.9", "--rings: each radius in (0, 0.5) m");
  refused(dir, "headings " + dir + "/none.lua", dir + "/none.lua: cannot open scene");
}

}  // namespace
}  // namespace feedsim
