#include "cli/sweep_summary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <tuple>

#include "cli/run_report.hpp"
#include "feedsim/atomic_file.hpp"
#include "feedsim/number_text.hpp"

namespace fs = std::filesystem;

namespace feedsim::cli {
namespace {

// The report files of `dir` and `dir/runs`, sorted by name within each.
std::vector<std::string> reportFiles(const fs::path& dir) {
  std::vector<std::string> out;
  for (const fs::path& d : {dir, dir / "runs"}) {
    std::vector<std::string> here;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (e.path().extension() == ".json" && e.path().filename() != "summary.json" && e.is_regular_file(ec)) here.push_back(e.path().string());
    std::sort(here.begin(), here.end());
    out.insert(out.end(), here.begin(), here.end());
  }
  return out;
}

Json valueJson(const SceneSetting::Value& v) {
  if (const double* d = std::get_if<double>(&v)) return Json(*d);
  if (const bool* b = std::get_if<bool>(&v)) return Json(*b);
  if (const std::string* s = std::get_if<std::string>(&v)) return Json(*s);
  const auto& l = std::get<std::vector<double>>(v);
  return Json::numbers(l.begin(), l.end());
}

// CSV text of one cell: numbers shortest round-trip, strings quoted when they need it.
std::string cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string numberCell(double x) { return std::isfinite(x) ? shortestNumber(x) : ""; }

}  // namespace

const std::vector<std::string>& sweepMetrics() {
  static const std::vector<std::string> m = {"spilled",           "left",
                                             "particles_per_bite", "bites_per_min",
                                             "max_bites_per_min", "max_bites_per_min_excluding_regrouping",
                                             "finish_s",          "delivering_bites",
                                             "safety_stops",      "max_plate_force_n",
                                             "max_pusher_plate_force_n", "max_mouth_force_n",
                                             "sim_time_s",        "wall_time_s"};
  return m;
}

int SweepSummary::runs() const {
  int n = 0;
  for (const ConfigSummary& c : configurations) n += static_cast<int>(c.seeds.size());
  return n;
}

int SweepSummary::runsOk() const {
  int n = 0;
  for (const ConfigSummary& c : configurations) n += static_cast<int>(c.seeds.size() - c.failures.size());
  return n;
}

Result<SweepSummary> summarizeReports(const std::vector<std::string>& dirs) {
  std::vector<std::string> files;
  for (const std::string& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return fail(dir, "no such folder of run reports");
    for (const std::string& f : reportFiles(dir)) files.push_back(f);
  }
  return summarizeReportFiles(files);
}

Result<SweepSummary> summarizeReportFiles(const std::vector<std::string>& files) {
  SweepSummary out;
  struct Group {
    ConfigSummary c;
    std::map<std::string, std::vector<double>> values;
  };
  std::map<std::pair<std::string, std::vector<std::string>>, Group> groups;  // (source, settings text)
  {
    for (const std::string& file : files) {
      auto r = readRunReport(file);
      if (!r) {
        out.skipped.emplace_back(file, r.error().message);
        continue;
      }
      if (r->interrupted) {
        out.skipped.emplace_back(file, "interrupted (the run did not finish)");
        continue;
      }
      std::vector<SceneSetting> settings;
      for (const std::string& text : r->settings) {
        auto s = parseSceneSetting(text);
        if (!s) return fail(file, "settings: " + s.error().message);
        settings.push_back(s.value());
      }
      Group& g = groups[{r->source, r->settings}];
      if (std::find(g.c.seeds.begin(), g.c.seeds.end(), r->seed) != g.c.seeds.end()) {
        out.skipped.emplace_back(file, "a second report of seed " + std::to_string(r->seed) + " of this configuration");
        continue;
      }
      g.c.scenario = r->source;
      g.c.settings = settings;
      g.c.seeds.push_back(r->seed);
      g.c.reports.push_back(file);
      if (!r->ok) {
        g.c.ok = false;
        std::string why;
        for (const std::string& f : r->failed) why += (why.empty() ? "" : "; ") + f;
        g.c.failures.emplace_back(r->seed, why.empty() ? "not ok" : why);
      }
      for (const auto& [name, v] : runMetrics(r.value()))
        if (std::isfinite(v)) g.values[name].push_back(v);
    }
  }
  // The fields that vary: not the same value in every configuration (or not in every one).
  std::map<std::string, std::set<std::string>> texts;
  std::map<std::string, size_t> having;
  std::vector<std::map<std::string, SceneSetting>> last(groups.size());  // a setting applied twice counts with its last value
  size_t k = 0;
  for (const auto& [key, g] : groups) {
    for (const SceneSetting& s : g.c.settings) last[k][s.field] = s;
    for (const auto& [field, s] : last[k]) {
      texts[field].insert(formatSceneSetting(s));
      ++having[field];
    }
    ++k;
  }
  k = 0;
  for (auto& [key, g] : groups) {
    for (const auto& [field, s] : last[k])
      if (texts[field].size() > 1 || having[field] < groups.size()) g.c.fields.push_back(s);
    ++k;
    std::vector<size_t> order(g.c.seeds.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return g.c.seeds[a] < g.c.seeds[b]; });
    ConfigSummary c = g.c;
    for (size_t i = 0; i < order.size(); ++i) {
      c.seeds[i] = g.c.seeds[order[i]];
      c.reports[i] = g.c.reports[order[i]];
    }
    std::sort(c.failures.begin(), c.failures.end());
    for (const std::string& m : sweepMetrics()) c.metrics[m] = meanInterval(g.values[m]);
    out.configurations.push_back(std::move(c));
  }
  std::sort(out.configurations.begin(), out.configurations.end(), [](const ConfigSummary& a, const ConfigSummary& b) {
    std::vector<std::pair<std::string, SceneSetting::Value>> ka, kb;
    for (const SceneSetting& s : a.fields) ka.emplace_back(s.field, s.value);
    for (const SceneSetting& s : b.fields) kb.emplace_back(s.field, s.value);
    return std::tie(ka, a.scenario) < std::tie(kb, b.scenario);
  });
  return out;
}

