// The data folder (data_dir.hpp): FEEDSIM_DATA_DIR, else ../share/feedsim beside the executable;
// and the umbrella header (feedsim/feedsim.hpp) includes every public header.
#include <gtest/gtest.h>

#include <filesystem>

#include "feedsim/data_dir.hpp"
#include "feedsim/feedsim.hpp"  // compiled here too: the umbrella stands on its own
#include "test_util.hpp"

namespace fs = std::filesystem;

namespace feedsim {
namespace {

TEST(DataDir, TheEnvironmentFirstThenBesideTheExecutable) {
  const std::string dir = test::tempDir();
  fs::create_directories(dir + "/prefix/bin");
  fs::create_directories(dir + "/prefix/share/feedsim/scripts");
  fs::create_directories(dir + "/elsewhere");
  const std::string exe = dir + "/prefix/bin/feedsim";
  const std::string canonical_dir = fs::canonical(dir).string();
  EXPECT_EQ(resolveDataDir(nullptr, exe), canonical_dir + "/prefix/share/feedsim");
  EXPECT_EQ(resolveDataDir("", exe), canonical_dir + "/prefix/share/feedsim") << "an empty variable is not set";
  EXPECT_EQ(resolveDataDir((dir + "/elsewhere").c_str(), exe), canonical_dir + "/elsewhere");
  // missing: still the folder beside the executable, so that the first file read names it
  EXPECT_EQ(resolveDataDir(nullptr, dir + "/other/bin/feedsim"), canonical_dir + "/other/share/feedsim");
  // a link (the build tree's build/share/feedsim) is followed
  fs::create_directories(dir + "/build/bin");
  fs::create_directories(dir + "/build/share");
  fs::create_directory_symlink(dir + "/prefix/share/feedsim", dir + "/build/share/feedsim");
  EXPECT_EQ(resolveDataDir(nullptr, dir + "/build/bin/x"), canonical_dir + "/prefix/share/feedsim");
}

TEST(DataDir, TheBuildTreeFindsTheSourceTree) {
  EXPECT_EQ(dataDir(), fs::canonical(FEEDSIM_SOURCE_DIR).string());
  EXPECT_TRUE(fs::is_regular_file(dataPath("scripts/feeding/mode.lua")));
}

TEST(Umbrella, EveryPublicHeaderIsIncluded) {
  const std::string dir = std::string(FEEDSIM_SOURCE_DIR) + "/engine/include/feedsim";
  const std::string umbrella = test::readFile(dir + "/feedsim.hpp");
  int headers = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".hpp" || name == "feedsim.hpp") continue;
    ++headers;
    EXPECT_NE(umbrella.find("#include \"feedsim/" + name + "\""), std::string::npos) << name << " is not in feedsim/feedsim.hpp";
  }
  EXPECT_GT(headers, 20);
}

}  // namespace
}  // namespace feedsim
