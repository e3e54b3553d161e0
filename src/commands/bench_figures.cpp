#include "commands/bench_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kit/contacts.hpp"
#include "kit/load.hpp"
#include "kit/meal.hpp"
#include "kit/scaling.hpp"

namespace feedsim::cli::bench_figures {
namespace {

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(); }

// Judges figure `key` against its target: sets out's "targets" entry ("met", "short", or "no
// verdict" when the run is not the target's, a figure from a shortened run) and returns the
// table's mark ("ok", "SHORT", or `why_not`).
std::string judge(Json& out, const char* key, bool ok, bool target_run = true, const char* why_not = "") {
  out.at("targets").set(key, Json(target_run ? (ok ? "met" : "short") : "no verdict"));
  return target_run ? (ok ? "ok" : "SHORT") : why_not;
}
std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The load figure: median of `repeats` loads of the default scene.
}  // namespace

void row(const char* what, const std::string& value, const char* target, const char* mark) {
  std::printf("  %-38s %-26s %-10s %s\n", what, value.c_str(), target, mark);
}

Result<Json> load(int repeats, Json& out) {
  std::vector<bench::LoadTime> t;
  for (int i = 0; i < repeats; ++i) {
    auto l = bench::timeLoad();
    if (!l) return l.error();
    t.push_back(l.value());
  }
  // The first load is what a user waits for (a fresh process); the later ones find the
  // libraries initialised and the allocator's memory already faulted in.
  const bench::LoadTime first = t.front();
  std::vector<bench::LoadTime> later(t.begin() + 1, t.end());
  std::sort(later.begin(), later.end(), [](const bench::LoadTime& a, const bench::LoadTime& b) { return a.total() < b.total(); });
  const double warm = later.empty() ? std::nan("") : later[later.size() / 2].total();
  out.set("load_ms", first.total()).set("load_warm_ms", number(warm));
  row("load, first in the process", fmt("%.1f ms", first.total()), "<= 200 ms",
      judge(out, "load_ms", first.total() <= 200).c_str());
  row("  scene file / model+meshes / world", fmt("%.1f", first.scene_ms) + " / " + fmt("%.1f", first.compile_ms) + " / " +
                                                 fmt("%.1f ms", first.world_ms));
  if (!later.empty()) row("load, later (median)", fmt("%.1f ms", warm));
  return Json::object()
      .set("repeats", repeats)
      .set("first_ms", first.total())
      .set("later_median_ms", number(warm))
      .set("scene_file_ms", first.scene_ms)
      .set("model_meshes_ms", first.compile_ms)
      .set("world_ms", first.world_ms);
}

namespace {

Json phasesJson(const bench::TimedRun& run, const bench::FloorRun& floor) {
  Json a = Json::array();
  for (const bench::PhaseTime& p : run.phases.phases()) {
    const bench::PhaseTime f = floor.phases.get(p.name);
    a.push(Json::object()
               .set("name", p.name)
               .set("steps", static_cast<double>(p.steps))
               .set("meal_us", p.usPerStep())
               .set("floor_us", f.usPerStep())
               .set("meal_cpu_us", p.cpuUsPerStep())
               .set("floor_cpu_us", f.cpuUsPerStep()));
  }
  return a;
}

void printPhases(const bench::TimedRun& run, const bench::FloorRun& floor) {
  std::printf("    %-12s %9s %23s %23s %7s\n", "state", "steps", "meal us/step wall cpu", "floor us/step wall cpu", "cpu x");
  for (const bench::PhaseTime& p : run.phases.phases()) {
    const bench::PhaseTime f = floor.phases.get(p.name);
    std::printf("    %-12s %9lld %11.1f %11.1f %11.1f %11.1f %7.2f\n", p.name.c_str(), p.steps, p.usPerStep(), p.cpuUsPerStep(),
                f.usPerStep(), f.cpuUsPerStep(), f.cpuUsPerStep() > 0 ? p.cpuUsPerStep() / f.cpuUsPerStep() : 0.0);
  }
}

}  // namespace

