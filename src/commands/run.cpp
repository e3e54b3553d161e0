// feedsim run SCENARIO.lua / feedsim replay FILE.keys: headless feeding sessions, with a report
// (JSON), a trace (CSV), a key log (.keys) and a printed summary.
#include <charconv>
#include <cmath>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <unistd.h>
#include <fstream>
#include <iostream>
#include <map>

#include "cli/common.hpp"
#include "cli/json.hpp"
#include "cli/outputs.hpp"
#include "commands/commands.hpp"
#include "commands/run_options.hpp"
#include "feedsim/atomic_file.hpp"
#include "feedsim/golden.hpp"
#include "feedsim/keys.hpp"
#include "feedsim/number_text.hpp"
#include "feedsim/run.hpp"

namespace feedsim::cli {
namespace {

std::vector<OptionSpec> outputOptions() {
  return {{"report", "FILE.json", "write the run's report (events, states, recorded points, errors, trace hash)"},
          {"trace", "FILE.csv", "write the trace: one row per control tick, with button_eat,button_gather,button_record"},
          {"keys-out", "FILE.keys", "write the key events as a key log that `feedsim replay` reproduces"},
          {"seed", "N", "seed of everything random (default: the scene's)"},
          {"scene", "SCENE.lua", "scene file (default: the scenario's use_scene, the key log's header, or the default scene)"},
          {"contacts", "FILE.csv", "write every contact event (begin and end of each touching pair)"},
          {"golden", "FILE", "compare the run's contact summary and safety stops with this golden file (mismatch: exit 1, with a diff)"},
          {"write-golden", "FILE", "write the run's contact summary and safety stops as a golden file"},
          {"set", "FIELD=VALUE", "set a scene field, VALUE as Lua text: --set user.mode='\"toggle\"'", true},
          {"progress", "", "show the simulated time, steps and cycles while running (default on a terminal)"},
          {"no-progress", "", "do not show progress"},
          {"quiet", "", "print only errors"}};
}

const CommandSpec kRunSpec{
    "run", "SCENARIO.lua [options]",
    "Runs a scenario script (a simulated user, docs/lua-api.md) headless, as fast as the machine allows,\n"
    "and prints a summary. Exit code 0 when the scenario ended without an error, 1 otherwise (the\n"
    "report is written either way).",
    [] {
      auto o = outputOptions();
      o.push_back({"allow-io", "", "trusted scenario: io, os and require from anywhere, and the files it and its scene name"});
      return o;
    }(),
    1, 1};

const CommandSpec kReplaySpec{"replay", "FILE.keys [options]",
                              "Replays a key log (docs/formats.md) headless: the scene and seed of its header unless\n"
                              "--scene / --seed say otherwise, until its recorded duration (or until the arm rests\n"
                              "after the last event). Same outputs as `feedsim run`.",
                              [] {
                                auto o = outputOptions();
                                o.push_back({"allow-io", "", "trusted key log: the files its scene and its settings name from anywhere"});
                                return o;
                              }(),
                              1, 1};

Json vecJson(const Eigen::Vector3d& v) { return Json::numbers(v.data(), v.data() + 3); }

// The files a run writes (cli/outputs.hpp).
const std::vector<OutputSpec> kOutputs = {{"report", "the report"},
                                          {"trace", "the trace"},
                                          {"keys-out", "the key log"},
                                          {"contacts", "the contact events"},
                                          {"write-golden", "the golden file"}};

// The trace is written by the session as it runs: into a hidden file beside the target, renamed
// over it when the run ends.
std::string traceTemporary(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + "." + std::to_string(::getpid()) + ".trace.tmp")).string();
}

Json timeOrNull(double t) { return t >= 0.0 ? Json(t) : Json(); }

// The report's `pace` (docs/report.md): the paper's bites and their windows.
Json paceJson(const Pace& p) {
  Json spans = Json::array();
  for (const TimeSpan& s : p.regrouping) spans.push(Json::array().push(s.start).push(s.end));
  return Json::object()
      .set("start_s", timeOrNull(p.start))
      .set("bite_times_s", Json::numbers(p.bite_times.begin(), p.bite_times.end()))
      .set("bite_particles", Json::numbers(p.bite_particles.begin(), p.bite_particles.end()))
      .set("mean_per_min", p.mean_per_min)
      .set("max_per_min", p.max.count)
      .set("max_window_start_s", timeOrNull(p.max.start))
      .set("regrouping_s", p.regrouping_s)
      .set("regrouping", spans)
      .set("max_per_min_excluding_regrouping", p.max_excluding_regrouping.count)
      .set("max_window_start_excluding_regrouping_s", timeOrNull(p.max_excluding_regrouping.start))
      .set("mean_per_min_excluding_regrouping", p.mean_excluding_regrouping)
      .set("finish_s", timeOrNull(p.finish));
}

