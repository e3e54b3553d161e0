// Numbers as text for files that must be exact and byte-stable (traces, key logs, profiles,
// JSON, the generated URDF): the shortest decimal text that reads back to the same double
// (std::to_chars), locale-independent, with "0" for both zeros.
#pragma once

#include <string>

namespace feedsim {

// Shortest round-trip text of v: "0.105", "1e-07", "0" for +0 and -0. Non-finite: "inf", "-inf", "nan".
std::string shortestNumber(double v);
// Appends shortestNumber(v) to `out` (no string made on the way: a trace row has ~30 numbers).
void appendNumber(std::string& out, double v);

}  // namespace feedsim
