// feedsim-assetgen OUTDIR: writes all generated assets under OUTDIR (normally assets/).
#include <iostream>

#include "assetgen.hpp"

int main(int argc, char** argv) {
  const char* usage = "usage: feedsim-assetgen OUTDIR   (writes jaco/, utensils/, plates/, head/, table/)\n";
  if (argc == 2 && std::string(argv[1]) == "--help") {
    std::cout << usage;
    return 0;
  }
  if (argc != 2) {
    std::cerr << usage;
    return 2;
  }
  std::vector<std::string> written;
  for (auto* writer : {feedsim::assetgen::writeJacoAssets, feedsim::assetgen::writeSceneAssets}) {
    if (feedsim::Status s = writer(argv[1], written); !s.ok()) {
      std::cerr << "feedsim-assetgen: error: " << s.error().message << "\n";
      return 1;
    }
  }
  for (const auto& w : written) std::cout << w << "\n";
  return 0;
}
