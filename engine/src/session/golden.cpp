// Golden contact summaries (golden.hpp): the text format and the tolerant comparison.
#include "feedsim/golden.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "feedsim/number_text.hpp"

namespace feedsim {
namespace {

struct Tolerance {
  const char* name;
  double absolute, relative;
};
constexpr Tolerance kCount{"count", 1.0, 0.25}, kDuration{"duration_s", 0.05, 0.25}, kForce{"max_force_n", 2.0, 0.30},
    kImpulse{"max_impulse_ns", 0.005, 0.30}, kPenetration{"max_penetration_m", 0.0005, 0.30};

bool within(double golden, double now, const Tolerance& t) {
  return std::abs(now - golden) <= std::max(t.absolute, t.relative * std::abs(golden));
}

std::string pairName(const std::string& a, const std::string& b) { return a + " / " + b; }

}  // namespace

std::string formatGolden(const std::vector<ContactPairSummary>& contacts, const std::vector<SafetyStop>& stops,
                         const std::string& source) {
  std::string out = "# feedsim contact golden of " + source + "\n";
  out += "# regenerate: make goldens (docs/report.md); tolerances: engine/include/feedsim/golden.hpp\n";
  for (const ContactPairSummary& c : contacts)
    out += "pair " + c.a + " " + c.b + " count " + std::to_string(c.count) + " duration_s " + shortestNumber(c.duration_s) +
           " max_force_n " + shortestNumber(c.max_force_n) + " max_impulse_ns " + shortestNumber(c.max_impulse_ns) +
           " max_penetration_m " + shortestNumber(c.max_penetration_m) + "\n";
  for (const SafetyStop& s : stops) out += "safety_stop " + s.a + " " + s.b + " " + s.rule + "\n";
  return out;
}

Result<Golden> parseGolden(const std::string& text, const std::string& source) {
  Golden g;
  std::istringstream in(text);
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    const std::string s = raw.substr(0, raw.find('#'));
    std::istringstream words(s);
    std::string kind;
    if (!(words >> kind)) continue;
    if (kind == "pair") {
      ContactPairSummary c;
      std::string k1, k2, k3, k4, k5;
      if (!(words >> c.a >> c.b >> k1 >> c.count >> k2 >> c.duration_s >> k3 >> c.max_force_n >> k4 >> c.max_impulse_ns >> k5 >>
            c.max_penetration_m) ||
          k1 != "count" || k2 != "duration_s" || k3 != "max_force_n" || k4 != "max_impulse_ns" || k5 != "max_penetration_m")
        return fail(source, line, "expected 'pair A B count N duration_s D max_force_n F max_impulse_ns I max_penetration_m P'");
      std::string extra;
      if (words >> extra) return fail(source, line, "unexpected '" + extra + "' after the pair");
      g.contacts.push_back(c);
    } else if (kind == "safety_stop") {
      SafetyStop st;
      if (!(words >> st.a >> st.b)) return fail(source, line, "expected 'safety_stop A B RULE'");
      std::getline(words, st.rule);
      st.rule.erase(0, st.rule.find_first_not_of(' '));
      if (st.rule.empty()) return fail(source, line, "expected 'safety_stop A B RULE'");
      g.safety_stops.push_back(st);
    } else {
      return fail(source, line, "unknown record '" + kind + "' (expected pair or safety_stop)");
    }
  }
  return g;
}

Result<Golden> loadGoldenFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path, "cannot read golden file (write it with --write-golden)");
  std::ostringstream text;
  text << in.rdbuf();
  return parseGolden(text.str(), path);
}

std::vector<std::string> compareGolden(const Golden& golden, const std::vector<ContactPairSummary>& contacts,
                                       const std::vector<SafetyStop>& stops) {
  std::vector<std::string> diff;
  std::map<std::pair<std::string, std::string>, const ContactPairSummary*> now;
  for (const ContactPairSummary& c : contacts) now[{c.a, c.b}] = &c;
  std::map<std::pair<std::string, std::string>, bool> seen;
  for (const ContactPairSummary& g : golden.contacts) {
    const auto it = now.find({g.a, g.b});
    seen[{g.a, g.b}] = true;
    if (it == now.end()) {
      diff.push_back("- " + pairName(g.a, g.b) + ": touched in the golden run, not now");
      continue;
    }
    const ContactPairSummary& c = *it->second;
    const std::pair<const Tolerance*, std::pair<double, double>> values[] = {
        {&kCount, {static_cast<double>(g.count), static_cast<double>(c.count)}},
        {&kDuration, {g.duration_s, c.duration_s}},
        {&kForce, {g.max_force_n, c.max_force_n}},
        {&kImpulse, {g.max_impulse_ns, c.max_impulse_ns}},
        {&kPenetration, {g.max_penetration_m, c.max_penetration_m}}};
    for (const auto& [tol, v] : values)
      if (!within(v.first, v.second, *tol))
        diff.push_back("~ " + pairName(g.a, g.b) + ": " + tol->name + " " + shortestNumber(v.second) + " (golden " +
                       shortestNumber(v.first) + ", tolerance max(" + shortestNumber(tol->absolute) + ", " +
                       shortestNumber(tol->relative * 100.0) + " %))");
  }
  for (const ContactPairSummary& c : contacts)
    if (!seen.count({c.a, c.b}))
      diff.push_back("+ " + pairName(c.a, c.b) + ": touches now (" + std::to_string(c.count) + "x, max " +
                     shortestNumber(c.max_force_n) + " N), not in the golden run");
  auto stopKey = [](const SafetyStop& s) { return s.a + " / " + s.b + ": " + s.rule; };
  std::map<std::string, int> stop_count;
  for (const SafetyStop& s : golden.safety_stops) ++stop_count[stopKey(s)];
  for (const SafetyStop& s : stops) --stop_count[stopKey(s)];
  for (const auto& [key, n] : stop_count) {
    if (n > 0) diff.push_back("- safety stop " + key + " (" + std::to_string(n) + " fewer now)");
    if (n < 0) diff.push_back("+ safety stop " + key + " (" + std::to_string(-n) + " more now)");
  }
  return diff;
}

}  // namespace feedsim
