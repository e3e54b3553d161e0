// Helpers shared by the subcommands: one place for error output and model loading.
#pragma once

#include <string>

#include "cli/args.hpp"
#include "feedsim/urdf.hpp"

namespace feedsim::cli {

constexpr int kExitOk = 0, kExitFailure = 1, kExitUsage = 2;

// Prints "feedsim: error: MESSAGE" to stderr; returns kExitFailure.
int reportError(const std::string& message);
// Parses args for `spec`; on --help prints help (returns kExitOk via `exit_code`), on error
// prints it (kExitUsage). Returns true when the command should go on.
bool parseOrExit(const CommandSpec& spec, int argc, const char* const* argv, int first,
                 ParsedArgs& out, int& exit_code);
// The --package-path option (repeatable), for commands that load URDFs.
OptionSpec packagePathOption();
// Loads a URDF with the --package-path folders from args.
Result<RobotModel> loadModel(const std::string& path, const ParsedArgs& args);

}  // namespace feedsim::cli
