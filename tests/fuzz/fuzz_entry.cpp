// libFuzzer's entry point for one target, chosen at build time (FEEDSIM_FUZZ_TARGET, e.g. urdf).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  feedsim::fuzz::FEEDSIM_FUZZ_TARGET(data, size);
  return 0;
}
