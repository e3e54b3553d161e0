#include "io/child_call.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>


namespace feedsim::io {
namespace {

// A message on the socket: its length (8 bytes, native order), then its bytes.
bool sendAll(int fd, const char* p, size_t n) {
  while (n > 0) {
    const ssize_t k = ::send(fd, p, n, MSG_NOSIGNAL);  // a peer gone is an error, not a SIGPIPE
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

bool sendMessage(int fd, const std::string& bytes) {
  const uint64_t n = bytes.size();
  return sendAll(fd, reinterpret_cast<const char*>(&n), sizeof n) && sendAll(fd, bytes.data(), bytes.size());
}

// Reads exactly n bytes, blocking; false at the end of the stream or an error.
bool readAll(int fd, char* p, size_t n) {
  while (n > 0) {
    const ssize_t k = ::read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

// The child: requests answered until the parent closes its end. Replies are 'O' + bytes or
// 'E' + an error message.
[[noreturn]] void serveLoop(int fd, const ChildWorker::Serve& serve) {
  for (;;) {
    uint64_t n = 0;
    if (!readAll(fd, reinterpret_cast<char*>(&n), sizeof n)) _exit(0);
    std::string request(n, '\0');
    if (!readAll(fd, request.data(), request.size())) _exit(0);
    std::string reply;
    try {
      Result<std::string> r = serve(request);
      reply = r ? "O" + std::move(r.value()) : "E" + r.error().message;
    } catch (const std::exception& e) {
      reply = std::string("Efailed: ") + e.what();
    } catch (...) {
      reply = "Efailed: an unknown exception";
    }
    if (!sendMessage(fd, reply)) _exit(0);
  }
}

}  // namespace

ChildWorker::ChildWorker(Serve serve) : serve_(std::move(serve)) {}

ChildWorker::~ChildWorker() {
  if (fd_ >= 0) ::close(fd_);  // the child reads the end of its requests and exits
  if (pid_ > 0)
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
}

Status ChildWorker::start(const std::string& what) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    return Error{what + ": cannot create a socket pair: " + std::strerror(errno)};
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string why = std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return Error{what + ": cannot start a child process: " + why};
  }
  if (pid == 0) {
    // The child keeps its socket and the standard streams only: no other worker's socket, output
    // file or pipe of the parent's stays open for as long as it runs.
    ::close(fds[0]);
    const int fd = fds[1] == 3 ? 3 : ::dup2(fds[1], 3);
    if (fd != 3) _exit(4);
    if (fds[1] != 3) ::close(fds[1]);
    ::close_range(4, ~0U, 0);
    serveLoop(fd, serve_);  // no exit handlers run in the child: the parent's state is not its to tear down
  }
  ::close(fds[1]);
  pid_ = pid;
  fd_ = fds[0];
  return {};
}

int ChildWorker::reap() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  ::close(fd_);
  pid_ = -1;
  fd_ = -1;
  return status;
}

Error ChildWorker::lost(const std::string& what) {
  const int status = reap();
  if (WIFSIGNALED(status))
    return Error{what + ": ended by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")"};
  return Error{what + ": ended with exit code " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
               " without a reply"};
}

Result<std::string> ChildWorker::call(const std::string& request, double deadline_s, const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(deadline_s));
  if (pid_ < 0)
    if (Status s = start(what); !s.ok()) return s.error();
  if (!sendMessage(fd_, request)) return lost(what);
  // The reply: its 8-byte length, then its bytes, read as they come until the deadline.
  std::string got;
  uint64_t want = 0;
  bool sized = false;
  for (char buf[1 << 16];;) {
    if (sized && got.size() == want) break;
    // Rounded up: truncated, the last part of a millisecond counted as none and the call was
    // stopped up to 1 ms before its deadline (ChildWorker's deadline test saw 0.29999 s of 0.3).
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(end - Clock::now()).count();
    if (left <= 0) {
      ::kill(pid_, SIGKILL);
      reap();
      char secs[32];
      std::snprintf(secs, sizeof secs, "%.1f", deadline_s);
      return Error{what + ": did not finish within " + secs + " s (stopped)"};
    }
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (ready < 0 && errno != EINTR) return lost(what);
    if (ready <= 0) continue;
    const size_t room = sized ? std::min<uint64_t>(sizeof buf, want - got.size()) : sizeof(uint64_t) - got.size();
    const ssize_t n = ::read(fd_, buf, room);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return lost(what);
    got.append(buf, static_cast<size_t>(n));
    if (!sized && got.size() == sizeof(uint64_t)) {
      std::memcpy(&want, got.data(), sizeof want);
      got.clear();
      sized = true;
    }
  }
  if (got.empty()) return Error{what + ": an empty reply"};
  if (got[0] == 'E') return Error{got.substr(1)};
  return got.substr(1);
}

}  // namespace feedsim::io
