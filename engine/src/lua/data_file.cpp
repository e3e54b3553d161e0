// loadDataFile: a sandboxed chunk's returned table copied into a DataValue tree (raw access only).
#include "feedsim/data_file.hpp"

#include <algorithm>
#include <filesystem>

#include "lua/lua_state.hpp"

namespace feedsim {
namespace {

constexpr int kMaxDepth = 32;
constexpr std::size_t kMaxEntries = 1'000'000;  // across the whole tree

struct Reader {
  lua_State* L;
  std::string file;
  std::size_t entries = 0;

  // The value at stack `index` (absolute); `where` names it ("grid.plate.x").
  Result<DataValue> read(int index, const std::string& where, int depth) {
    DataValue v;
    switch (lua_type(L, index)) {
      case LUA_TNIL: return v;
      case LUA_TBOOLEAN: v.kind = DataValue::Kind::Boolean; v.boolean = lua_toboolean(L, index) != 0; return v;
      case LUA_TNUMBER: v.kind = DataValue::Kind::Number; v.number = lua_tonumber(L, index); return v;
      case LUA_TSTRING: {
        std::size_t n = 0;
        const char* s = lua_tolstring(L, index, &n);
        v.kind = DataValue::Kind::String;
        v.text.assign(s, n);
        return v;
      }
      case LUA_TTABLE: break;
      default: return fail(file, (where.empty() ? "the value" : where) + ": a " + lua_typename(L, lua_type(L, index)) + " is not data");
    }
    if (depth >= kMaxDepth) return fail(file, "nested deeper than " + std::to_string(kMaxDepth) + " tables");
    if (!lua_checkstack(L, 4)) return fail(file, "too deeply nested");
    v.kind = DataValue::Kind::Table;
    const lua_Unsigned n = lua_rawlen(L, index);
    lua_pushnil(L);
    while (lua_next(L, index) != 0) {  // raw traversal: key at -2, value at -1
      if (++entries > kMaxEntries) {
        lua_pop(L, 2);
        return fail(file, "more than " + std::to_string(kMaxEntries) + " values");
      }
      const int value = lua_gettop(L);
      std::string key;
      bool in_sequence = false;
      lua_Integer k = 0;
      if (lua_type(L, -2) == LUA_TSTRING) {
        std::size_t len = 0;
        const char* s = lua_tolstring(L, -2, &len);  // a string key: no conversion
        key.assign(s, len);
      } else if (lua_isinteger(L, -2) && (k = lua_tointeger(L, -2)) >= 1 && static_cast<lua_Unsigned>(k) <= n) {
        in_sequence = true;
      } else {
        lua_pop(L, 2);
        return fail(file, (where.empty() ? std::string("the table") : where) + ": keys must be strings or 1.." + std::to_string(n));
      }
      const std::string at = in_sequence ? where + "[" + std::to_string(k) + "]" : (where.empty() ? key : where + "." + key);
      auto item = read(value, at, depth + 1);
      lua_pop(L, 1);  // the value; the key stays for lua_next
      if (!item) {
        lua_pop(L, 1);
        return item.error();
      }
      if (in_sequence) {
        if (v.items.size() < n) v.items.resize(n);
        v.items[static_cast<std::size_t>(k - 1)] = std::move(item.value());
      } else {
        v.fields.emplace_back(std::move(key), std::move(item.value()));
      }
    }
    v.items.resize(n);
    std::sort(v.fields.begin(), v.fields.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    return v;
  }
};

}  // namespace

DataValue::DataValue() = default;
DataValue::DataValue(const DataValue&) = default;
DataValue::DataValue(DataValue&&) noexcept = default;
DataValue& DataValue::operator=(const DataValue&) = default;
DataValue& DataValue::operator=(DataValue&&) noexcept = default;
DataValue::~DataValue() = default;

const DataValue* DataValue::find(const std::string& key) const {
  for (const auto& [k, v] : fields)
    if (k == key) return &v;
  return nullptr;
}

const char* DataValue::typeName() const {
  switch (kind) {
    case Kind::Nil: return "nil";
    case Kind::Boolean: return "boolean";
    case Kind::Number: return "number";
    case Kind::String: return "string";
    case Kind::Table: return "table";
  }
  return "?";
}

Result<DataValue> loadDataFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return fail(path, "cannot open: file not found");
  lua::LuaState lua;
  if (Status s = lua.runFile(path, 1); !s.ok()) return s.error();
  if (lua_type(lua.L(), -1) != LUA_TTABLE) return fail(path, std::string("must return a table (got ") + luaL_typename(lua.L(), -1) + ")");
  Reader r{lua.L(), path};
  return r.read(lua_gettop(lua.L()), "", 0);
}

}  // namespace feedsim
