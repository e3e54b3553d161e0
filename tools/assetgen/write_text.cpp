#include <filesystem>
#include <fstream>

#include "assetgen.hpp"

namespace feedsim::assetgen {

Status writeText(const std::string& root, const std::string& rel, const std::string& text,
                 std::vector<std::string>& written) {
  const std::filesystem::path p = std::filesystem::path(root) / rel;
  std::error_code ec;
  std::filesystem::create_directories(p.parent_path(), ec);
  if (ec) return Error{p.parent_path().string() + ": cannot create folder: " + ec.message()};
  std::ofstream out(p, std::ios::binary);
  out << text;
  out.close();
  if (!out) return Error{p.string() + ": cannot write file"};
  written.push_back(rel);
  return {};
}

}  // namespace feedsim::assetgen
