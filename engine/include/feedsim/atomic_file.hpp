// Output files that are never half written: text goes to a new temporary file beside the target
// (a unique name, created exclusively), then is renamed over it.
#pragma once

#include <string>

#include "feedsim/error.hpp"

namespace feedsim {

// Writes `text` to `path` atomically; on failure `path` is untouched and the temporary removed.
// Error: "PATH: cannot write WHAT (reason)".
Status writeFileAtomically(const std::string& path, const std::string& text, const std::string& what);

// Whether `path` can be written, checked before a run: not a folder, its folder exists and is
// writable. Error: "PATH: cannot write WHAT: the folder 'DIR' does not exist" (or is not writable, ...).
Status checkWritable(const std::string& path, const std::string& what);

}  // namespace feedsim