Json summaryJson(const SweepSummary& s) {
  Json configs = Json::array();
  int ok = 0;
  for (const ConfigSummary& c : s.configurations) {
    ok += c.ok ? 1 : 0;
    Json fields = Json::object();
    for (const SceneSetting& f : c.fields) fields.set(f.field, valueJson(f.value));
    Json failures = Json::array();
    for (const auto& [seed, why] : c.failures) failures.push(Json::object().set("seed", static_cast<double>(seed)).set("why", why));
    Json seeds = Json::numbers(c.seeds.begin(), c.seeds.end());
    Json item = Json::object().set("fields", fields).set("scenario", c.scenario).set("runs", static_cast<int>(c.seeds.size()))
                    .set("seeds", seeds).set("ok", c.ok).set("failures", failures);
    for (const std::string& m : sweepMetrics()) {
      item.set(m, intervalJson(c.metrics.at(m)));
    }
    Json reports = Json::array();
    for (const std::string& r : c.reports) reports.push(r);
    item.set("reports", reports);
    configs.push(item);
  }
  Json skipped = Json::array();
  for (const auto& [file, why] : s.skipped) skipped.push(Json::object().set("report", file).set("why", why));
  return Json::object()
      .set("configurations_ok", ok)
      .set("configurations_total", static_cast<int>(s.configurations.size()))
      .set("runs", s.runs())
      .set("runs_ok", s.runsOk())
      .set("metrics", [] {
        Json m = Json::array();
        for (const std::string& k : sweepMetrics()) m.push(k);
        return m;
      }())
      .set("configurations", configs)
      .set("skipped", skipped);
}

std::string summaryCsv(const SweepSummary& s) {
  // The columns of the fields: each field that appears, vectors by component, in name order.
  std::map<std::string, size_t> width;  // field -> components (0: a scalar)
  for (const ConfigSummary& c : s.configurations)
    for (const SceneSetting& f : c.fields) {
      const auto* l = std::get_if<std::vector<double>>(&f.value);
      width[f.field] = std::max(width[f.field], l ? l->size() : 0);
    }
  std::string out;
  for (const auto& [field, n] : width) {
    if (n == 0) out += cell(field) + ",";
    for (size_t i = 1; i <= n; ++i) out += cell(field + "[" + std::to_string(i) + "]") + ",";
  }
  out += "runs,ok";
  for (const std::string& m : sweepMetrics()) out += "," + m + "_mean," + m + "_lo," + m + "_hi";
  out += "\n";
  for (const ConfigSummary& c : s.configurations) {
    std::string row;
    for (const auto& [field, n] : width) {
      const SceneSetting* f = nullptr;
      for (const SceneSetting& x : c.fields)
        if (x.field == field) f = &x;
      if (n == 0) {
        std::string text;
        if (f) {
          text = formatSceneSetting(*f);
          text = text.substr(text.find(" = ") + 3);
          if (const std::string* str = std::get_if<std::string>(&f->value)) text = *str;
        }
        row += cell(text) + ",";
      }
      const auto* l = f ? std::get_if<std::vector<double>>(&f->value) : nullptr;
      for (size_t i = 0; i < n; ++i) row += (l && i < l->size() ? numberCell((*l)[i]) : std::string()) + ",";
    }
    row += std::to_string(c.seeds.size()) + (c.ok ? ",true" : ",false");
    for (const std::string& m : sweepMetrics()) {
      const Interval& i = c.metrics.at(m);
      row += "," + numberCell(i.mean) + "," + numberCell(i.lo) + "," + numberCell(i.hi);
    }
    out += row + "\n";
  }
  return out;
}

Status writeSummary(const std::string& dir, const SweepSummary& s) {
  if (Status e = writeFileAtomically((fs::path(dir) / "summary.json").string(), summaryJson(s).dump(2) + "\n", "the sweep summary"); !e.ok()) return e;
  return writeFileAtomically((fs::path(dir) / "summary.csv").string(), summaryCsv(s), "the sweep summary table");
}

}  // namespace feedsim::cli
