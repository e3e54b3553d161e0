#include "cli/sweep_spec.hpp"

#include <cmath>
#include <filesystem>
#include <set>

#include "feedsim/data_dir.hpp"
#include "feedsim/data_file.hpp"
#include "feedsim/number_text.hpp"

namespace fs = std::filesystem;

namespace feedsim::cli {
namespace {

using Kind = DataValue::Kind;

// Reads the spec's table; every error goes through bad() so it names the file and the key.
struct SpecReader {
  const std::string& file;
  bool allow_io = false;

  Error bad(const std::string& key, const std::string& what) const { return fail(file, key + ": " + what); }

  Status known(const DataValue& t, const std::string& where, const std::set<std::string>& keys) const {
    if (!t.items.empty()) return bad(where.empty() ? "the spec" : where, "expected named keys, not a list");
    for (const auto& [k, v] : t.fields)
      if (!keys.count(k)) return fail(file, "unknown key '" + (where.empty() ? k : where + "." + k) + "'");
    return {};
  }

  // A setting's value: a number, a boolean, a string or a list of numbers (as --set takes them).
  Result<SceneSetting::Value> value(const DataValue& v, const std::string& key) const {
    switch (v.kind) {
      case Kind::Number:
        if (!std::isfinite(v.number)) return bad(key, "must be finite");
        return SceneSetting::Value(v.number);
      case Kind::Boolean: return SceneSetting::Value(v.boolean);
      case Kind::String: return SceneSetting::Value(v.text);
      case Kind::Table: {
        if (!v.fields.empty() || v.items.empty()) return bad(key, "a list value must be a non-empty list of numbers");
        std::vector<double> list;
        for (size_t i = 0; i < v.items.size(); ++i) {
          if (v.items[i].kind != Kind::Number || !std::isfinite(v.items[i].number))
            return bad(key + "[" + std::to_string(i + 1) + "]", "must be a finite number");
          list.push_back(v.items[i].number);
        }
        return SceneSetting::Value(list);
      }
      case Kind::Nil: break;
    }
    return bad(key, "missing value");
  }

  // A scene field name as --set takes it (checked by parsing "FIELD = 0").
  Status fieldName(const std::string& field, const std::string& key) const {
    auto parsed = parseSceneSetting(field + " = 0");
    if (!parsed || parsed->field != field) return bad(key, "'" + field + "' is not a scene field name (a dotted path such as plate.inner_radius)");
    return {};
  }

  Result<std::vector<double>> numbers(const DataValue& v, const std::string& key, bool& scalar) const {
    auto x = value(v, key);
    if (!x) return x.error();
    if (const double* d = std::get_if<double>(&x.value())) {
      scalar = true;
      return std::vector<double>{*d};
    }
    if (const auto* l = std::get_if<std::vector<double>>(&x.value())) return *l;
    return bad(key, std::string("must be a number or a list of numbers (got ") + v.typeName() + ")");
  }