// The report's `series`: the meal sampled once per period.
Json seriesJson(const MealSeries& s, bool has_food) {
  Json food;
  if (has_food) {
    auto column = [&](int FoodCounts::*field) {
      Json a = Json::array();
      for (const FoodCounts& f : s.food) a.push(f.*field);
      return a;
    };
    food = Json::object()
               .set("on_plate", column(&FoodCounts::on_plate))
               .set("on_spoon", column(&FoodCounts::on_spoon))
               .set("delivered", column(&FoodCounts::delivered))
               .set("spilled", column(&FoodCounts::spilled))
               .set("on_face", column(&FoodCounts::on_face));
  }
  auto numbers = [](const std::vector<double>& v) { return Json::numbers(v.begin(), v.end()); };
  return Json::object()
      .set("period_s", s.period_s)
      .set("t", numbers(s.t))
      .set("food", food)
      .set("max_force_n", Json::object()
                              .set("utensil_plate", numbers(s.utensil_plate_n))
                              .set("arm_head", numbers(s.arm_head_n))
                              .set("arm_table", numbers(s.arm_table_n)));
}

Json reportJson(const RunResult& r, bool interrupted) {
  Json events = Json::array();
  for (const SessionEvent& e : r.events)
    events.push(Json::object().set("t", e.t).set("kind", e.kind).set("detail", e.detail));
  Json states = Json::array();
  for (const auto& s : r.states_visited) states.push(s);
  Json recorded = Json::object();
  recorded.set("mouth", r.record.mouth ? vecJson(*r.record.mouth) : Json());
  recorded.set("plate_centre", r.record.plate_centre ? vecJson(*r.record.plate_centre) : Json());
  recorded.set("plate_radius", r.record.plate_radius ? Json(*r.record.plate_radius) : Json());
  recorded.set("edge_points", r.record.edge_points);
  Json errors = Json::array();
  for (const auto& e : r.errors) errors.push(e);
  Json settings = Json::array();
  for (const auto& s : r.settings) settings.push(formatSceneSetting(s));
  Json contacts = Json::array();
  for (const ContactPairSummary& c : r.contacts)
    contacts.push(Json::object()
                      .set("a", c.a)
                      .set("b", c.b)
                      .set("count", c.count)
                      .set("first_t", c.first_t)
                      .set("last_t", c.last_t)
                      .set("duration_s", c.duration_s)
                      .set("max_force_n", c.max_force_n)
                      .set("max_impulse_ns", c.max_impulse_ns)
                      .set("max_penetration_m", c.max_penetration_m));
  Json stops = Json::array();
  for (const SafetyStop& s : r.safety_stops)
    stops.push(Json::object().set("t", s.t).set("a", s.a).set("b", s.b).set("force_n", s.force_n).set("rule", s.rule));
  const MealStats& m = r.meal;
  const Pace pace = m.pace();
  Json per_bite = Json::array();
  for (const Bite& b : m.bites) per_bite.push(b.delivered);
  Json regroups = Json::array();
  for (const RegroupShare& g : m.regroups)
    regroups.push(Json::object()
                      .set("t_start", g.t_start)
                      .set("t_end", g.t_end)
                      .set("central_before", g.central_before)
                      .set("central_after", g.central_after));
  Json food = r.has_food ? Json::object()
                               .set("initial", m.food.initial)
                               .set("on_plate", m.food.on_plate)
                               .set("on_spoon", m.food.on_spoon)
                               .set("delivered", m.food.delivered)
                               .set("spilled", m.food.spilled)
                               .set("on_face", m.food.on_face)
                         : Json();
  Json expectations = Json::array();
  for (const auto& e : r.expectations) expectations.push(Json::object().set("name", e.name).set("ok", e.ok).set("detail", e.detail));
  return Json::object()
      .set("source", r.source)
      .set("scene", r.scene)
      .set("seed", static_cast<double>(r.seed))
      .set("settings", settings)
      .set("ok", r.ok())
      .set("interrupted", interrupted)
      .set("sim_time_s", r.sim_time)
      .set("wall_time_s", r.wall_time)
      .set("steps", r.steps)
      .set("cycles", r.cycles)
      .set("events", events)
      .set("states_visited", states)
      .set("recorded", recorded)
      .set("contacts", contacts)
      .set("safety_stops", stops)
      .set("food", food)
      .set("bites", Json::object()
                        .set("attempted", static_cast<int>(m.bites.size()))
                        .set("successful", m.successfulBites())
                        .set("at_mouth", static_cast<int>(m.mouth_bites.size())))
      .set("particles_per_bite", per_bite)
      .set("bites_per_min", pace.mean_per_min)
      .set("pace", paceJson(pace))
      .set("regroups", regroups)
      .set("series", seriesJson(m.series, r.has_food))
      .set("expectations", expectations)
      .set("errors", errors)
      .set("trace_sha256", r.trace_sha256);
}

