#include "test_util.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace feedsim::test {
namespace {

std::vector<std::string>& tempDirs() {
  static std::vector<std::string> dirs;
  static bool registered = false;
  if (!registered) {
    registered = true;
    std::atexit([] {
      std::error_code ec;
      for (const auto& d : tempDirs()) fs::remove_all(d, ec);
    });
  }
  return dirs;
}

}  // namespace

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string writeFile(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string tempDir() {
  std::string tmpl = (fs::temp_directory_path() / "feedsim-test-XXXXXX").string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const char* d = mkdtemp(buf.data());
  tempDirs().push_back(d ? d : "");
  return d ? d : "";
}

CommandResult run(const std::string& binary, const std::string& args) {
  return shell(std::string(FEEDSIM_BIN_DIR) + "/" + binary + " " + args);
}

CommandResult shell(const std::string& command_line) {
  static const std::string dir = tempDir();
  const std::string out = dir + "/out.txt", err = dir + "/err.txt";
  const std::string cmd = command_line + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

bool watertight(const geom::TriMesh& m, std::string* why) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) ++directed[{t[static_cast<size_t>(i)], t[static_cast<size_t>((i + 1) % 3)]}];
  for (const auto& [e, count] : directed) {
    const auto rev = directed.find({e.second, e.first});
    if (count != 1 || rev == directed.end() || rev->second != 1) {
      if (why) *why = "edge " + std::to_string(e.first) + "->" + std::to_string(e.second);
      return false;
    }
  }
  return !m.triangles.empty();
}

std::string kinovaFixture() {
  const std::string d = "../shared/fixtures/kinova-j2n6s300";
  return fs::exists(d + "/kinova_description/urdf/j2n6s300.urdf") ? d : "";
}

std::string kinovaUrdf() { return kinovaFixture() + "/kinova_description/urdf/j2n6s300.urdf"; }

}  // namespace feedsim::test
