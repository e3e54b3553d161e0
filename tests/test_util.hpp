// Shared helpers for tests: running the feedsim binaries, temporary files, the Kinova fixture.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "feedsim/error.hpp"
#include "feedsim/geom.hpp"

namespace feedsim::test {

// A Status as a gtest assertion: EXPECT_TRUE(test::ok(s)) fails with the error's message.
inline ::testing::AssertionResult ok(const Status& s) {
  if (s.ok()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << s.error().message;
}

struct CommandResult {
  int exit_code = -1;     // process exit status (-1 if it did not exit normally)
  std::string out, err;   // captured stdout and stderr
};

// Runs `args` (a shell-quoted string) with build/bin/ binaries, capturing both streams.
CommandResult run(const std::string& binary, const std::string& args);
// Runs a shell command line as is, capturing both streams.
CommandResult shell(const std::string& command_line);
// A fresh empty folder under the system temp dir, removed at process exit.
std::string tempDir();
// Writes text to path (creating folders); returns path.
std::string writeFile(const std::string& path, const std::string& text);
// Reads a whole file ("" if missing).
std::string readFile(const std::string& path);
// Kinova's own j2n6s300 fixture folder (../shared/fixtures/kinova-j2n6s300), or "" if absent.
std::string kinovaFixture();
// Kinova's URDF inside the fixture.
std::string kinovaUrdf();
// True if every directed edge occurs exactly once and its reverse exactly once (closed,
// 2-manifold, consistently oriented). Describes the first offending edge in `why`.
bool watertight(const geom::TriMesh& m, std::string* why = nullptr);
// Our JACO2 URDF (assets/jaco/j2n6s300.urdf).
inline const char* kOurUrdf = "assets/jaco/j2n6s300.urdf";

}  // namespace feedsim::test

// Skips the current test with a message when Kinova's fixture is not beside the project.
#define FEEDSIM_REQUIRE_KINOVA_FIXTURE()                                                        \
  do {                                                                                        \
    if (feedsim::test::kinovaFixture().empty())                                               \
      GTEST_SKIP() << "Kinova's fixture ../shared/fixtures/kinova-j2n6s300 is absent; skipped"; \
  } while (0)
