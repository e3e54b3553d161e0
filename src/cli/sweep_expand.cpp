// expandSweep (cli/sweep_spec.hpp): the grid's product times the random samples.
#include <algorithm>
#include <cmath>
#include <random>

#include "cli/sweep_spec.hpp"
#include "feedsim/sha256.hpp"

namespace feedsim::cli {
namespace {

// A uniform double in [0, 1) from the 53 high bits (the same on every standard library).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double rounded(double x) { return std::round(x * 1e6) / 1e6; }

std::vector<std::vector<SceneSetting>> gridPoints(const SweepSpec& spec) {
  std::vector<std::vector<SceneSetting>> points{{}};
  for (const auto& [field, values] : spec.grid) {
    std::vector<std::vector<SceneSetting>> next;
    for (const auto& p : points)
      for (const SceneSetting::Value& v : values) {
        next.push_back(p);
        next.back().push_back({field, v});
      }
    points = std::move(next);
  }
  return points;
}

// One random draw of every random field, in field order, from `rng`.
std::vector<SceneSetting> draw(const SweepSpec& spec, std::mt19937_64& rng) {
  std::vector<SceneSetting> p;
  for (const RandomField& f : spec.random) {
    if (!f.values.empty()) {
      const size_t i = std::min(f.values.size() - 1, static_cast<size_t>(unit(rng) * static_cast<double>(f.values.size())));
      p.push_back({f.field, f.values[i]});
      continue;
    }
    std::vector<double> v;
    for (size_t i = 0; i < f.lo.size(); ++i) v.push_back(rounded(f.lo[i] + unit(rng) * (f.hi[i] - f.lo[i])));
    p.push_back(f.scalar ? SceneSetting{f.field, v.front()} : SceneSetting{f.field, v});
  }
  return p;
}

}  // namespace

std::vector<SweepConfig> expandSweep(const SweepSpec& spec) {
  std::vector<SweepConfig> out;
  std::mt19937_64 rng(spec.random_seed);
  for (const auto& g : gridPoints(spec))
    for (int k = 0; k < std::max(1, spec.random_n); ++k) {
      SweepConfig c;
      c.fields = g;
      if (spec.random_n > 0) {
        const auto r = draw(spec, rng);
        c.fields.insert(c.fields.end(), r.begin(), r.end());
      }
      std::string text;
      for (const SceneSetting& s : runSettings(spec, c)) text += formatSceneSetting(s) + "\n";
      c.id = sha256Hex(text).substr(0, 12);
      out.push_back(std::move(c));
    }
  return out;
}

std::vector<SweepConfig> sampleSweep(const std::vector<SweepConfig>& configs, size_t n, std::uint64_t seed) {
  if (n >= configs.size()) return configs;
  std::vector<size_t> index(configs.size());
  for (size_t i = 0; i < index.size(); ++i) index[i] = i;
  std::mt19937_64 rng(seed);
  for (size_t i = 0; i < n; ++i) {  // a partial Fisher-Yates shuffle
    const size_t j = i + std::min(index.size() - i - 1, static_cast<size_t>(unit(rng) * static_cast<double>(index.size() - i)));
    std::swap(index[i], index[j]);
  }
  index.resize(n);
  std::sort(index.begin(), index.end());
  std::vector<SweepConfig> out;
  for (size_t i : index) out.push_back(configs[i]);
  return out;
}

}  // namespace feedsim::cli
