#include "lua/table_reader.hpp"

#include <algorithm>
#include <cmath>

namespace feedsim::lua {
namespace {

std::string typeName(lua_State* L, int t) { return lua_typename(L, t); }

// Pops the value pushed by push() when it goes out of scope.
struct Pop {
  lua_State* L;
  ~Pop() { lua_pop(L, 1); }
};

}  // namespace

TableReader::TableReader(lua_State* L, int index, std::string file, std::string path)
    : L_(L), index_(lua_absindex(L, index)), file_(std::move(file)), path_(std::move(path)) {
  if (!lua_istable(L_, index_)) {
    status_ = fail(file_, (path_.empty() ? std::string("the scene") : path_) + " must be a table (got " +
                              typeName(L_, lua_type(L_, index_)) + ")");
    return;
  }
  lua_pushnil(L_);
  while (lua_next(L_, index_) != 0) {
    if (lua_type(L_, -2) == LUA_TSTRING) {
      unread_.insert(lua_tostring(L_, -2));
    } else if (status_.ok()) {
      status_ = fail(file_, (path_.empty() ? std::string("the scene") : path_) +
                                " must have only named fields (found a " + typeName(L_, lua_type(L_, -2)) + " key)");
    }
    lua_pop(L_, 1);
  }
}

std::string TableReader::field(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

Error TableReader::invalid(const char* key, const std::string& what) const { return fail(file_, field(key) + " " + what); }

int TableReader::push(const char* key) {
  unread_.erase(key);
  lua_pushstring(L_, key);
  return lua_rawget(L_, index_);
}

Status TableReader::number(const char* key, double& out) {
  const int t = push(key);
  Pop pop{L_};
  if (t == LUA_TNIL) return {};
  if (t != LUA_TNUMBER) return invalid(key, "must be a number (got " + typeName(L_, t) + ")");
  const double v = lua_tonumber(L_, -1);
  if (!std::isfinite(v)) return invalid(key, "must be a finite number");
  out = v;
  return {};
}

Status TableReader::integer(const char* key, int& out) {
  double v = out;
  if (Status s = number(key, v); !s.ok()) return s;
  if (v != std::floor(v) || std::abs(v) > 2147483647.0) return invalid(key, "must be an integer (got " + std::to_string(v) + ")");
  out = static_cast<int>(v);
  return {};
}

Status TableReader::boolean(const char* key, bool& out) {
  const int t = push(key);
  Pop pop{L_};
  if (t == LUA_TNIL) return {};
  if (t != LUA_TBOOLEAN) return invalid(key, "must be true or false (got " + typeName(L_, t) + ")");
  out = lua_toboolean(L_, -1);
  return {};
}

Status TableReader::string(const char* key, std::string& out) {
  const int t = push(key);
  Pop pop{L_};
  if (t == LUA_TNIL) return {};
  if (t != LUA_TSTRING) return invalid(key, "must be a string (got " + typeName(L_, t) + ")");
  out = lua_tostring(L_, -1);
  return {};
}

Status TableReader::numbers(const char* key, std::vector<double>& out) {
  const int t = push(key);
  Pop pop{L_};
  if (t == LUA_TNIL) return {};
  if (t != LUA_TTABLE) return invalid(key, "must be a list of numbers (got " + typeName(L_, t) + ")");
  std::vector<double> v;
  const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L_, -1));
  for (lua_Integer i = 1; i <= n; ++i) {
    const int et = lua_rawgeti(L_, -1, i);
    const double x = lua_tonumber(L_, -1);
    lua_pop(L_, 1);
    if (et != LUA_TNUMBER || !std::isfinite(x))
      return fail(file_, field(key) + "[" + std::to_string(i) + "] must be a finite number (got " + typeName(L_, et) + ")");
    v.push_back(x);
  }
  out = std::move(v);
  return {};
}

Status TableReader::strings(const char* key, std::vector<std::string>& out) {
  const int t = push(key);
  Pop pop{L_};
  if (t == LUA_TNIL) return {};
  if (t != LUA_TTABLE) return invalid(key, "must be a list of strings (got " + typeName(L_, t) + ")");
  std::vector<std::string> v;
  const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L_, -1));
  for (lua_Integer i = 1; i <= n; ++i) {
    const int et = lua_rawgeti(L_, -1, i);
    if (et != LUA_TSTRING) {
      lua_pop(L_, 1);
      return fail(file_, field(key) + "[" + std::to_string(i) + "] must be a string (got " + typeName(L_, et) + ")");
    }
    v.emplace_back(lua_tostring(L_, -1));
    lua_pop(L_, 1);
  }
  out = std::move(v);
  return {};
}

Status TableReader::stringMap(const char* key, std::vector<std::pair<std::string, std::string>>& out) {
  const int t = push(key);
  Pop pop{L_};
  if (t == LUA_TNIL) return {};
  if (t != LUA_TTABLE) return invalid(key, "must be a table of names to strings (got " + typeName(L_, t) + ")");
  std::vector<std::pair<std::string, std::string>> v;
  lua_pushnil(L_);
  while (lua_next(L_, -2) != 0) {
    if (lua_type(L_, -2) != LUA_TSTRING) {
      const std::string kt = typeName(L_, lua_type(L_, -2));
      lua_pop(L_, 2);
      return fail(file_, field(key) + " must have names as keys (got a " + kt + " key)");
    }
    const std::string k = lua_tostring(L_, -2);
    if (lua_type(L_, -1) != LUA_TSTRING) {
      const std::string vt = typeName(L_, lua_type(L_, -1));
      lua_pop(L_, 2);
      return fail(file_, field(key) + "." + k + " must be a string (got " + vt + ")");
    }
    v.emplace_back(k, lua_tostring(L_, -1));
    lua_pop(L_, 1);
  }
  std::sort(v.begin(), v.end());
  out = std::move(v);
  return {};
}

Status TableReader::vec3(const char* key, Eigen::Vector3d& out) {
  std::vector<double> v{out.x(), out.y(), out.z()};
  const bool present = [&] {
    lua_pushstring(L_, key);
    const bool p = lua_rawget(L_, index_) != LUA_TNIL;
    lua_pop(L_, 1);
    return p;
  }();
  if (Status s = numbers(key, v); !s.ok()) return s;
  if (present && v.size() != 3) return invalid(key, "must have 3 numbers {x, y, z} (got " + std::to_string(v.size()) + ")");
  out = Eigen::Vector3d(v[0], v[1], v[2]);
  return {};
}

Status TableReader::table(const char* key, const std::function<Status(TableReader&)>& read) {
  const int t = push(key);
  Pop pop{L_};
  if (t == LUA_TNIL) return {};
  if (t != LUA_TTABLE) return invalid(key, "must be a table (got " + typeName(L_, t) + ")");
  TableReader sub(L_, -1, file_, field(key));
  if (!sub.status().ok()) return sub.status();
  if (Status s = read(sub); !s.ok()) return s;
  return sub.finish();
}

Status TableReader::finish() const {
  if (!status_.ok()) return status_;
  if (unread_.empty()) return {};
  return fail(file_, "unknown field '" + field(unread_.begin()->c_str()) + "'");
}

}  // namespace feedsim::lua
