// `feedsim plot scoop` end to end: the Fig. 1 SVG, a synthetic trace laid on y(z) in a start
// frame with a heading and a position (deviation ~0 mm), the same trace offset by 3 mm, and one
// test for each kind of bad input (message and exit code).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "feedsim/trajectory.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

using test::readFile;
using test::run;
using test::writeFile;

const char* kHeader = "t,state,q1,q2,q3,q4,q5,q6,tip_x,tip_y,tip_z,tip_qx,tip_qy,tip_qz,tip_qw,tool,contact\n";

std::string row(double t, const std::string& state, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.3f,%s,0.1,2.9,1.3,-2.0,1.4,0.2,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,spoon,0\n", t,
                state.c_str(), p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
  return buf;
}

// A trace whose scoop rows lie on the eq. (9) curve in a level start frame C heading `heading`
// (rad about world z) at `origin`, the tool on the curve's tangent frame; every scoop row after
// the first is raised by `offset` (m) in C. `lift_rows` lift rows follow, then a hold row.
std::string syntheticTrace(double heading, const Eigen::Vector3d& origin, double offset, int lift_rows) {
  const motion::ToolCurve c = motion::scoopCurve();
  const Eigen::Vector3d zc(std::cos(heading), std::sin(heading), 0.0), yc = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d R_world_C;
  R_world_C << yc.cross(zc), yc, zc;
  std::string csv = kHeader;
  double t = 0.0;
  const Eigen::Quaterniond q_start(R_world_C * motion::curveState(c, 0.0, 0.02).R);
  csv += row(t, "approach", origin + Eigen::Vector3d(0, 0, 0.05), q_start);
  t += 0.01;
  const double L = motion::curveLength(c);
  constexpr int kRows = 100;
  for (int k = 0; k <= kRows; ++k, t += 0.01) {
    const double z = motion::zAtLength(c, L * k / kRows);
    const motion::CurveState st = motion::curveState(c, z, 0.02);
    const Eigen::Vector3d p_C = st.p + Eigen::Vector3d(0, k > 0 ? offset : 0.0, 0);
    csv += row(t, "scoop", origin + R_world_C * p_C, Eigen::Quaterniond(R_world_C * st.R));
  }
  const Eigen::Vector3d end = motion::curveState(c, c.z_end, 0.02).p;
  for (int j = 1; j <= lift_rows; ++j, t += 0.01)
    csv += row(t, "lift", origin + R_world_C * (end + Eigen::Vector3d(0, 0.005 * j, 0)), Eigen::Quaterniond(R_world_C));
  csv += row(t, "hold", origin + R_world_C * (end + Eigen::Vector3d(0, 0.005 * lift_rows, 0)), Eigen::Quaterniond(R_world_C));
  return csv;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The "max deviation from y(z) X mm" number printed by the command, or NaN.
double reportedDeviationMm(const std::string& out) {
  const std::string key = "max deviation from y(z) ";
  const size_t at = out.find(key);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(out.c_str() + at + key.size(), nullptr);
}

bool wellFormedLooking(const std::string& svg) {
  std::string s = svg;
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s.rfind("<svg", 0) == 0 && s.size() >= 6 && s.compare(s.size() - 6, 6, "</svg>") == 0 &&
         count(s, "<svg") == 1 && count(s, "</svg>") == 1;
}

TEST(PlotScoop, WritesFigureOneWithAxesTitleAndTheHorizontalPoint) {
  const std::string dir = test::tempDir(), svg = dir + "/fig1.svg";
  const auto r = run("feedsim", "plot scoop --svg " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string s = readFile(svg);
  EXPECT_TRUE(wellFormedLooking(s)) << s.substr(0, 200);
  EXPECT_EQ(count(s, "<polyline"), 1);
  EXPECT_NE(s.find(">z (cm)</text>"), std::string::npos);
  EXPECT_NE(s.find(">y (cm)</text>"), std::string::npos);
  EXPECT_NE(s.find("eq. (9)"), std::string::npos);
  EXPECT_NE(s.find(">utensil horizontal</text>"), std::string::npos);
  EXPECT_NE(s.find(">z = 2 cm, y = -0.5 cm</text>"), std::string::npos);
  EXPECT_EQ(count(s, "<circle"), 1);
  EXPECT_GE(count(s, "<text"), 10);  // tick labels
  // The curve is dense: at least 200 points.
  const size_t at = s.find("<polyline points=\"");
  ASSERT_NE(at, std::string::npos);
  const std::string pts = s.substr(at, s.find('"', at + 18) - at);
  EXPECT_GE(count(pts, ","), 200);
  EXPECT_EQ(r.out.find("trace:"), std::string::npos);
}

TEST(PlotScoop, TraceOnTheCurveDeviatesByNothing) {
  const std::string dir = test::tempDir(), svg = dir + "/t.svg";
  const std::string csv = writeFile(dir + "/trace.csv", syntheticTrace(2.3, Eigen::Vector3d(0.41, -0.27, 0.76), 0.0, 0));
  const auto r = run("feedsim", "plot scoop --svg " + svg + " --trace " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string s = readFile(svg);
  EXPECT_TRUE(wellFormedLooking(s));
  EXPECT_EQ(count(s, "<polyline"), 2);  // the curve and the trace
  EXPECT_NE(r.out.find("trace: 101 scoop rows, max deviation from y(z) "), std::string::npos) << r.out;
  EXPECT_NEAR(reportedDeviationMm(r.out), 0.0, 1e-3) << r.out;
}

TEST(PlotScoop, TraceOffsetBy3mmReports3mmAndDrawsTheLiftDashed) {
  const std::string dir = test::tempDir(), svg = dir + "/t.svg";
  const std::string csv = writeFile(dir + "/trace.csv", syntheticTrace(-0.8, Eigen::Vector3d(-0.3, 0.5, 0.7), 0.003, 8));
  const auto r = run("feedsim", "plot scoop --svg " + svg + " --trace " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(reportedDeviationMm(r.out), 3.0, 1e-3) << r.out;
  const std::string s = readFile(svg);
  EXPECT_TRUE(wellFormedLooking(s));
  EXPECT_EQ(count(s, "<polyline"), 3);  // curve, scoop, lift
  EXPECT_NE(s.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(s.find("trace: lift"), std::string::npos);
}

TEST(PlotScoop, MissingTraceFileFails) {
  const std::string dir = test::tempDir();
  const auto r = run("feedsim", "plot scoop --svg " + dir + "/t.svg --trace " + dir + "/absent.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("feedsim: error: " + dir + "/absent.csv: cannot open"), std::string::npos) << r.err;
}

TEST(PlotScoop, MissingColumnIsNamed) {
  const std::string dir = test::tempDir();
  std::string csv = syntheticTrace(0.0, Eigen::Vector3d::Zero(), 0.0, 0);
  csv.replace(csv.find("tip_qw"), 6, "tip_q4");
  const std::string path = writeFile(dir + "/trace.csv", csv);
  const auto r = run("feedsim", "plot scoop --svg " + dir + "/t.svg --trace " + path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(path + ":1: missing column 'tip_qw'"), std::string::npos) << r.err;
}

TEST(PlotScoop, NoScoopRowsFails) {
  const std::string dir = test::tempDir();
  const std::string path = writeFile(dir + "/trace.csv", std::string(kHeader) +
                                                             row(0.0, "hold", Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()) +
                                                             row(0.01, "approach", Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()));
  const auto r = run("feedsim", "plot scoop --svg " + dir + "/t.svg --trace " + path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(path + ": no 'scoop' rows (states: approach, hold)"), std::string::npos) << r.err;
}

TEST(PlotScoop, BadNumberGivesFileAndLine) {
  const std::string dir = test::tempDir();
  std::string csv = syntheticTrace(0.0, Eigen::Vector3d::Zero(), 0.0, 0);
  // Line 5 (header, approach, then scoop rows 0, 1, 2): its tip_y becomes "abc".
  size_t at = 0;
  for (int k = 0; k < 4; ++k) at = csv.find('\n', at) + 1;
  std::string line = csv.substr(at, csv.find('\n', at) - at);
  size_t field = 0;
  for (int k = 0; k < 9; ++k) field = line.find(',', field) + 1;  // tip_y is field 9 (0-based)
  line.replace(field, line.find(',', field) - field, "abc");
  csv.replace(at, csv.find('\n', at) - at, line);
  const std::string path = writeFile(dir + "/trace.csv", csv);
  const auto r = run("feedsim", "plot scoop --svg " + dir + "/t.svg --trace " + path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(path + ":5: column 'tip_y': 'abc' is not a number"), std::string::npos) << r.err;
}

TEST(PlotScoop, UsageErrorsExit2) {
  const std::string dir = test::tempDir();
  auto r = run("feedsim", "plot foo --svg " + dir + "/t.svg");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown plot kind 'foo' (kinds: scoop"), std::string::npos) << r.err;
  r = run("feedsim", "plot scoop");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing --svg"), std::string::npos) << r.err;
  r = run("feedsim", "plot");
  EXPECT_EQ(r.exit_code, 2);
  r = run("feedsim", "plot scoop --svg x.svg --colour red");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option '--colour'"), std::string::npos) << r.err;
  r = run("feedsim", "plot --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("usage: feedsim plot KIND"), std::string::npos);
}

}  // namespace
}  // namespace feedsim
