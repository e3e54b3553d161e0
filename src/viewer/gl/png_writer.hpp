// PNG files (libpng): 8-bit RGB, rows top to bottom.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "feedsim/error.hpp"

namespace feedsim::viewer {

// Writes `rgb` (width * height * 3 bytes, the top row first) to `path`; "PATH: cannot write PNG: why".
Status writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace feedsim::viewer
