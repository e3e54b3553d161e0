// Where feedsim finds its data at run time: the Lua scripts (scripts/), the scenes and assets
// (assets/), the benchmark's and the collision regressions' scenarios (bench/scenarios/,
// tests/collisions/). The one place that decides it; nothing else names a data folder.
#pragma once

#include <string>

namespace feedsim {

// The data folder, absolute with its symbolic links resolved, decided once per process by
// resolveDataDir(getenv("FEEDSIM_DATA_DIR"), executablePath()).
const std::string& dataDir();
// dataDir() joined with `relative` (e.g. "scripts/feeding/mode.lua").
std::string dataPath(const std::string& relative);
// A file's path as reports and key logs write it: relative to the data folder when inside it
// (symbolic links resolved), else absolute.
std::string displayPath(const std::string& path);
// The rule: `env` when it is set and not empty; else EXE_DIR/../share/feedsim beside the
// executable `exe` (an installed PREFIX/bin/feedsim finds PREFIX/share/feedsim; a build tree's
// build/bin/* find build/share/feedsim, which CMake links to the source tree). When neither
// is given or that folder is missing, still EXE_DIR/../share/feedsim (or "share/feedsim"
// without an executable), so that the first file read names where it was looked for.
std::string resolveDataDir(const char* env, const std::string& exe);
// The running executable's path (/proc/self/exe); empty when it cannot be read.
std::string executablePath();

}  // namespace feedsim
