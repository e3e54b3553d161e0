#include "kit/profile_mark.hpp"

namespace feedsim::bench {

void phaseMark() { asm volatile(""); }  // an empty function callgrind can trigger on

}  // namespace feedsim::bench
