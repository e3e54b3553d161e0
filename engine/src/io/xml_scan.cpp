#include "io/xml_scan.hpp"

#include <algorithm>

namespace feedsim::io {

Status scanXml(std::string_view text, const std::string& source, std::size_t max_bytes, int max_depth) {
  if (text.size() > max_bytes)
    return fail(source, "file of " + std::to_string(text.size()) + " bytes is over the limit of " +
                            std::to_string(max_bytes) + " bytes");
  // TinyXML steps over a UTF-8 sequence by its lead byte, also past the end of the text: every
  // sequence must be whole.
  for (std::size_t k = 0, l = 1; k < text.size(); ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    if (c == '\n') ++l;
    const int more = c < 0x80 ? 0 : (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : -1;
    bool whole = more >= 0 && k + static_cast<std::size_t>(more) < text.size();
    for (int m = 1; whole && m <= more; ++m) whole = (static_cast<unsigned char>(text[k + static_cast<std::size_t>(m)]) & 0xC0) == 0x80;
    if (!whole) return fail(source, static_cast<int>(l), "not UTF-8 text (a broken byte sequence)");
    k += static_cast<std::size_t>(more);
  }
  int line = 1, depth = 0;
  std::size_t i = 0;
  // Moves i past the first `end` at or after `from`, counting lines; false at the end of text.
  auto skipTo = [&](std::size_t from, std::string_view end) {
    const std::size_t at = text.find(end, from);
    const std::size_t stop = at == std::string_view::npos ? text.size() : at + end.size();
    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i),
                                        text.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    i = stop;
    return at != std::string_view::npos;
  };
  auto startsWith = [&](std::string_view s) { return text.substr(i, s.size()) == s; };
  while (i < text.size()) {
    if (text[i] != '<') {
      if (text[i] == '\n') ++line;
      ++i;
      continue;
    }
    if (startsWith("<!--")) {
      if (!skipTo(i + 4, "-->")) break;
    } else if (startsWith("<![CDATA[")) {
      if (!skipTo(i + 9, "]]>")) break;
    } else if (startsWith("<!DOCTYPE") || startsWith("<!doctype")) {
      return fail(source, line, "<!DOCTYPE> is not supported in a URDF (no DTDs or entities)");
    } else if (startsWith("<?")) {
      if (!skipTo(i + 2, "?>")) break;
    } else if (startsWith("</")) {
      --depth;
      if (!skipTo(i + 2, ">")) break;
    } else {
      // A start tag: to its '>' outside quoted attribute values; "/>" closes it at once.
      const int tag_line = line;
      std::size_t j = i + 1;
      char quote = 0;
      for (; j < text.size() && (quote || text[j] != '>'); ++j) {
        if (text[j] == '\n') ++line;
        if (quote) quote = text[j] == quote ? 0 : quote;
        else if (text[j] == '"' || text[j] == '\'') quote = text[j];
      }
      if (j >= text.size()) break;
      if (text[j - 1] != '/' && ++depth > max_depth)
        return fail(source, tag_line, "elements nested more than " + std::to_string(max_depth) + " deep");
      i = j + 1;
    }
  }
  return {};
}

}  // namespace feedsim::io
