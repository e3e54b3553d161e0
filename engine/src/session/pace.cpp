// The windowed bite counts of a meal's pace (feedsim/pace.hpp).
#include "feedsim/pace.hpp"

#include <cstddef>

namespace feedsim {

WindowMax maxInWindow(const std::vector<double>& times, double window_s) {
  WindowMax best;
  std::size_t end = 0;  // first time at or past times[i] + window_s
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (end < i) end = i;
    while (end < times.size() && times[end] < times[i] + window_s) ++end;
    const int n = static_cast<int>(end - i);
    if (n > best.count) best = {n, times[i]};
  }
  return best;
}

std::vector<double> cutOut(const std::vector<double>& times, const std::vector<TimeSpan>& cut) {
  std::vector<double> out;
  out.reserve(times.size());
  std::size_t k = 0;    // spans that end before the current time
  double removed = 0.0; // their total length
  for (double t : times) {
    while (k < cut.size() && cut[k].end <= t) {
      removed += cut[k].end - cut[k].start;
      ++k;
    }
    const bool inside = k < cut.size() && cut[k].start <= t;
    out.push_back((inside ? cut[k].start : t) - removed);
  }
  return out;
}

void RegroupingClock::stepStarted(double t, const std::string& step) {
  const bool regroups = step == "to_bottom" || step.rfind("regroup", 0) == 0;
  if (regroups || step == "go_back") {
    if (since_ < 0.0) since_ = t;
    gathers_ = gathers_ || regroups;
    return;
  }
  if (since_ >= 0.0 && gathers_ && t > since_) closed_.push_back({since_, t});
  since_ = -1.0;
  gathers_ = false;
}

std::vector<TimeSpan> RegroupingClock::spans(double now) const {
  std::vector<TimeSpan> out = closed_;
  if (since_ >= 0.0 && gathers_ && now > since_) out.push_back({since_, now});
  return out;
}

}  // namespace feedsim
