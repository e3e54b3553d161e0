// Golden contact summaries for regression scenarios: what a run touched (per pair: count, time
// in contact, largest sensor-style force and one-step impulse, penetration) and its safety stops,
// kept as a small text file and compared with later runs within tolerances. Text format, one
// record a line, `#` comments:
//   pair A B count N duration_s D max_force_n F max_impulse_ns I max_penetration_m P
//   safety_stop A B RULE...
// (A < B as in contacts.hpp; numbers shortest round-trip.) Tolerances (the same for every file):
// count within max(1, 25 %), duration within max(0.05 s, 25 %), force within max(2 N, 30 %),
// impulse within max(0.005 N s, 30 %), penetration within max(0.5 mm, 30 %); every pair and stop of one side must be on the other.
#pragma once

#include <string>
#include <vector>

#include "feedsim/contacts.hpp"
#include "feedsim/error.hpp"
#include "feedsim/session.hpp"

namespace feedsim {

struct Golden {
  std::vector<ContactPairSummary> contacts;  // first_t / last_t are not kept
  std::vector<SafetyStop> safety_stops;      // a, b, rule (t and force are not kept)
};

// The golden text of a run's contacts and stops; `source` names the scenario in the header.
std::string formatGolden(const std::vector<ContactPairSummary>& contacts, const std::vector<SafetyStop>& stops,
                         const std::string& source);
// Parses golden text; errors read "FILE:LINE: message".
Result<Golden> parseGolden(const std::string& text, const std::string& source);
// Reads and parses a golden file.
Result<Golden> loadGoldenFile(const std::string& path);
// The differences between `golden` and a run, one readable line each ("" lines never); empty
// when the run matches within the tolerances.
std::vector<std::string> compareGolden(const Golden& golden, const std::vector<ContactPairSummary>& contacts,
                                       const std::vector<SafetyStop>& stops);

}  // namespace feedsim
