// Lua data files: a chunk we did not write that returns a table (a sweep spec), run in the same
// sandbox as scene files (no io, unknown globals are errors, an instruction budget), read back as
// a plain tree of values that owns no Lua state.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "feedsim/error.hpp"

namespace feedsim {

// One Lua value: nil, a boolean, a number, a string or a table (its sequence 1..n in `items`,
// its string keys in `fields`, sorted by key so that reading is deterministic).
struct DataValue {
  enum class Kind { Nil, Boolean, Number, String, Table };
  Kind kind = Kind::Nil;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  std::vector<DataValue> items;
  std::vector<std::pair<std::string, DataValue>> fields;
  // Declared here, defined where DataValue is complete (clang with libstdc++ instantiates the
  // members of std::pair<std::string, DataValue> otherwise while DataValue is still incomplete).
  DataValue();
  DataValue(const DataValue&);
  DataValue(DataValue&&) noexcept;
  DataValue& operator=(const DataValue&);
  DataValue& operator=(DataValue&&) noexcept;
  ~DataValue();
  // The value of string key `key`, or nullptr.
  const DataValue* find(const std::string& key) const;
  // "nil", "boolean", "number", "string" or "table", for messages.
  const char* typeName() const;
};

// Runs `path` in the sandbox and reads the table it returns. Errors: "path:line: message" for Lua
// errors, "path: must return a table (got number)", "path: KEY: keys must be strings or 1..n"
// for other keys (functions and userdata values too), "path: nested deeper than 32 tables".
Result<DataValue> loadDataFile(const std::string& path);

}  // namespace feedsim
