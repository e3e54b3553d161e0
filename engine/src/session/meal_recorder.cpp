#include "feedsim/meal_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace feedsim {

int MealStats::successfulBites() const {
  int n = 0;
  for (const Bite& b : bites) n += b.delivered > 0;
  return n;
}

Pace MealStats::pace() const {
  Pace p;
  p.start = first_eat_t >= 0.0 ? first_eat_t : first_key_t;
  for (const MouthBite& b : mouth_bites) {
    p.bite_times.push_back(b.t);
    p.bite_particles.push_back(b.particles);
  }
  if (p.start >= 0.0 && !p.bite_times.empty() && p.bite_times.back() > p.start)
    p.mean_per_min = static_cast<double>(p.bite_times.size()) / ((p.bite_times.back() - p.start) / 60.0);
  p.max = maxInWindow(p.bite_times, kPaceWindowS);
  p.regrouping = regrouping.spans(t);
  for (const TimeSpan& s : p.regrouping) p.regrouping_s += s.end - s.start;
  const std::vector<double> cut = cutOut(p.bite_times, p.regrouping);
  const double cut_start = p.start >= 0.0 ? cutOut({p.start}, p.regrouping).front() : -1.0;
  if (cut_start >= 0.0 && !cut.empty() && cut.back() > cut_start)
    p.mean_excluding_regrouping = static_cast<double>(cut.size()) / ((cut.back() - cut_start) / 60.0);
  const WindowMax m = maxInWindow(cut, kPaceWindowS);
  p.max_excluding_regrouping.count = m.count;
  for (std::size_t i = 0; i < cut.size() && m.count > 0; ++i)
    if (cut[i] == m.start) {  // the window's first bite, in uncut time
      p.max_excluding_regrouping.start = p.bite_times[i];
      break;
    }
  if (p.start >= 0.0 && finish_t >= 0.0) p.finish = finish_t - p.start;
  return p;
}

MealRecorder::MealRecorder(MealRecorderDef def) : def_(std::move(def)) {}

void MealRecorder::setFood(const FoodCounts& initial, std::function<double()> central_share) {
  meal_.food = initial;
  central_share_ = std::move(central_share);
}

void MealRecorder::key(const KeyEvent& e) {
  if (e.key == Key::Eat && e.down && meal_.first_eat_t < 0.0) meal_.first_eat_t = e.t;
  if (e.down && meal_.first_key_t < 0.0) meal_.first_key_t = e.t;
}

void MealRecorder::event(double t, const std::string& kind, const std::string& detail) {
  if (kind == "start" && detail == "scoop") meal_.bites.push_back({t, 0});
  if (kind == "start") meal_.regrouping.stepStarted(t, detail);
  if (!central_share_) return;
  if (kind == "start" && detail == "regroup") {
    regrouping_ = RegroupShare{t, t, central_share_(), 0.0};
  } else if (regrouping_ && (kind == "end" || kind == "stopped" || kind == "interrupted") &&
             detail.rfind("regroup", 0) == 0) {
    regrouping_->t_end = t;
    regrouping_->central_after = central_share_();
    meal_.regroups.push_back(*regrouping_);
    regrouping_.reset();
  }
}

void MealRecorder::food(double t, int delivered, const Eigen::Vector3d& tip, const FoodCounts& counts) {
  if (delivered > 0) {
    if (meal_.bites.empty()) meal_.bites.push_back({t, 0});
    meal_.bites.back().delivered += delivered;
    meal_.last_delivery_t = t;
    if (!at_mouth_) meal_.mouth_bites.push_back({t, 0});
    meal_.mouth_bites.back().particles += delivered;
    at_mouth_ = true;
  } else if (at_mouth_) {
    constexpr double kLeave = 0.02;  // m beyond mouth_reach: the spoon has left the mouth
    at_mouth_ = (tip - def_.mouth).norm() <= def_.mouth_reach + kLeave;
  }
  meal_.food = counts;
  const FoodCounts& f = meal_.food;
  constexpr double kFinishedShare = 0.10;  // the plate is finished with at most this share left
  if (meal_.finish_t < 0.0 && f.initial > 0 && f.initial - f.delivered - f.spilled <= kFinishedShare * f.initial)
    meal_.finish_t = t;
}

void MealRecorder::tick(double t, const std::vector<Contact>& peaks) {
  meal_.t = t;
  auto category = [&](const Contact& c) -> double* {
    const bool ra = def_.robot_links.count(c.a) > 0, rb = def_.robot_links.count(c.b) > 0;
    if (ra == rb) return nullptr;
    const std::string& link = ra ? c.a : c.b;
    const std::string& other = ra ? c.b : c.a;
    if (nameMatches("head", other)) return &window_head_;
    if (nameMatches("table", other)) return &window_table_;
    if (nameMatches("plate", other) && (link == "spoon" || link == "pusher")) return &window_plate_;
    return nullptr;
  };
  for (const Contact& c : peaks)
    if (double* w = category(c)) *w = std::max(*w, c.force);
  MealSeries& s = meal_.series;
  const int ticks_per_sample = std::max(1, static_cast<int>(std::lround(s.period_s / def_.control_dt)));
  if (++ticks_in_sample_ < ticks_per_sample) return;
  ticks_in_sample_ = 0;
  s.t.push_back(t);
  if (central_share_) s.food.push_back(meal_.food);
  s.utensil_plate_n.push_back(window_plate_);
  s.arm_head_n.push_back(window_head_);
  s.arm_table_n.push_back(window_table_);
  window_plate_ = window_head_ = window_table_ = 0.0;
}

}  // namespace feedsim