void printSummary(const char* cmd, const RunResult& r) {
  std::printf("feedsim %s: %s on %s (seed %llu)\n", cmd, r.source.c_str(), r.scene.empty() ? "(no scene)" : r.scene.c_str(),
              static_cast<unsigned long long>(r.seed));
  std::printf("  simulated %.2f s in %.2f s of wall time\n", r.sim_time, r.wall_time);
  std::map<std::string, int> kinds;
  for (const auto& e : r.events) ++kinds[e.kind];
  std::printf("  steps %d, eating cycles %d, events %zu", r.steps, r.cycles, r.events.size());
  const char* sep = " (";
  for (const auto& [k, n] : kinds) {
    std::printf("%s%s %d", sep, k.c_str(), n);
    sep = ", ";
  }
  std::printf("%s\n", r.events.empty() ? "" : ")");
  std::string states;
  for (const auto& s : r.states_visited) states += (states.empty() ? "" : ", ") + s;
  std::printf("  states visited: %s\n", states.c_str());
  if (r.record.mouth) std::printf("  mouth at (%.4f, %.4f, %.4f)\n", r.record.mouth->x(), r.record.mouth->y(), r.record.mouth->z());
  if (r.record.plate_centre)
    std::printf("  plate centre at (%.4f, %.4f, %.4f)%s", r.record.plate_centre->x(), r.record.plate_centre->y(),
                r.record.plate_centre->z(), r.record.plate_radius ? "" : "\n");
  if (r.record.plate_radius) std::printf(", inner radius %.4f m\n", *r.record.plate_radius);
  if (r.has_food) {
    const MealStats& m = r.meal;
    const FoodCounts& f = m.food;
    auto pct = [&](int n) { return f.initial ? 100.0 * n / f.initial : 0.0; };
    std::printf("  %-10s %8s %8s %8s %8s %8s %8s\n", "food", "initial", "on plate", "on spoon", "delivered", "spilled", "on face");
    std::printf("  %-10s %8d %8d %8d %9d %8d %8d\n", "particles", f.initial, f.on_plate, f.on_spoon, f.delivered, f.spilled, f.on_face);
    std::printf("  %-10s %7.1f%% %7.1f%% %7.1f%% %8.1f%% %7.1f%% %7.1f%%\n", "share", 100.0, pct(f.on_plate), pct(f.on_spoon),
                pct(f.delivered), pct(f.spilled), pct(f.on_face));
    std::printf("  scoops %zu attempted, %d delivered", m.bites.size(), m.successfulBites());
    if (!m.bites.empty()) std::printf(", %.1f particles per scoop", static_cast<double>(f.delivered) / static_cast<double>(m.bites.size()));
    std::printf("\n");
    const Pace p = m.pace();
    std::printf("  bites at the mouth %zu: %.2f per minute on average, at most %d in 60 s (%d without the %.0f s of regrouping)",
                p.bite_times.size(), p.mean_per_min, p.max.count, p.max_excluding_regrouping.count, p.regrouping_s);
    if (p.finish >= 0.0) std::printf(", plate finished in %.0f s", p.finish);
    std::printf("\n");
    for (const RegroupShare& g : m.regroups)
      std::printf("  regroup at %.1f s: central third %.1f%% -> %.1f%% of the food on the plate\n", g.t_start,
                  100.0 * g.central_before, 100.0 * g.central_after);
  }
  for (const SafetyStop& s : r.safety_stops)
    std::printf("  SAFETY STOP at %.2f s: %s (%s / %s, %.2f N)\n", s.t, s.rule.c_str(), s.a.c_str(), s.b.c_str(), s.force_n);
  if (!r.contacts.empty()) {
    std::printf("  %-28s %-28s %6s %10s %11s %13s %9s\n", "contact a", "b", "count", "touching", "max force", "max impulse",
                "max depth");
    for (const ContactPairSummary& c : r.contacts)
      std::printf("  %-28s %-28s %6d %8.2f s %9.2f N %9.2f mNs %6.2f mm\n", c.a.c_str(), c.b.c_str(), c.count, c.duration_s,
                  c.max_force_n, c.max_impulse_ns * 1000.0, c.max_penetration_m * 1000.0);
  }
  for (const auto& e : r.expectations)
    std::printf("  expect %-44s %s%s%s\n", e.name.c_str(), e.ok ? "ok" : "FAILED", e.detail.empty() ? "" : ": ", e.detail.c_str());
  std::printf("  trace sha256 %s\n", r.trace_sha256.c_str());
}

