// A cheap pass over XML text before a parser sees it (private to the engine): TinyXML recurses
// once per nested element and expands nothing we need, so depth, size and DTDs are refused first.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "feedsim/error.hpp"

namespace feedsim::io {

// Refuses text longer than `max_bytes`, text that is not UTF-8, elements nested deeper than
// `max_depth`, and any <!DOCTYPE> (no DTDs, no entities). Errors read "source:line: ..."; other malformations are
// left to the parser.
Status scanXml(std::string_view text, const std::string& source, std::size_t max_bytes, int max_depth);

}  // namespace feedsim::io
