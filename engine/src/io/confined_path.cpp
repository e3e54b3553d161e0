#include "io/confined_path.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace feedsim::io {

std::optional<std::string> outsideFolders(const std::string& file, const std::vector<std::string>& folders) {
  if (folders.empty()) return std::nullopt;
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(fs::absolute(file, ec), ec);
  for (const std::string& dir : folders) {
    const fs::path rel = real.lexically_relative(fs::weakly_canonical(fs::absolute(dir.empty() ? "." : dir, ec), ec));
    if (!rel.empty() && *rel.begin() != "..") return std::nullopt;
  }
  return real.string();
}

}  // namespace feedsim::io