Status writeText(const std::string& path, const std::string& text, const char* what) {
  return writeFileAtomically(path, text, what);
}

// Whether runOptions() turned the progress line on (it ends without a newline on a terminal).
bool progressShown(const ParsedArgs& args) {
  return !args.has("quiet") && !args.has("no-progress") && isatty(fileno(stdout)) != 0;
}

// Writes the outputs, prints the summary and the errors; the exit code. A golden mismatch is an
// error of the run (it lands in the report).
int finish(const char* cmd, RunResult r, const ParsedArgs& args) {
  const int sig = interruptSignal();
  if (sig)
    r.errors.push_back(std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + " after " +
                       shortestNumber(std::round(r.sim_time * 100) / 100) + " s of simulated time (the outputs hold the run so far)");
  if (args.has("trace")) {  // none when the run failed before its first tick
    std::error_code ec;
    const std::string tmp = traceTemporary(args.get("trace"));
    if (std::filesystem::exists(tmp, ec) && std::rename(tmp.c_str(), args.get("trace").c_str()) != 0)
      r.errors.push_back(args.get("trace") + ": cannot write the trace");
  }
  if (args.has("golden")) {
    auto golden = loadGoldenFile(args.get("golden"));
    if (!golden) {
      r.errors.push_back(golden.error().message);
    } else {
      const auto diff = compareGolden(golden.value(), r.contacts, r.safety_stops);
      if (!diff.empty()) {
        std::string msg = args.get("golden") + ": the contacts differ from the golden run (- golden only, + now only, ~ out of tolerance):";
        for (const auto& d : diff) msg += "\n  " + d;
        r.errors.push_back(msg);
      }
    }
  }
  int code = sig ? 128 + sig : r.ok() ? kExitOk : kExitFailure;
  if (args.has("write-golden"))
    if (Status s = writeText(args.get("write-golden"), formatGolden(r.contacts, r.safety_stops, r.source), "the golden file"); !s.ok())
      code = std::max(code, reportError(s.error().message));
  if (args.has("report"))
    if (Status s = writeText(args.get("report"), reportJson(r, sig != 0).dump(2) + "\n", "the report"); !s.ok()) code = std::max(code, reportError(s.error().message));
  if (args.has("contacts")) {
    std::string csv = "t,event,a,b,x,y,z,nx,ny,nz,depth_m,force_n,impulse_ns\n";
    for (const ContactEvent& e : r.contact_events) {
      const Contact& c = e.contact;
      csv += shortestNumber(e.t) + (e.begin ? ",begin," : ",end,") + c.a + "," + c.b;
      for (double v : {c.point.x(), c.point.y(), c.point.z(), c.normal.x(), c.normal.y(), c.normal.z(), c.depth, c.force, c.impulse})
        csv += "," + shortestNumber(v);
      csv += "\n";
    }
    if (Status s = writeText(args.get("contacts"), csv, "the contact events"); !s.ok()) code = std::max(code, reportError(s.error().message));
  }
  if (args.has("keys-out"))
    if (Status s = writeText(args.get("keys-out"), formatKeys(r.keys), "the key log"); !s.ok()) code = std::max(code, reportError(s.error().message));
  if (progressShown(args)) std::printf("\n");
  if (!args.has("quiet")) printSummary(cmd, r);
  for (const auto& e : r.errors) reportError(e);
  return code;
}

