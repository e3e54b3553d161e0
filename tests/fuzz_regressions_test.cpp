// Replays every fuzz target's seed corpus (tests/fuzz/corpus/TARGET/) and every input a fuzzer
// ever crashed on (tests/fuzz/regressions/TARGET/) through the same target functions `make fuzz`
// runs: none may crash, hang or abort. A crash found by `make fuzz` goes into regressions/ with its fix.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz/fuzz_targets.hpp"

namespace feedsim {
namespace {

namespace fs = std::filesystem;

// Runs `target` on every file of tests/fuzz/{corpus,regressions}/NAME/; returns how many.
int replay(const std::string& name) {
  const fuzz::Target target = fuzz::target(name);
  EXPECT_NE(target, nullptr) << name;
  if (!target) return 0;
  std::vector<fs::path> inputs;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path("tests/fuzz") / kind / name;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_regular_file() && e.path().filename() != ".keep") inputs.push_back(e.path());
  }
  std::sort(inputs.begin(), inputs.end());
  for (const fs::path& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    SCOPED_TRACE(p.string());
    target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  return static_cast<int>(inputs.size());
}

TEST(FuzzRegressions, Urdf) { EXPECT_GE(replay("urdf"), 4); }
TEST(FuzzRegressions, Scene) { EXPECT_GE(replay("scene"), 2); }
TEST(FuzzRegressions, Keys) { EXPECT_GE(replay("keys"), 2); }
TEST(FuzzRegressions, Lua) { EXPECT_GE(replay("lua"), 3); }

}  // namespace
}  // namespace feedsim
