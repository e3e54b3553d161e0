// The pace of a meal as the paper measures it (Section VI, Table I): bites at the mouth, the most
// bites in any 60 s window, the same with the regrouping time cut out of the timeline, and the
// time to finish the plate. Pure functions over times in seconds of simulated time.
#pragma once

#include <string>
#include <vector>

namespace feedsim {

// A stretch of simulated time [start, end] (s).
struct TimeSpan {
  double start = 0.0, end = 0.0;
};

// The most bites in one window: how many, and the window's start (the time of its first bite, s;
// -1 when there is no bite).
struct WindowMax {
  int count = 0;
  double start = -1.0;
};

// The most of `times` (s, ascending) inside any window [s, s + window_s); the earliest such
// window wins a tie. The window need not fit inside the meal: a meal shorter than the window
// counts all its bites. Precondition: window_s > 0.
WindowMax maxInWindow(const std::vector<double>& times, double window_s);

// `times` (s, ascending) on the timeline with `cut` (disjoint spans, ascending) taken out: each
// time less the length of the cut time before it; a time inside a span moves to that span's
// start.
std::vector<double> cutOut(const std::vector<double>& times, const std::vector<TimeSpan>& cut);

// The regrouping time of a meal from its steps as they start: a span opens at the start of a
// go_back, to_bottom or regroup step (the Gather steps) and closes at the start of the next
// other step, the waits between the Gather presses included; a span with a go_back alone (an
// empty scoop retried: no to_bottom or regroup in it) is not regrouping.
class RegroupingClock {
 public:
  // Step `step` (a sequencer step's name) started at t (s, non-decreasing).
  void stepStarted(double t, const std::string& step);
  // The spans up to `now` (s), the one still open closed there.
  std::vector<TimeSpan> spans(double now) const;

 private:
  std::vector<TimeSpan> closed_;
  double since_ = -1.0;   // the open span's start (s); -1 = none
  bool gathers_ = false;  // the open span has a to_bottom or regroup step
};

// The pace of one meal (docs/report.md, `pace`). Times in s of simulated time; -1 = none.
struct Pace {
  double start = -1.0;                 // the meal's start: the first Eat press, else the first key press
  std::vector<double> bite_times;      // each bite's first delivered particle (s)
  std::vector<int> bite_particles;     // particles delivered by each bite
  double mean_per_min = 0.0;           // bites per minute from `start` to the last bite (0 without either)
  WindowMax max;                       // most bites in any 60 s window
  std::vector<TimeSpan> regrouping;    // the regrouping time (RegroupingClock)
  double regrouping_s = 0.0;           // their total (s)
  WindowMax max_excluding_regrouping;  // the same on the timeline with `regrouping` cut out; start in uncut time
  double mean_excluding_regrouping = 0.0;  // mean_per_min on that timeline
  double finish = -1.0;                // time from `start` until at most 10 % of the food was left (s)
};

inline constexpr double kPaceWindowS = 60.0;  // the paper's "bites per minute" window (s)

}  // namespace feedsim
