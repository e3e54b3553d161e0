// A mark where a stretch of one phase ends (runTimed, replayFloor), for per-phase profiles: under
//   valgrind --tool=callgrind --dump-before='feedsim::bench::phaseMark*' build/bin/feedsim bench ...
// every dump (callgrind.out.PID.N) holds the cost since the previous mark, one stretch each, in
// the run's order (docs/performance.md). Does nothing otherwise.
#pragma once

namespace feedsim::bench {

[[gnu::noinline]] void phaseMark();

}  // namespace feedsim::bench