// Before the simulation: the outputs checked and cleared, the trace sent to its temporary, and
// SIGINT/SIGTERM ending the run at the next tick.
Status startRun(const ParsedArgs& args, const char* input, RunOptions& options) {
  std::error_code ec;
  if (args.has("scene") && !std::filesystem::is_regular_file(args.get("scene"), ec))
    return Error{"--scene " + args.get("scene") + ": no such scene file"};
  if (Status s = prepareOutputs(args, kOutputs, {{args.positional[0], input}, {args.get("golden"), "--golden"},
                                                 {args.get("scene"), "--scene"}});
      !s.ok())
    return s;
  if (args.has("trace")) options.trace_path = traceTemporary(args.get("trace"));
  noteInterrupts();
  options.after_tick = [](const Session&) { return interruptSignal() == 0; };
  return {};
}

}  // namespace

Result<RunOptions> runOptions(const ParsedArgs& args) {
  RunOptions o;
  o.log = [](const std::string& line) { std::cout << line << "\n"; };  // the scenario's log() lines
  o.scene = args.get("scene");
  o.trace_path = args.get("trace");
  o.allow_io = args.has("allow-io");
  if (args.has("seed")) {
    const std::string text = args.get("seed");
    std::uint64_t v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || r.ptr != text.data() + text.size() || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
      return Error{"--seed: expected a non-negative integer (got '" + text + "')"};
    constexpr std::uint64_t kMaxSeed = std::numeric_limits<int>::max();
    if (r.ec == std::errc::result_out_of_range || v > kMaxSeed)
      return Error{"--seed: " + text + " is too large (at most " + std::to_string(kMaxSeed) + ")"};
    o.seed = v;
  }
  const bool tty = isatty(fileno(stdout)) != 0;
  if (!args.has("quiet") && !args.has("no-progress") && (args.has("progress") || tty))
    o.progress = [tty](const Session& s) {
      const StepCounts n = countSteps(s.events());
      const MealStats& m = s.meal();
      std::string bar;
      if (s.food()) {  // a bar of the food left on the plate
        const int left = m.food.initial ? (20 * (m.food.initial - m.food.delivered) + m.food.initial / 2) / m.food.initial : 0;
        bar = " [" + std::string(static_cast<size_t>(left), '#') + std::string(static_cast<size_t>(20 - left), '.') + "] " +
              std::to_string(m.mouth_bites.size()) + " bites, " + std::to_string(m.food.delivered) + " eaten";
      }
      std::printf("%s  %8.1f s simulated, %d steps, %d cycles, state %-12s%s%s", tty ? "\r" : "", s.time(), n.steps, n.cycles,
                  s.state().c_str(), bar.c_str(), tty ? "" : "\n");
      std::fflush(stdout);
    };
  for (const auto& s : args.all("set")) {
    auto setting = parseSceneSetting(s);
    if (!setting) return Error{"--set " + s + ": " + setting.error().message};
    o.settings.push_back(setting.value());
  }
  return o;
}

int cmdRun(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kRunSpec, argc, argv, first, args, code)) return code;
  auto options = runOptions(args);
  if (!options) return reportError(options.error().message);
  if (Status s = startRun(args, "the scenario", options.value()); !s.ok()) return reportError(s.error().message);
  return finish("run", runScenario(args.positional[0], options.value()), args);
}

int cmdReplay(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kReplaySpec, argc, argv, first, args, code)) return code;
  auto options = runOptions(args);
  if (!options) return reportError(options.error().message);
  auto log = loadKeysFile(args.positional[0]);
  if (!log) return reportError(log.error().message);
  if (Status s = startRun(args, "the key log", options.value()); !s.ok()) return reportError(s.error().message);
  return finish("replay", replayKeys(log.value(), args.positional[0], options.value()), args);
}

}  // namespace feedsim::cli
