// The run options that `feedsim run`, `replay` and `view` read from their command line: --scene,
// --trace, --seed, --set (repeatable), --allow-io, and the progress line (--progress,
// --no-progress, --quiet; on a terminal by default).
#pragma once

#include "cli/args.hpp"
#include "feedsim/run.hpp"

namespace feedsim::cli {

// The options in `args`; errors name the option ("--seed: expected a non-negative integer (got 'x')").
Result<RunOptions> runOptions(const ParsedArgs& args);

}  // namespace feedsim::cli
