// The trace recorder (feedsim/trace_recorder.hpp): the hash is the SHA-256 of exactly the bytes
// written (header and rows, also without a file), the file holds those bytes, the hash goes on
// after it is read, and a path that cannot be written (at the start or at the finish) is an
// error naming it.
#include <gtest/gtest.h>

#include <filesystem>

#include "feedsim/sha256.hpp"
#include "feedsim/trace.hpp"
#include "feedsim/trace_recorder.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

const std::vector<std::string> kExtra = {"button_eat", "button_gather"};

TraceRow row(double t) {
  TraceRow r;
  r.t = t;
  r.state = "scoop";
  r.q = Eigen::VectorXd::LinSpaced(6, 0.1, 0.6) * (1.0 + t);
  r.tip.translation() = Eigen::Vector3d(0.5, -0.05, 0.75 + t / 3.0);
  r.tool = "spoon";
  r.wrench.force = Eigen::Vector3d(0.0, 0.1, -2.0 / 3.0);
  return r;
}

// What the recorder should write for rows at 0, 0.01, 0.02 s.
std::string expectedText() {
  std::string text = traceHeader(6, kExtra);
  for (int k = 0; k < 3; ++k) text += traceLine(row(0.01 * k), {"1", k == 1 ? "1" : "0"});
  return text;
}

void writeRows(TraceRecorder& r) {
  for (int k = 0; k < 3; ++k) r.write(row(0.01 * k), {"1", k == 1 ? "1" : "0"});
}

TEST(TraceRecorder, TheHashIsOfTheBytesInTheFile) {
  const std::string path = test::tempDir() + "/trace.csv";
  auto r = TraceRecorder::open(path, 6, kExtra);
  ASSERT_TRUE(r) << r.error().message;
  writeRows(*r.value());
  EXPECT_TRUE(feedsim::test::ok(r.value()->finish()));
  const std::string text = test::readFile(path);
  EXPECT_EQ(text, expectedText());
  EXPECT_EQ(r.value()->sha256(), sha256Hex(text));
  EXPECT_TRUE(feedsim::test::ok(r.value()->finish())) << "a second finish has nothing to do";
}

TEST(TraceRecorder, WithoutAFileTheHashIsKeptAnyway) {
  auto r = TraceRecorder::open("", 6, kExtra);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value()->sha256(), sha256Hex(traceHeader(6, kExtra))) << "the header counts";
  writeRows(*r.value());
  EXPECT_EQ(r.value()->sha256(), sha256Hex(expectedText()));
  EXPECT_EQ(r.value()->sha256(), sha256Hex(expectedText())) << "reading the hash does not end it";
  EXPECT_TRUE(feedsim::test::ok(r.value()->finish()));
}

TEST(TraceRecorder, TheHashGoesOnAfterItIsRead) {
  auto r = TraceRecorder::open("", 6);
  ASSERT_TRUE(r);
  const std::string after_header = r.value()->sha256();
  r.value()->write(row(0.0));
  EXPECT_NE(r.value()->sha256(), after_header);
  EXPECT_EQ(r.value()->sha256(), sha256Hex(traceHeader(6) + traceLine(row(0.0))));
}

TEST(TraceRecorder, AnUnwritablePathIsAnErrorNamingIt) {
  const std::string path = test::tempDir() + "/no/such/folder/trace.csv";
  auto r = TraceRecorder::open(path, 6);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, path + ": cannot write trace file");
}

TEST(TraceRecorder, AFailedWriteIsAnErrorAtTheFinish) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  auto r = TraceRecorder::open("/dev/full", 6);
  ASSERT_TRUE(r) << r.error().message;
  for (int k = 0; k < 2000; ++k) r.value()->write(row(0.01 * k));  // more than a stream buffer
  const Status s = r.value()->finish();
  ASSERT_FALSE(feedsim::test::ok(s));
  EXPECT_EQ(s.error().message, "/dev/full: error while writing the trace");
}

}  // namespace
}  // namespace feedsim
