#include "cli/outputs.hpp"

#include <csignal>
#include <cstdio>
#include <filesystem>

#include "feedsim/atomic_file.hpp"

namespace fs = std::filesystem;

namespace feedsim::cli {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void onSignal(int sig) { g_signal = sig; }

// The file a path names, for comparisons (symbolic links and "." resolved where they exist).
fs::path identity(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal() : p;
}

}  // namespace

Status prepareOutputs(const ParsedArgs& args, const std::vector<OutputSpec>& outputs,
                      const std::vector<std::pair<std::string, std::string>>& inputs) {
  std::vector<std::pair<fs::path, std::string>> seen;  // file -> how it was named
  for (const auto& [path, name] : inputs)
    if (!path.empty()) seen.emplace_back(identity(path), name);
  const std::size_t first_output = seen.size();
  std::vector<const OutputSpec*> given;
  for (const OutputSpec& o : outputs) {
    if (!args.has(o.option)) continue;
    const std::string path = args.get(o.option);
    const fs::path id = identity(path);
    for (std::size_t i = 0; i < seen.size(); ++i)
      if (seen[i].first == id)
        return Error{"--" + o.option + " " + path + ": the same file as " + seen[i].second +
                     (i < first_output ? " (an output may not replace an input)" : " (give each output its own file)")};
    seen.emplace_back(id, "--" + o.option);
    given.push_back(&o);
  }
  // Earlier files go first, so that a run refused below leaves none of them behind either.
  for (const OutputSpec* o : given) {
    std::error_code ec;
    const std::string path = args.get(o->option);
    if (fs::is_regular_file(path, ec) && !fs::remove(path, ec))
      return Error{"--" + o->option + " " + path + ": cannot remove the earlier file (" + ec.message() + ")"};
  }
  for (const OutputSpec* o : given)
    if (Status s = checkWritable(args.get(o->option), o->what); !s.ok()) return Error{"--" + o->option + " " + s.error().message};
  return {};
}

void noteInterrupts() {
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int interruptSignal() { return g_signal; }

}  // namespace feedsim::cli
