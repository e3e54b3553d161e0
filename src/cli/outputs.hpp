// The files a run writes, handled before and after it: every path checked before the simulation
// starts (writable, not a folder, no path twice, none the same as an input), stale copies removed,
// then each written atomically; SIGINT/SIGTERM noted so the run can end at its next tick.
#pragma once

#include <string>
#include <vector>

#include "cli/args.hpp"
#include "feedsim/error.hpp"

namespace feedsim::cli {

// One output: its option (without "--") and what it holds ("the report").
struct OutputSpec {
  std::string option, what;
};

// Checks the outputs given in `args` against each other and against `inputs` (files the run
// reads), then removes any existing file at their paths so that none from an earlier run is left
// looking like this one's. Errors name the option: "--report r.json: the same file as --trace".
Status prepareOutputs(const ParsedArgs& args, const std::vector<OutputSpec>& outputs,
                      const std::vector<std::pair<std::string, std::string>>& inputs);

// Installs SIGINT and SIGTERM handlers that only note the signal (the run polls it).
void noteInterrupts();
// The signal noted (SIGINT or SIGTERM), or 0.
int interruptSignal();

}  // namespace feedsim::cli
