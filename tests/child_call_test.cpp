// io::ChildWorker: replies, errors, a deadline, a child that dies, and the worker after each.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <thread>

#include "io/child_call.hpp"

namespace feedsim {
namespace {

// A worker that echoes, fails, never returns, or dies, as the request says.
io::ChildWorker::Serve serve() {
  return [](const std::string& r) -> Result<std::string> {
    if (r == "fail") return Error{"x.obj: bad"};
    if (r == "hang")
      for (;;) ::pause();
    if (r == "die") ::raise(SIGKILL);
    if (r == "pid") return std::to_string(::getpid());
    if (r.rfind("fd ", 0) == 0) return ::fcntl(std::stoi(r.substr(3)), F_GETFD) < 0 ? std::string("closed") : std::string("open");
    return "echo " + r;
  };
}

TEST(ChildWorker, RepliesAndErrorsComeBackAsTheyAre) {
  io::ChildWorker w(serve());
  EXPECT_EQ(w.pid(), -1) << "no child before the first call";
  auto r = w.call("abc", 5, "t");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), "echo abc");
  const std::string big(3 << 20, 'z');  // larger than a socket buffer, both ways
  r = w.call(big, 5, "t");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), "echo " + big);
  r = w.call("fail", 5, "t");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "x.obj: bad");
  EXPECT_NE(w.pid(), ::getpid());
  const pid_t child = w.pid();
  EXPECT_EQ(w.call("pid", 5, "t").value(), std::to_string(child)) << "one child serves every call";
}

TEST(ChildWorker, AWorkThatDoesNotReturnIsStoppedAtItsDeadlineAndTheNextCallHasANewChild) {
  io::ChildWorker w(serve());
  ASSERT_TRUE(w.call("a", 5, "t"));
  const pid_t first = w.pid();
  const auto t0 = std::chrono::steady_clock::now();
  auto r = w.call("hang", 0.3, "m.dae: mesh import");
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "m.dae: mesh import: did not finish within 0.3 s (stopped)");
  EXPECT_GE(took, 0.3);
  EXPECT_LT(took, 5.0);
  EXPECT_EQ(w.pid(), -1);
  EXPECT_NE(::kill(first, 0), 0) << "the child is gone (killed and reaped)";
  r = w.call("b", 5, "t");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), "echo b");
  EXPECT_NE(w.pid(), first);
}

TEST(ChildWorker, AChildThatDiesIsAnErrorNamingTheSignal) {
  io::ChildWorker w(serve());
  auto r = w.call("die", 5, "m.obj: mesh import");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind("m.obj: mesh import: ended by signal 9 (", 0), 0u) << r.error().message;
  r = w.call("c", 5, "t");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), "echo c");
}

TEST(ChildWorker, TheChildKeepsNoneOfTheParentsOtherFiles) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);  // e.g. an output file or another worker's socket
  io::ChildWorker w(serve());
  EXPECT_EQ(w.call("fd " + std::to_string(p[1]), 5, "t").value(), "closed");
  EXPECT_EQ(w.call("fd 2", 5, "t").value(), "open") << "the standard streams stay";
  ::close(p[0]);
  ::close(p[1]);
}

TEST(ChildWorker, CallsFromThreadsAreServedOneAtATime) {
  io::ChildWorker w(serve());
  std::vector<std::thread> threads;
  std::vector<std::string> got(4);
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] {
      for (int k = 0; k < 20; ++k) {
        auto r = w.call(std::to_string(i), 5, "t");
        got[i] += r ? r.value() : r.error().message;
      }
    });
  for (auto& t : threads) t.join();
  for (int i = 0; i < 4; ++i) {
    std::string want;
    for (int k = 0; k < 20; ++k) want += "echo " + std::to_string(i);
    EXPECT_EQ(got[i], want);
  }
}

}  // namespace
}  // namespace feedsim
