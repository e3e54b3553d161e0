#include "cli/stats.hpp"

#include <cmath>

namespace feedsim::cli {
namespace {

// t(0.975, dof) for dof = 1..30 (the usual table), then the normal quantile's limit.
double t975(int dof) {
  static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return NAN;
  return dof <= 30 ? t[dof - 1] : 1.960 + 2.4 / dof;  // within 0.1 % of the exact quantile past 30
}

}  // namespace

Interval meanInterval(const std::vector<double>& v) {
  Interval r;
  if (v.empty()) return {NAN, NAN, NAN};
  double sum = 0.0;
  for (double x : v) sum += x;
  r.mean = sum / static_cast<double>(v.size());
  r.lo = r.hi = r.mean;
  if (v.size() < 2) return r;
  double ss = 0.0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  const double n = static_cast<double>(v.size());
  const double half = t975(static_cast<int>(v.size()) - 1) * std::sqrt(ss / (n - 1.0) / n);
  r.lo = r.mean - half;
  r.hi = r.mean + half;
  return r;
}

Json intervalJson(const std::vector<double>& values) { return intervalJson(meanInterval(values)); }

Json intervalJson(const Interval& i) {
  auto n = [](double x) { return std::isfinite(x) ? Json(x) : Json(); };
  return Json::object().set("mean", n(i.mean)).set("lo", n(i.lo)).set("hi", n(i.hi));
}

}  // namespace feedsim::cli
