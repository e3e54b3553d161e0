// feedsim bench: the performance figures of docs/performance.md in one process — the default
// meal's real-time factor, its floor (the same physics replayed bare) and our overhead over it,
// the per-step cost against the particle count, the load time and the cost of contact
// reporting — printed as a table and written as JSON (--json).
#include <cstdio>
#include <fstream>
#include <thread>
#include <tuple>

#include "cli/common.hpp"
#include "cli/json.hpp"
#include "commands/commands.hpp"
#include "commands/bench_figures.hpp"
#include "feedsim/atomic_file.hpp"
#include "feedsim/controller.hpp"
#include "feedsim/scene_model.hpp"

namespace feedsim::cli {
namespace {

using bench_figures::Options;
namespace fig = bench_figures;

const char* const kFigures[] = {"load", "meal", "scaling", "contacts", "fidelity", "invariance", "soak"};

const CommandSpec kSpec{
    "bench", "[options]",
    "Measures, in one process: the default meal's real-time factor (until the scenario ends or at most\n"
    "10 % of the food is on the plate) and its floor (the meal's world changes replayed into a bare\n"
    "world: PhysicsWorld::step only) with our overhead over it; the cost per physics step with\n"
    "0 to 3000 particles, settled and while scooping, and its exponent; the load time of the default\n"
    "scene; the cost of contact reporting idle and during a scoop. Prints a table; --json writes every\n"
    "figure (docs/performance.md); the fidelity figure runs the default meal at 8 seeds (one process\n"
    "each) and judges its outcomes as means with 95 % intervals; the invariance figure runs every collision\n"
    "regression at the physics step and at half of it. The full run takes about an hour. --only soak (never\n"
    "part of a run without --only) runs hours of simulated feeding in this process and judges its memory,\n"
    "its trace's numbers and the joint limits (docs/reliability.md).",
    {{"json", "FILE", "write the figures as JSON"},
     {"quick", "", "a short measurement: 3 s of the meal, particle counts 0, 100 and 300 (4 s of a bite each), one repeat (a smoke test)"},
     {"only", "NAME", "measure only this figure: load, meal, scaling, contacts, fidelity, invariance or soak", true},
     {"counts", "N,N,...", "particle counts of the scaling sweep (default 0,100,300,1000,1857,3000)"},
     {"meal-time", "S", "end the meal after S simulated seconds (default: no limit)"},
     {"seeds", "N", "fidelity: the default meal at seeds 1..N (default 8)"},
     {"jobs", "J", "fidelity: runs at once, one process each (default: the cores)"},
     {"baseline", "FILE.json", "fidelity: an earlier bench JSON; prints and writes the paired differences per seed"},
     {"set", "FIELD=VALUE", "fidelity, invariance: set a scene field in every run (as feedsim run --set)", true},
     {"scenarios", "NAME,...", "invariance: only these collision scenarios (tests/collisions/NAME.lua)"},
     {"soak-minutes", "M", "soak: simulated minutes of feeding (default 120; the verdict needs the 120)"}},
    0, 0};

Result<Options> options(const ParsedArgs& args) {
  Options o;
  o.quick = args.has("quick");
  if (o.quick) {
    o.counts = {0, 100, 300};
    o.meal_time = 3.0;
  }
  for (const std::string& f : args.all("only")) {
    bool known = false;
    for (const char* k : kFigures) known = known || f == k;
    if (!known) return Error{"--only: unknown figure '" + f + "' (load, meal, scaling, contacts, fidelity, invariance, soak)"};
    o.only.insert(f);
  }
  if (args.has("counts")) {
    auto list = parseNumberList("counts", args.get("counts"));
    if (!list) return list.error();
    o.counts.clear();
    for (double v : list.value()) {
      if (!(v >= 0 && v <= 100000 && v == std::floor(v))) return Error{"--counts: expected whole numbers 0..100000"};
      o.counts.push_back(static_cast<int>(v));
    }
  }
  o.jobs = std::max(1u, std::thread::hardware_concurrency());
  if (o.quick) o.seeds = 2;
  for (auto [name, field, hi] : {std::tuple{"seeds", &o.seeds, 1000}, std::tuple{"jobs", &o.jobs, 64}}) {
    if (!args.has(name)) continue;
    auto v = parseWholeNumber(name, args.get(name), 1, hi);
    if (!v) return v.error();
    *field = v.value();
  }
  if (args.has("baseline")) o.baseline = args.get("baseline");
  if (args.has("scenarios"))
    for (size_t at = 0; at <= args.get("scenarios").size();) {
      const std::string list = args.get("scenarios");
      const size_t comma = std::min(list.find(',', at), list.size());
      if (comma > at) o.scenarios.push_back(list.substr(at, comma - at));
      at = comma + 1;
    }
  for (const std::string& s : args.all("set")) {
    auto setting = parseSceneSetting(s);  // checked here, applied by each run
    if (!setting) return Error{"--set " + s + ": " + setting.error().message};
    o.settings.push_back(s);
  }
  if (args.has("soak-minutes")) {
    auto m = parseNumberList("soak-minutes", args.get("soak-minutes"));
    if (!m) return m.error();
    if (m->size() != 1 || !(m->front() > 0 && m->front() <= 1440)) return Error{"--soak-minutes: expected one number of minutes in (0, 1440]"};
    o.soak_minutes = m->front();
  }
  if (args.has("meal-time")) {
    auto t = parseNumberList("meal-time", args.get("meal-time"));
    if (!t) return t.error();
    if (t->size() != 1 || !(t->front() > 0)) return Error{"--meal-time: expected one number of seconds > 0"};
    o.meal_time = t->front();
  }
  return o;
}

// The 1-minute load average (other processes on the machine while measuring), or -1.
double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double a = -1;
  in >> a;
  return in ? a : -1;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

int cmdBench(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  auto opt = options(args);
  if (!opt) return reportError(opt.error().message);
  const Options& o = opt.value();
  if (o.only.count("soak"))  // the soak measures memory kept, not glibc's caches (docs/reliability.md §4)
    if (Status s = fig::restartWithSoakAllocator(argc, argv); !s.ok()) return reportError(s.error().message);
  std::string command = "feedsim bench";
  for (int i = first; i < argc; ++i) command += std::string(" ") + argv[i];
  std::vector<SceneSetting> settings;
  for (const std::string& s : o.settings) settings.push_back(parseSceneSetting(s).value());
  auto scene = loadSceneFile(defaultScenePath(), settings);
  if (!scene) return reportError(scene.error().message);
  const ControllerDef control = controllerDef(scene.value());
  if (args.has("json"))  // found unwritable now, not after the figures
    if (Status s = checkWritable(args.get("json"), "the figures"); !s.ok()) return reportError(s.error().message);
  const unsigned cores = std::thread::hardware_concurrency();
  Json out = Json::object();
  out.set("command", command).set("quick", o.quick);
  out.set("machine", Json::object().set("cores", static_cast<int>(cores)).set("cpu", cpuModel()).set("load_average_at_start", loadAverage()));
  out.set("physics_step_s", control.physics_dt).set("control_step_s", control.control_dt);
  for (const char* k : {"meal_rtf", "floor_rtf", "overhead_ratio", "scaling_exponent", "step_us", "load_ms", "contacts_idle_us",
                        "contacts_scoop_us", "meal_rtf_cpu", "floor_rtf_cpu", "overhead_ratio_cpu", "step_cpu_us",
                        "contacts_idle_cpu_us", "contacts_scoop_cpu_us", "load_warm_ms"})
    out.set(k, Json());
  out.set("targets", Json::object());  // figure -> "met", "short" or "no verdict" (a shortened run), set by each figure
  std::printf("feedsim bench%s: %u cores (%s, load average %.2f); physics step %g ms, control tick %g ms\n",
              o.quick ? " --quick" : "", cores, cpuModel().c_str(), loadAverage(), 1000 * control.physics_dt, 1000 * control.control_dt);
  fig::row("figure", "value", "target");
  std::unique_ptr<bench::TimedRun> contact_run;
  auto section = [&](const char* name, Result<Json> r) {
    if (!r) return reportError(std::string(name) + ": " + r.error().message);
    out.set(name, r.value());
    return kExitOk;
  };
  if (o.wants("load") && (code = section("load", fig::load(o.quick ? 1 : 5, out)))) return code;
  if (o.wants("meal") && (code = section("meal", fig::meal(o, out)))) return code;
  if (o.wants("scaling") && (code = section("scaling", fig::scaling(o, out, contact_run)))) return code;
  if (o.wants("contacts") && (code = section("contacts", fig::contacts(o, out, contact_run)))) return code;
  if (o.wants("fidelity") && (code = section("fidelity", fig::fidelity(o, out)))) return code;
  if (o.wants("invariance") && !o.quick && (code = section("invariance", fig::invariance(o, control.physics_dt, out)))) return code;
  if (o.only.count("soak") && (code = section("soak", fig::soak(o, out)))) return code;
  out.set("load_average_at_end", loadAverage());
  if (args.has("json")) {
    if (Status s = writeFileAtomically(args.get("json"), out.dump(2) + "\n", "the figures"); !s.ok()) return reportError(s.error().message);
  }
  return kExitOk;
}

}  // namespace feedsim::cli
