// A worker process for code that may not return or may crash on malformed input (assimp's
// readers): the parent's calls have a deadline, so such input is an Error of the caller's, never
// a hang or a crash of the simulator.
#pragma once

#include <functional>
#include <mutex>
#include <string>

#include "feedsim/error.hpp"

namespace feedsim::io {

// A child process forked from this one on the first call (no exec: it runs `serve` in a copy of
// this process as it was then) and kept for the later calls, so that what it sets up once (e.g.
// memory pages) serves them all. Thread-safe: calls are serialized. A child that missed a
// deadline or ended is replaced on the next call. It ends when this object or process does.
class ChildWorker {
 public:
  // Answers one request in the child: the reply's bytes, or an Error passed on as it is.
  using Serve = std::function<Result<std::string>(const std::string& request)>;

  explicit ChildWorker(Serve serve);
  ~ChildWorker();
  ChildWorker(const ChildWorker&) = delete;
  ChildWorker& operator=(const ChildWorker&) = delete;

  // Sends `request` and waits for the reply; an Error when `serve` returned one, when there is no
  // reply `deadline_s` seconds (wall clock) after the call ("WHAT: did not finish within N s";
  // the child is killed), or when the child ends without one ("WHAT: ended by signal 9
  // (Killed)"). `what` names the input, e.g. the file.
  Result<std::string> call(const std::string& request, double deadline_s, const std::string& what);

  // The child's process id, -1 when none runs (for tests).
  int pid() const { return pid_; }

 private:
  Status start(const std::string& what);
  int reap();                           // waits for the child and closes its socket: its wait status
  Error lost(const std::string& what);  // the child gone: reaped, and why as an Error

  Serve serve_;
  int pid_ = -1;  // the child's process id
  int fd_ = -1;  // the parent's end of the socket pair
  std::mutex mutex_;
};

}  // namespace feedsim::io
