// The meal's statistics (docs/report.md): the food's fates, the bites (per scoop and at the
// mouth), the regroupings and their effect, the pace, and the series sampled once per period.
// A MealRecorder keeps them from what a session sees: key presses, the sequencer's events, the
// food after each tick and the tick's contact peaks. Frames: world, z up; m, s, N.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "feedsim/contacts.hpp"
#include "feedsim/food_state.hpp"
#include "feedsim/keys.hpp"
#include "feedsim/pace.hpp"

namespace feedsim {

// One eating attempt: a scoop ("start scoop"), and the food delivered until the next scoop.
struct Bite {
  double t = 0.0;      // the scoop's start (s)
  int delivered = 0;   // particles delivered
};

// A regrouping's effect (paper Section III.C): the share of the food on the plate within a third
// of the plate's inner radius of its centre, when the regroup step started and when it ended.
struct RegroupShare {
  double t_start = 0.0, t_end = 0.0;          // s
  double central_before = 0.0, central_after = 0.0;  // 0..1
};

// A bite as the paper counts it (Section VI): food delivered at the mouth (>= 1 particle) during
// one visit of the spoon, however the spoon got there (feeding mode or jog keys). A visit ends
// when the spoon's tip is farther than FoodDef::mouth_reach + 2 cm from the mouth.
struct MouthBite {
  double t = 0.0;     // the first particle delivered (s)
  int particles = 0;  // particles delivered in the visit
};

// The meal sampled once per `period_s` of simulated time (docs/report.md, `series`).
struct MealSeries {
  double period_s = 1.0;             // s
  std::vector<double> t;             // each sample's time: the end of its period (s)
  std::vector<FoodCounts> food;      // particles per fate at t (empty without food)
  // The largest sensor-style force in the period (N; 0 when nothing touched) of a utensil on the
  // plate, of any robot link on the head (face and mouth included), of any robot link on the table.
  std::vector<double> utensil_plate_n, arm_head_n, arm_table_n;
};

// The meal so far (FoodState, bites, regroupings).
struct MealStats {
  FoodCounts food;                    // particles per fate now (all zero without food)
  std::vector<Bite> bites;            // one per scoop started
  std::vector<MouthBite> mouth_bites; // one per delivery at the mouth (the paper's bites)
  std::vector<RegroupShare> regroups; // one per regroup step that ended, stopped or was interrupted
  RegroupingClock regrouping;         // the regrouping time, from the steps' starts (pace.hpp)
  double first_eat_t = -1.0;          // first Eat press (s); -1 = none yet
  double first_key_t = -1.0;          // first press of any key (s); -1 = none yet
  double last_delivery_t = -1.0;      // last delivery (s); -1 = none yet
  double finish_t = -1.0;             // when at most 10 % of the food was first left (s); -1 = not yet
  double t = 0.0;                     // simulated time of the last tick (s)
  MealSeries series;
  int successfulBites() const;        // bites that delivered at least one particle
  // The pace so far (feedsim/pace.hpp), an open regrouping span closed at `t`.
  Pace pace() const;
};


// What the recorder needs of the scene and the controller.
struct MealRecorderDef {
  std::set<std::string> robot_links;                // the arm's links, utensils included (contacts.hpp names)
  Eigen::Vector3d mouth = Eigen::Vector3d::Zero();  // the mouth point (world, m; SceneDef::mouthPose())
  double mouth_reach = 0.0;                         // FoodDef::mouth_reach (m)
  double control_dt = 0.01;                         // the control tick (s)
};

class MealRecorder {
 public:
  explicit MealRecorder(MealRecorderDef def);
  // The scene has food: `initial`, its counts now; `central_share`, the share of the food near
  // the plate's centre now (FoodState::centralShare, 0..1), asked when a regroup starts and ends.
  // Without this call the meal has no fates, deliveries, finish nor regroup shares.
  void setFood(const FoodCounts& initial, std::function<double()> central_share);

  // A key event as delivered to the sequencer (its time: the first Eat press, the first press).
  void key(const KeyEvent& e);
  // A sequencer event at `t` (s): "start scoop" begins a bite, the steps' starts time the
  // regrouping, a regroup step's start and its end (or stop, or interruption) give its share.
  void event(double t, const std::string& kind, const std::string& detail);
  // After a tick's food update (FoodState::update), with food only: `delivered` particles at `t`
  // (s) with the spoon's tip at `tip` (world, m), and the food's counts now. A delivery belongs
  // to the visit at the mouth under way, else starts one (a MouthBite); the visit ends when the
  // tip is farther than mouth_reach + 2 cm from the mouth. The finish: at most 10 % left.
  void food(double t, int delivered, const Eigen::Vector3d& tip, const FoodCounts& counts);
  // The end of a tick at `t` (s) with its contact peaks (PhysicsWorld::takeContactPeaks): the
  // period's largest forces, and a sample of the series every period (whole ticks).
  void tick(double t, const std::vector<Contact>& peaks);

  const MealStats& stats() const { return meal_; }

 private:
  MealRecorderDef def_;
  std::function<double()> central_share_;  // empty = no food
  MealStats meal_;
  bool at_mouth_ = false;                  // the spoon is on a visit that delivered food
  int ticks_in_sample_ = 0;                // ticks of the series' period so far
  double window_plate_ = 0.0, window_head_ = 0.0, window_table_ = 0.0;  // the period's largest forces (N)
  std::optional<RegroupShare> regrouping_;  // the regroup step running
};

}  // namespace feedsim
