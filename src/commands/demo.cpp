// feedsim demo: placeholder replaced below once the scene loader exists.
#include "commands/commands.hpp"
#include "cli/common.hpp"

namespace feedsim::cli {
int cmdDemo(int, const char* const*, int) { return reportError("demo: not built yet"); }
}  // namespace feedsim::cli
