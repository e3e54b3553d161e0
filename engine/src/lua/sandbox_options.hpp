// What a Lua state lets its scripts do (private to the engine): the sandbox's knobs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "feedsim/data_dir.hpp"

namespace feedsim::lua {

struct SandboxOptions {
  // math.randomseed(seed) at start: Lua 5.4's xoshiro256**, so the same seed gives the same sequence.
  std::uint64_t seed = 0;
  // Lua VM instructions allowed per protected call (runFile, runString, call); 0 = unlimited.
  long long instruction_budget = 50'000'000;
  // Wall-clock seconds allowed per outermost protected call, checked with the instruction count
  // (slow C calls between instructions); 0 = unlimited.
  double call_seconds = 10.0;
  // Bytes the whole state may allocate (Lua's heap); 0 = unlimited.
  std::size_t memory_limit = std::size_t{256} << 20;
  // Trusted scripts (--allow-io): io, the full os, dofile/loadfile, and require from anywhere.
  bool allow_io = false;
  // Folders `require` may load modules from, besides the folder of every file run by runFile.
  std::vector<std::string> require_roots = {dataPath("scripts")};
};

}  // namespace feedsim::lua
