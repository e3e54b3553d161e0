// The two clocks of the benchmarks: wall-clock time (steady) and this thread's CPU time, in s.
// On a shared machine the CPU time is the one that stays near "one core to ourselves"; reading
// it is a system call (~2 µs here), so the kit reads it only at phase boundaries.
#pragma once

#include <chrono>
#include <ctime>

namespace feedsim::bench {

inline double wallNow() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
inline double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace feedsim::bench
