#include "commands/plot_output.hpp"

#include <cstdio>

#include "cli/common.hpp"
#include "cli/outputs.hpp"
#include "feedsim/atomic_file.hpp"

namespace feedsim::cli {

std::optional<int> preparePlot(const std::string& command, const ParsedArgs& args, const std::vector<std::string>& inputs) {
  if (!args.has("svg") || args.get("svg").empty()) {
    std::fprintf(stderr, "feedsim %s: missing --svg FILE.svg (see 'feedsim %s --help')\n", command.c_str(), command.c_str());
    return kExitUsage;
  }
  std::vector<std::pair<std::string, std::string>> named;
  for (const std::string& in : inputs) named.emplace_back(in, "the input " + in);
  if (Status s = prepareOutputs(args, {{"svg", "the plot"}}, named); !s.ok()) return reportError(s.error().message);
  return std::nullopt;
}

int writePlot(const ParsedArgs& args, const std::string& svg, const std::string& note) {
  const std::string out = args.get("svg");
  if (Status s = writeFileAtomically(out, svg, "the plot"); !s.ok()) return reportError(s.error().message);
  std::printf("wrote %s\n", out.c_str());
  if (!note.empty()) std::printf("%s\n", note.c_str());
  return kExitOk;
}

}  // namespace feedsim::cli
