#include "cli/jobs.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>

#include "feedsim/data_dir.hpp"

namespace feedsim::cli {

std::string selfExecutable() {
  const std::string p = executablePath();
  return p.empty() ? std::string("feedsim") : p;
}

namespace {

// Starts `job`; its pid, or -1 (errno set).
pid_t start(const Job& job) {
  const int fd = ::open(job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return -1;
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    ::execv(argv[0], argv.data());
    _exit(127);
  }
  const int saved = errno;
  ::close(fd);
  errno = saved;
  return pid;
}

}  // namespace

Result<std::vector<int>> runJobs(const std::vector<Job>& jobs, int parallel, const std::function<void(size_t, int)>& done,
                                 const std::function<int()>& stop) {
  std::vector<int> codes(jobs.size(), -1);
  std::map<pid_t, size_t> running;
  size_t next = 0;
  bool stopping = false;
  auto check = [&] {
    const int sig = !stopping && stop ? stop() : 0;
    if (sig == 0) return;
    stopping = true;
    next = jobs.size();
    for (const auto& [p, i] : running) ::kill(p, sig);
  };
  while (next < jobs.size() || !running.empty()) {
    check();
    while (next < jobs.size() && static_cast<int>(running.size()) < std::max(1, parallel)) {
      const pid_t pid = start(jobs[next]);
      if (pid < 0) {
        const std::string why = std::strerror(errno);
        for (const auto& [p, i] : running) ::waitpid(p, nullptr, 0);
        return fail(jobs[next].log, "cannot start '" + jobs[next].argv.front() + "': " + why);
      }
      running[pid] = next++;
    }
    if (running.empty()) break;  // stopped before anything else started
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);  // polled, so that stop() is asked every 20 ms
    if (pid == 0) {
      ::usleep(20000);
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      return Error{std::string("waiting for child processes: ") + std::strerror(errno)};
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const size_t i = it->second;
    running.erase(it);
    codes[i] = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (done) done(i, codes[i]);
  }
  return codes;
}

}  // namespace feedsim::cli