Result<Json> meal(const Options& o, Json& out) {
  auto meal = bench::measureMeal("", o.meal_time);
  if (!meal) return meal.error();
  const bench::MealFigure& m = meal.value();
  const RunResult& r = m.run->result;
  out.set("meal_rtf", m.rtf()).set("floor_rtf", m.floorRtf()).set("overhead_ratio", m.overhead());
  out.set("meal_rtf_cpu", m.rtfCpu()).set("floor_rtf_cpu", m.floorRtfCpu()).set("overhead_ratio_cpu", m.overheadCpu());
  // The targets are about the whole meal: one cut short by --meal-time (--quick) gets no verdict.
  const bool whole = m.ended_by != "time";
  const char* partial = "(partial meal)";
  row("meal real-time factor (wall, cpu)", fmt("%.2f", m.rtf()) + fmt(", %.2f", m.rtfCpu()), ">= 20",
      judge(out, "meal_rtf", m.rtf() >= 20, whole, partial).c_str());
  row("floor real-time factor (wall, cpu)", fmt("%.2f", m.floorRtf()) + fmt(", %.2f", m.floorRtfCpu()));
  row("overhead meal/floor step (wall, cpu)", fmt("%.3f", m.overhead()) + fmt(", %.3f", m.overheadCpu()), "<= 1.10",
      judge(out, "overhead_ratio", m.overhead() <= 1.10, whole, partial).c_str());
  const FoodCounts& f = r.meal.food;
  row("  meal", fmt("%.1f s simulated", m.run->simTime()) + fmt(" in %.1f s", m.run->tick_wall_s));
  row("  ended by", m.ended_by + fmt(", %.1f %% left on the plate", 100 * m.left_share));
  row("  floor identical to the meal", m.floor.identical ? "yes (bit for bit)" : "NO");
  printPhases(*m.run, m.floor);
  return Json::object()
      .set("scenario", r.source)
      .set("sim_s", m.run->simTime())
      .set("wall_s", m.run->tick_wall_s)
      .set("cpu_s", m.run->tick_cpu_s)
      .set("setup_s", r.setup_time)
      .set("steps", static_cast<double>(m.run->log.steps()))
      .set("ended_by", m.ended_by)
      .set("left_share", m.left_share)
      .set("food", Json::object().set("initial", f.initial).set("on_plate", f.on_plate).set("delivered", f.delivered).set("spilled", f.spilled))
      .set("bites", static_cast<int>(r.meal.bites.size()))
      .set("floor_wall_s", m.floor.wall_s)
      .set("floor_cpu_s", m.floor.cpu_s)
      .set("floor_identical", m.floor.identical)
      .set("phases", phasesJson(*m.run, m.floor));
}

