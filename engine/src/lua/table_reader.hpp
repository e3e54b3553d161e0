// Reads a Lua table into C++ definition structs (private to the engine). Absent fields keep
// their defaults; wrong types and unknown fields are errors naming the file and the field path:
// "scene.lua: plate.inner_radius must be a number (got string)". Uses raw access only, so no
// Lua error can be raised (and no longjmp can cross C++ frames) while reading.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <lua.hpp>

#include "feedsim/error.hpp"

namespace feedsim::lua {

class TableReader {
 public:
  // Reads the table at stack `index`; `file` and `path` ("plate") prefix every message.
  TableReader(lua_State* L, int index, std::string file, std::string path);

  Status number(const char* key, double& out);
  Status integer(const char* key, int& out);
  Status boolean(const char* key, bool& out);
  Status string(const char* key, std::string& out);
  Status vec3(const char* key, Eigen::Vector3d& out);
  Status numbers(const char* key, std::vector<double>& out);
  Status strings(const char* key, std::vector<std::string>& out);
  // A table of string keys to string values ({ eat = "E" }), as {key, value} pairs sorted by key.
  Status stringMap(const char* key, std::vector<std::pair<std::string, std::string>>& out);
  // Calls `read` with a reader for the sub-table `key` when present (must be a table).
  Status table(const char* key, const std::function<Status(TableReader&)>& read);
  // Error for a field's value: "FILE: PATH.key must be ...".
  Error invalid(const char* key, const std::string& what) const;
  // Error if any field was not read: "FILE: unknown field 'PATH.key'".
  Status finish() const;
  // Error unless the table was a table at all.
  const Status& status() const { return status_; }

 private:
  std::string field(const char* key) const;
  // Pushes t[key] (raw); returns its Lua type; removes key from the unread set.
  int push(const char* key);
  lua_State* L_;
  int index_;
  std::string file_, path_;
  std::set<std::string> unread_;
  Status status_;
};

}  // namespace feedsim::lua