  Result<int> count(const DataValue& v, const std::string& key, int lo, int hi) const {
    if (v.kind != Kind::Number || v.number != std::floor(v.number) || v.number < lo || v.number > hi)
      return bad(key, "must be a whole number in " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(v.number);
  }

  // A file the spec names (its scenario or scene): below the spec's folder or the data folder.
  Status confined(const std::string& key, const std::string& text, const std::string& resolved, const fs::path& dir) const {
    if (allow_io) return {};
    if (Status e = checkConfinedPath(text, key, resolved, {dir.empty() ? "." : dir.string(), dataDir()}); !e.ok()) return fail(file, e.error().message);
    return {};
  }
  // A setting's value that names a file (a scene's file or the profile): relative, without '..'
  // (a profile also below the spec's folder).
  Status confinedValue(const std::string& field, const std::string& key, const SceneSetting::Value& v) const {
    if (allow_io) return {};
    if (Status e = checkConfinedSetting(field, v, key, fs::path(file).parent_path().string()); !e.ok()) return fail(file, e.error().message);
    return {};
  }

  Status read(const DataValue& t, SweepSpec& s) const {
    if (Status e = known(t, "", {"scenario", "scene", "seeds", "set", "grid", "random"}); !e.ok()) return e;
    const fs::path dir = fs::path(file).parent_path();
    const DataValue* scenario = t.find("scenario");
    if (!scenario || scenario->kind != Kind::String || scenario->text.empty())
      return bad("scenario", "expected the scenario file's path (relative to the spec's folder or the project)");
    s.scenario = fs::absolute(resolvePath(dir.string(), scenario->text)).lexically_normal().string();
    if (Status e = confined("scenario", scenario->text, s.scenario, dir); !e.ok()) return e;
    std::error_code ec;
    if (!fs::is_regular_file(s.scenario, ec)) return bad("scenario", "no such file '" + scenario->text + "'");
    if (const DataValue* scene = t.find("scene")) {
      if (scene->kind != Kind::String || scene->text.empty()) return bad("scene", "expected a scene file's path");
      s.scene = fs::absolute(resolvePath(dir.string(), scene->text)).lexically_normal().string();
      if (Status e = confined("scene", scene->text, s.scene, dir); !e.ok()) return e;
      if (!fs::is_regular_file(s.scene, ec)) return bad("scene", "no such file '" + scene->text + "'");
    }
    if (Status e = seeds(t.find("seeds"), s); !e.ok()) return e;
    if (const DataValue* set = t.find("set")) {
      if (set->kind != Kind::Table || !set->items.empty()) return bad("set", "expected a table of FIELD = VALUE");
      for (const auto& [field, v] : set->fields) {
        if (Status e = fieldName(field, "set." + field); !e.ok()) return e;
        auto x = value(v, "set." + field);
        if (!x) return x.error();
        if (Status e = confinedValue(field, "set." + field, x.value()); !e.ok()) return e;
        s.fixed.push_back({field, x.value()});
      }
    }
    std::set<std::string> varying;
    if (const DataValue* grid = t.find("grid")) {
      if (grid->kind != Kind::Table || !grid->items.empty() || grid->fields.empty())
        return bad("grid", "expected a non-empty table of FIELD = {values...}");
      for (const auto& [field, list] : grid->fields) {
        const std::string key = "grid." + field;
        if (Status e = fieldName(field, key); !e.ok()) return e;
        if (list.kind != Kind::Table || !list.fields.empty() || list.items.empty()) return bad(key, "expected a non-empty list of values");
        std::vector<SceneSetting::Value> values;
        for (size_t i = 0; i < list.items.size(); ++i) {
          auto x = value(list.items[i], key + "[" + std::to_string(i + 1) + "]");
          if (!x) return x.error();
          if (Status e = confinedValue(field, key + "[" + std::to_string(i + 1) + "]", x.value()); !e.ok()) return e;
          values.push_back(x.value());
        }
        varying.insert(field);
        s.grid.emplace_back(field, std::move(values));
      }
    }
    if (const DataValue* random = t.find("random")) {
      if (Status e = readRandom(*random, s, varying); !e.ok()) return e;
    }
    for (const SceneSetting& f : s.fixed)
      if (varying.count(f.field)) return bad("set." + f.field, "also varied by the grid or the random sample");
    return {};
  }

  Status seeds(const DataValue* v, SweepSpec& s) const {
    if (!v) {
      s.seeds = {1};
      return {};
    }
    if (v->kind == Kind::Number) {
      auto n = count(*v, "seeds", 1, 10000);
      if (!n) return n.error();
      for (int i = 1; i <= n.value(); ++i) s.seeds.push_back(static_cast<std::uint64_t>(i));
      return {};
    }
    if (v->kind != Kind::Table || !v->fields.empty() || v->items.empty())
      return bad("seeds", "expected a count (seeds 1..N) or a non-empty list of seeds");
    std::set<std::uint64_t> seen;
    for (size_t i = 0; i < v->items.size(); ++i) {
      auto n = count(v->items[i], "seeds[" + std::to_string(i + 1) + "]", 0, 2147483647);
      if (!n) return n.error();
      if (!seen.insert(static_cast<std::uint64_t>(n.value())).second) return bad("seeds[" + std::to_string(i + 1) + "]", "repeats seed " + std::to_string(n.value()));
      s.seeds.push_back(static_cast<std::uint64_t>(n.value()));
    }
    return {};
  }

  Status readRandom(const DataValue& r, SweepSpec& s, std::set<std::string>& varying) const {
    if (r.kind != Kind::Table) return bad("random", "expected { n = N, seed = S, fields = { FIELD = { lo = ..., hi = ... } } }");
    if (Status e = known(r, "random", {"n", "seed", "fields"}); !e.ok()) return e;
    const DataValue* n = r.find("n");
    if (!n) return bad("random.n", "missing: how many random configurations");
    auto count_n = count(*n, "random.n", 1, 100000);
    if (!count_n) return count_n.error();
    s.random_n = count_n.value();
    if (const DataValue* seed = r.find("seed")) {
      auto v = count(*seed, "random.seed", 0, 2147483647);
      if (!v) return v.error();
      s.random_seed = static_cast<std::uint64_t>(v.value());
    }
    const DataValue* fields = r.find("fields");
    if (!fields || fields->kind != Kind::Table || !fields->items.empty() || fields->fields.empty())
      return bad("random.fields", "expected a non-empty table of FIELD = { lo = ..., hi = ... } or { values = {...} }");
    for (const auto& [field, def] : fields->fields) {
      const std::string key = "random.fields." + field;
      if (Status e = fieldName(field, key); !e.ok()) return e;
      if (varying.count(field)) return bad(key, "also a grid field");
      if (def.kind != Kind::Table) return bad(key, "expected { lo = ..., hi = ... } or { values = {...} }");
      if (Status e = known(def, key, {"lo", "hi", "values"}); !e.ok()) return e;
      RandomField f;
      f.field = field;
      if (const DataValue* values = def.find("values")) {
        if (def.find("lo") || def.find("hi")) return bad(key, "give either lo and hi or values");
        if (values->kind != Kind::Table || !values->fields.empty() || values->items.empty())
          return bad(key + ".values", "expected a non-empty list of values");
        for (size_t i = 0; i < values->items.size(); ++i) {
          auto x = value(values->items[i], key + ".values[" + std::to_string(i + 1) + "]");
          if (!x) return x.error();
          if (Status e = confinedValue(field, key + ".values[" + std::to_string(i + 1) + "]", x.value()); !e.ok()) return e;
          f.values.push_back(x.value());
        }
      } else {
        const DataValue *lo = def.find("lo"), *hi = def.find("hi");
        if (!lo || !hi) return bad(key, "expected both lo and hi");
        bool scalar_lo = false, scalar_hi = false;
        auto l = numbers(*lo, key + ".lo", scalar_lo);
        if (!l) return l.error();
        auto h = numbers(*hi, key + ".hi", scalar_hi);
        if (!h) return h.error();
        if (scalar_lo != scalar_hi || l->size() != h->size()) return bad(key, "lo and hi must both be numbers or lists of one length");
        for (size_t i = 0; i < l->size(); ++i)
          if (!((*l)[i] <= (*h)[i])) return bad(key, "lo must not be above hi (component " + std::to_string(i + 1) + ": " +
                                                           shortestNumber((*l)[i]) + " > " + shortestNumber((*h)[i]) + ")");
        f.lo = l.value();
        f.hi = h.value();
        f.scalar = scalar_lo;
      }
      varying.insert(field);
      s.random.push_back(std::move(f));
    }
    return {};
  }
};

}  // namespace

Result<SweepSpec> loadSweepSpec(const std::string& path, bool allow_io) {
  auto data = loadDataFile(path);
  if (!data) return data.error();
  SweepSpec s;
  s.file = path;
  s.allow_io = allow_io;
  if (Status e = SpecReader{path, allow_io}.read(data.value(), s); !e.ok()) return e.error();
  return s;
}

std::vector<SceneSetting> runSettings(const SweepSpec& spec, const SweepConfig& config) {
  std::vector<SceneSetting> all = spec.fixed;
  all.insert(all.end(), config.fields.begin(), config.fields.end());
  return all;
}

}  // namespace feedsim::cli