Result<Json> scaling(const Options& o, Json& out, std::unique_ptr<bench::TimedRun>& contact_run) {
  const double stop = o.quick ? 4.0 : 0.0;
  std::vector<bench::BitePoint> points;
  std::printf("    %-9s %23s %23s %23s %5s\n", "particles", "settled us wall cpu", "scoop us wall cpu", "floor scoop us wall cpu", "same");
  for (int n : o.counts) {
    auto p = bench::measureBite(n, stop);
    if (!p) return p.error();
    const bench::BitePoint& b = p.value();
    std::printf("    %-9d %11.1f %11.1f %11.1f %11.1f %11.1f %11.1f %5s\n", n, b.settled.usPerStep(), b.settled.cpuUsPerStep(),
                b.scoop.usPerStep(), b.scoop.cpuUsPerStep(), b.floor_scoop.usPerStep(), b.floor_scoop.cpuUsPerStep(),
                b.identical ? "yes" : "NO");
    points.push_back(std::move(p.value()));
  }
  // Fit over 300..3000 when two counts lie there, else over every count > 0.
  std::vector<const bench::BitePoint*> fit;
  for (const auto& p : points)
    if (p.particles >= 300 && p.particles <= 3000) fit.push_back(&p);
  if (fit.size() < 2) {
    fit.clear();
    for (const auto& p : points)
      if (p.particles > 0) fit.push_back(&p);
  }
  using Cost = bench::PhaseTime bench::BitePoint::*;
  auto exponent = [&](Cost cost, bool cpu) {
    std::vector<std::pair<double, double>> xy;
    for (const bench::BitePoint* p : fit) xy.emplace_back(p->particles, cpu ? (p->*cost).cpuUsPerStep() : (p->*cost).usPerStep());
    return bench::powerLawExponent(xy);
  };
  auto costs = [&](Cost cost, bool cpu) {
    Json j = Json::object();
    for (const auto& p : points) j.set(std::to_string(p.particles), cpu ? (p.*cost).cpuUsPerStep() : (p.*cost).usPerStep());
    return j;
  };
  const Cost kinds[] = {&bench::BitePoint::settled, &bench::BitePoint::scoop, &bench::BitePoint::floor_settled,
                        &bench::BitePoint::floor_scoop};
  const char* names[] = {"settled", "scoop", "floor_settled", "floor_scoop"};
  Json exponents = Json::object(), wall = Json::object(), cpu = Json::object();
  for (int k = 0; k < 4; ++k) {
    exponents.set(names[k], number(exponent(kinds[k], false))).set(std::string(names[k]) + "_cpu", number(exponent(kinds[k], true)));
    wall.set(names[k], costs(kinds[k], false));
    cpu.set(names[k], costs(kinds[k], true));
  }
  const double e_settled = exponent(&bench::BitePoint::settled, false), e_scoop = exponent(&bench::BitePoint::scoop, false);
  const bool scoop_worse = !(e_settled > e_scoop);
  const double worst = scoop_worse ? e_scoop : e_settled;
  Json fit_counts = Json::array(), bites = Json::array();
  for (const bench::BitePoint* p : fit) fit_counts.push(p->particles);
  for (const auto& p : points)
    bites.push(Json::object().set("particles", p.particles).set("floor_identical", p.identical).set("phases", phasesJson(*p.run, p.floor)));
  out.set("scaling_exponent", number(worst)).set("step_us", costs(&bench::BitePoint::scoop, false));
  out.set("step_cpu_us", costs(&bench::BitePoint::scoop, true));
  // The target is about 300..3000 particles: a fit that does not run from 300 to 3000 gets no verdict.
  bool has300 = false, has3000 = false;
  for (const bench::BitePoint* p : fit) {
    has300 = has300 || p->particles == 300;
    has3000 = has3000 || p->particles == 3000;
  }
  const bool spans = has300 && has3000;
  row("scaling exponent", fmt("%.2f", worst) + (scoop_worse ? " (scoop)" : " (settled)"), "<= 1.1",
      judge(out, "scaling_exponent", worst <= 1.1, spans, "(counts miss 300..3000)").c_str());
  row("  settled, scoop; floor settled, scoop", fmt("%.2f", e_settled) + fmt(", %.2f", e_scoop) + "; " +
                                                    fmt("%.2f", exponent(&bench::BitePoint::floor_settled, false)) +
                                                    fmt(", %.2f", exponent(&bench::BitePoint::floor_scoop, false)));
  for (auto& p : points)
    if (p.particles <= kMealParticles && (!contact_run || p.particles >= contact_run->result.meal.food.initial)) contact_run = std::move(p.run);
  return Json::object()
      .set("step_us_is", "the session's (meal's) wall-clock us per physics step while scooping (state scoop)")
      .set("scaling_exponent_of", scoop_worse ? "scoop" : "settled")
      .set("fit_counts", fit_counts)
      .set("exponents", exponents)
      .set("us_per_step", wall)
      .set("cpu_us_per_step", cpu)
      .set("bites", bites);
}

Result<Json> contacts(const Options& o, Json& out, std::unique_ptr<bench::TimedRun>& run) {
  if (!run) {
    auto p = bench::measureBite(o.quick ? 300 : kMealParticles, o.quick ? 4.0 : 0.0);
    if (!p) return p.error();
    run = std::move(p->run);
  }
  auto c = bench::measureContacts(*run, o.quick ? 1 : 3);
  if (!c) return c.error();
  out.set("contacts_idle_us", c->us("idle")).set("contacts_scoop_us", c->us("scoop"));
  out.set("contacts_idle_cpu_us", c->cpuUs("idle")).set("contacts_scoop_cpu_us", c->cpuUs("scoop"));
  const int n = run->result.meal.food.initial;
  row("contact reporting idle (wall, cpu)", fmt("%.2f", c->us("idle")) + fmt(", %.2f us/step", c->cpuUs("idle")), "",
      fmt("(%.0f particles)", n).c_str());
  row("contact reporting scoop (wall, cpu)", fmt("%.2f", c->us("scoop")) + fmt(", %.2f us/step", c->cpuUs("scoop")));
  Json phases = Json::object();
  for (const char* name : {"idle", "scoop"}) {
    const bench::PhaseTime on = c->on.phases.get(name), off = c->off.phases.get(name);
    phases.set(name, Json::object()
                         .set("steps", static_cast<double>(on.steps))
                         .set("on_us", on.usPerStep())
                         .set("off_us", off.usPerStep())
                         .set("on_cpu_us", on.cpuUsPerStep())
                         .set("off_cpu_us", off.cpuUsPerStep()));
  }
  return Json::object().set("particles", n).set("repeats", o.quick ? 1 : 3).set("phases", phases);
}

}  // namespace feedsim::cli::bench_figures
