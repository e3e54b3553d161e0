// feedsim view in a build without the viewer: a clear error.
#include "cli/common.hpp"
#include "commands/commands.hpp"

namespace feedsim::cli {

int cmdView(int, const char* const*, int) {
  return reportError(
      "feedsim view: this build has no viewer (FEEDSIM_VIEWER=OFF, or GLFW, OpenGL, Dear ImGui or "
      "libpng not found: tools/setup.sh installs them; then reconfigure)");
}

}  // namespace feedsim::cli
