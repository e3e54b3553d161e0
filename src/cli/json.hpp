// A small JSON value for command output (objects keep insertion order). Numbers print as the
// shortest text that round-trips (std::to_chars), so output is exact and byte-stable.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace feedsim::cli {

class Json {
 public:
  Json() = default;                                   // null
  Json(bool b) : kind_(Kind::Bool), b_(b) {}          // NOLINT
  Json(double d) : kind_(Kind::Number), d_(d) {}      // NOLINT
  Json(int i) : kind_(Kind::Number), d_(i) {}         // NOLINT
  Json(long i) : kind_(Kind::Number), d_(static_cast<double>(i)) {}  // NOLINT
  Json(unsigned long i) : kind_(Kind::Number), d_(static_cast<double>(i)) {}  // NOLINT
  Json(const char* s) : kind_(Kind::String), s_(s) {} // NOLINT
  Json(std::string s) : kind_(Kind::String), s_(std::move(s)) {}  // NOLINT

  static Json object();
  static Json array();
  // Object: sets key (keeps first insertion position). Returns *this.
  Json& set(const std::string& key, Json value);
  // Object: the value of key, added as null (at the end) when missing.
  Json& at(const std::string& key);
  // Array: appends. Returns *this.
  Json& push(Json value);
  // Array of numbers.
  template <typename It>
  static Json numbers(It begin, It end) {
    Json a = array();
    for (; begin != end; ++begin) a.push(Json(static_cast<double>(*begin)));
    return a;
  }

  // Serialises; indent < 0: one line, else pretty with that many spaces.
  std::string dump(int indent = 2) const;

 private:
  enum class Kind { Null, Bool, Number, String, Array, Object };
  void write(std::string& out, int indent, int depth) const;
  Kind kind_ = Kind::Null;
  bool b_ = false;
  double d_ = 0.0;
  std::string s_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

// Escapes a string for JSON (quotes included).
std::string jsonQuote(const std::string& s);
// Shortest round-trip text for a double ("null" for non-finite values).
std::string jsonNumber(double d);

}  // namespace feedsim::cli
