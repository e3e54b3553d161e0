// Child processes run a few at a time: the many-run work of `feedsim bench --only fidelity` (and
// of sweeps), one process per session so that no run shares state with another.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "feedsim/error.hpp"

namespace feedsim::cli {

// One command: argv[0] is the program's path; stdout and stderr go to `log` (a file).
struct Job {
  std::vector<std::string> argv;
  std::string log;
};

// The path of the running executable (/proc/self/exe), to run feedsim itself.
std::string selfExecutable();

// Runs `jobs`, at most `parallel` (>= 1) at once, in order of start; `done(i, exit_code)` is
// called as each ends (exit code, or 128 + signal when killed). `stop()`, asked before each start
// and whenever a wait is interrupted by a signal, returning a signal number: no more jobs start,
// that signal is sent once to each running one, and they are waited for. Returns the exit codes by
// job (-1 for those never started); an error when a process cannot be started.
Result<std::vector<int>> runJobs(const std::vector<Job>& jobs, int parallel,
                                 const std::function<void(size_t, int)>& done = {},
                                 const std::function<int()>& stop = {});

}  // namespace feedsim::cli
