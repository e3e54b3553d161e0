// The data folder: FEEDSIM_DATA_DIR, else ../share/feedsim beside the executable.
#include "feedsim/data_dir.hpp"

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace feedsim {

std::string executablePath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

std::string resolveDataDir(const char* env, const std::string& exe) {
  std::error_code ec;
  fs::path dir = env && *env ? fs::path(env)
                 : exe.empty() ? fs::path("share/feedsim")
                               : fs::path(exe).parent_path().parent_path() / "share" / "feedsim";
  dir = fs::absolute(dir, ec);
  const fs::path real = fs::weakly_canonical(dir, ec);
  return (ec ? dir.lexically_normal() : real).string();
}

const std::string& dataDir() {
  static const std::string dir = resolveDataDir(std::getenv("FEEDSIM_DATA_DIR"), executablePath());
  return dir;
}

std::string dataPath(const std::string& relative) { return (fs::path(dataDir()) / relative).string(); }

std::string displayPath(const std::string& path) {
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(path, ec), ec);
  const fs::path rel = abs.lexically_relative(fs::path(dataDir()));
  if (!rel.empty() && *rel.begin() != "..") return rel.string();
  return abs.string();
}

}  // namespace feedsim
