// The Session: world + controller + the Lua sequencer, one control tick at a time. Its parts:
// the sequencer's host (sequencer_host.hpp), the meal's statistics (meal_recorder.hpp), the
// trace (trace_recorder.hpp) and the safety monitor (safety_monitor.hpp); tick() is their order.
#include "feedsim/session.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "feedsim/arm_interface.hpp"
#include "feedsim/meal_recorder.hpp"
#include "feedsim/number_text.hpp"
#include "feedsim/safety_monitor.hpp"
#include "feedsim/trace_recorder.hpp"
#include "session/sequencer_host.hpp"

namespace feedsim {

constexpr std::size_t kKeyCount = std::size(kAllKeys);

namespace {

// The user's head as a region the tools keep out of (ArmController::setKeepOut): the smallest
// ellipsoid with the proportions of the box of the head mesh's vertices (head frame) that holds
// every vertex, widened by kHeadMargin; none without a head mesh.
std::optional<ArmController::KeepOut> headKeepOut(const SceneModel& scene) {
  constexpr double kHeadMargin = 0.01;  // m
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const geom::TriMesh& region : scene.head_regions)
    for (const Eigen::Vector3d& v : region.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  if (!(lo.array() < hi.array()).all()) return std::nullopt;
  ArmController::KeepOut head;
  head.name = "user's head";
  const Eigen::Vector3d centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  double scale = 0.0;
  for (const geom::TriMesh& region : scene.head_regions)
    for (const Eigen::Vector3d& v : region.vertices) scale = std::max(scale, (v - centre).cwiseQuotient(half).norm());
  head.T_world_region = scene.def.head.pose.transform() * Eigen::Translation3d(centre);
  head.semi_axes = scale * half + Eigen::Vector3d::Constant(kHeadMargin);
  geom::TriMesh surface;  // the head's regions in the world
  for (const geom::TriMesh& region : scene.head_regions) geom::append(surface, geom::transformed(region, scene.def.head.pose.transform()));
  head.surface = std::make_shared<const geom::SurfaceDistance>(surface);
  head.clearance = kHeadMargin;
  return head;
}

}  // namespace

StepCounts countSteps(const std::vector<SessionEvent>& events) {
  StepCounts n;
  for (const SessionEvent& e : events)
    if (e.kind == "end") {
      ++n.steps;
      n.cycles += e.detail == "to_mouth";
    }
  return n;
}

struct Session::Impl {
  SceneModel scene;
  std::unique_ptr<PhysicsWorld> world;
  SceneBodies bodies;
  std::unique_ptr<ArmController> controller;
  std::unique_ptr<SimArm> arm;
  std::optional<FoodState> food;
  int spoon_tip = -1;  // link index of the spoon_tip frame
  std::optional<MealRecorder> meal;
  std::unique_ptr<SequencerHost> sequencer;
  std::unique_ptr<TraceRecorder> trace;
  std::array<bool, kKeyCount> down{};     // as delivered to the sequencer
  std::array<bool, kKeyCount> queued{};   // as it will be after the pending events
  std::vector<KeyEvent> pending, delivered;
  Eigen::Vector3d last_tip = Eigen::Vector3d::Zero();
  double speed = 0.0;
  std::optional<SafetyMonitor> monitor;
  std::set<std::tuple<std::string, std::string, std::string>> contact_states;
  std::vector<SafetyStop> safety_stops;

  // Before the tick: the key events queued since the last one, to the sequencer.
  void deliverKeys() {
    for (const KeyEvent& e : pending) {
      down[static_cast<std::size_t>(e.key)] = e.down;
      meal->key(e);
      delivered.push_back(e);
      sequencer->key(e.key, e.down);
    }
    pending.clear();
  }

  static bool headIsA(const Contact& c) { return nameMatches("head", c.a); }

  // After a safety stop: back off kRetreat along `away` (unit, world) at kRetreatSpeed and hold
  // there, so the arm does not stay pressed on the user; refused (out of reach) it just holds.
  void retreat(const Eigen::Vector3d& away) {
    constexpr double kRetreat = 0.01, kRetreatSpeed = 0.02;  // m, m/s
    if (!(away.norm() > 0.5)) return;
    Eigen::Isometry3d goal = controller->tipPose();
    goal.translation() += away.normalized() * kRetreat;
    auto m = controller->planMove("retreat", goal, kRetreatSpeed);
    controller->resume();
    if (m && controller->run({m.value()}).ok()) sequencer->emit("retreat", "1 cm away from the user");
  }

  // After a tick: which pairs touched in which state, and the safety monitor's judgement of
  // every physics step of the tick (each pair at its largest sensor-style force). The arm
  // already braked in the step of the violation (the controller's step watch). Returns the
  // tick's pairs at their peaks.
  std::vector<Contact> watchContacts() {
    std::vector<Contact> peaks = world->takeContactPeaks();
    for (const Contact& c : peaks) contact_states.insert({c.a, c.b, sequencer->state()});
    for (const SafetyViolation& v : monitor->judge(peaks)) {
      const Contact& c = v.contact;
      safety_stops.push_back({controller->time(), c.a, c.b, c.force, v.rule});
      const std::string detail = v.rule + ": " + c.a + " / " + c.b + " (" + shortestNumber(c.force) + " N)";
      sequencer->emit("safety_stop", detail);
      controller->stop("safety stop: " + detail);
      controller->commandTwist({}, TwistFrame::World);
      // the sequencer ends the running step as stopped and drops its jog keys (they must be
      // pressed again)
      sequencer->safetyStop(detail);
      retreat(headIsA(c) ? Eigen::Vector3d(-c.normal) : c.normal);
    }
    return peaks;
  }

  // After a tick: the food's fates, deliveries and sleeping, and what the meal makes of them.
  void watchFood() {
    if (!food) return;
    FoodView view;
    view.T_world_spoon_tip = world->linkPose(bodies.robot, spoon_tip);
    view.mouth = scene.def.mouthPose().translation();
    for (int l = 0; l < static_cast<int>(scene.arm.links.size()); ++l) {
      FoodView::Link link;
      if (!world->linkAabb(bodies.robot, l, link.min, link.max)) continue;
      link.boxes = world->linkBoxes(bodies.robot, l);
      view.links.push_back(std::move(link));
    }
    const int delivered_now = food->update(*world, view, controller->def().control_dt);
    meal->food(controller->time(), delivered_now, view.T_world_spoon_tip.translation(), food->counts());
  }

  // After a tick: the active tip's speed over it.
  void measureSpeed() {
    const Eigen::Vector3d tip = controller->tipPose().translation();
    speed = (tip - last_tip).norm() / controller->def().control_dt;
    last_tip = tip;
  }

  // The tick's trace row: the controller's row plus the three buttons as the sequencer saw them.
  void writeRow() {
    std::vector<std::string> buttons;
    for (Key k : {Key::Eat, Key::Gather, Key::Record}) buttons.push_back(down[static_cast<std::size_t>(k)] ? "1" : "0");
    trace->write(controller->traceRow(), buttons);
  }
};

Session::Session(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Session::~Session() = default;

Result<std::unique_ptr<Session>> Session::create(const SceneModel& scene, const SessionOptions& options) {
  auto impl = std::make_unique<Impl>();
  Impl& s = *impl;
  s.scene = scene;
  s.world = std::make_unique<PhysicsWorld>(physicsDef(s.scene.def));
  s.world->trackContacts(true);
  auto bodies = populateWorld(s.scene, *s.world);
  if (!bodies) return bodies.error();
  s.bodies = bodies.value();
  s.controller = std::make_unique<ArmController>(*s.world, s.bodies.robot, s.scene.arm, s.scene.def.arm.mount.transform(),
                                                 controllerDef(s.scene.def));
  if (auto head = headKeepOut(s.scene)) s.controller->setKeepOut({*head});
  s.arm = std::make_unique<SimArm>(*s.controller);
  MealRecorderDef meal;
  for (const Link& l : s.scene.arm.links) meal.robot_links.insert(l.name);
  meal.mouth = s.scene.def.mouthPose().translation();
  meal.mouth_reach = s.scene.def.food.mouth_reach;
  meal.control_dt = s.controller->def().control_dt;
  s.meal.emplace(std::move(meal));
  std::set<std::string> arm_links;  // the robot's links that are not utensils
  for (const Link& l : s.scene.arm.links)
    if (l.name != "spoon" && l.name != "pusher") arm_links.insert(l.name);
  s.monitor.emplace(s.scene.def.safety, std::move(arm_links));
  s.controller->setStepWatch([&s] {  // brake in the step a rule is broken; watchContacts() reports it
    for (const Contact& c : s.world->contacts())
      if (s.monitor->breaksAnew(c)) return true;
    return false;
  });
  s.last_tip = s.controller->tipPose().translation();
  s.spoon_tip = s.scene.arm.linkIndex("spoon_tip");
  if (foodParticleCount(s.scene.def.food) > 0) {
    if (s.spoon_tip < 0) return fail(s.scene.def.source, "food needs the arm's spoon_tip link (the arm has none)");
    s.food.emplace(s.scene.def.food, s.scene.def.plate.shape, s.scene.def.plate.pose.transform(), s.scene.def.seed, *s.world);
    s.meal->setFood(s.food->counts(), [&s] { return s.food->centralShare(*s.world); });
  }
  if (options.world_log) s.world->setLog(options.world_log);  // from the built world on

  SequencerHost::Links links;
  links.clock = [&s] { return s.controller->time(); };
  links.on_event = [&s](const SessionEvent& e) { s.meal->event(e.t, e.kind, e.detail); };
  auto sequencer = SequencerHost::create(s.scene.def, options, *s.arm, std::move(links));
  if (!sequencer) return sequencer.error();
  s.sequencer = std::move(sequencer).value();

  auto trace = TraceRecorder::open(options.trace_path, s.scene.arm.nq, {"button_eat", "button_gather", "button_record"});
  if (!trace) return trace.error();
  s.trace = std::move(trace).value();
  return std::unique_ptr<Session>(new Session(std::move(impl)));
}

bool Session::key(Key key, bool down) {
  bool& q = impl_->queued[static_cast<std::size_t>(key)];
  if (q == down) return false;
  q = down;
  impl_->pending.push_back(KeyEvent{impl_->controller->time(), key, down, 0});
  return true;
}

void Session::tick() {
  Impl& s = *impl_;
  s.deliverKeys();
  s.sequencer->tick();
  s.controller->tick();
  const std::vector<Contact> peaks = s.watchContacts();
  s.watchFood();
  s.meal->tick(s.controller->time(), peaks);
  s.measureSpeed();
  s.writeRow();
}

double Session::time() const { return impl_->controller->time(); }
bool Session::isDown(Key key) const { return impl_->down[static_cast<std::size_t>(key)]; }
bool Session::isHeld(Key key) const { return impl_->queued[static_cast<std::size_t>(key)]; }
const std::vector<KeyEvent>& Session::keyEvents() const { return impl_->delivered; }
const std::vector<SessionEvent>& Session::events() const { return impl_->sequencer->events(); }
const std::vector<std::string>& Session::statesVisited() const { return impl_->sequencer->visited(); }
const std::string& Session::state() const { return impl_->sequencer->state(); }
const SessionRecord& Session::record() const { return impl_->sequencer->record(); }
const std::vector<std::string>& Session::errors() const { return impl_->sequencer->errors(); }
double Session::tipSpeed() const { return impl_->speed; }
bool Session::atRest() const { return impl_->controller->atRest() && impl_->speed < 1e-4; }
const SceneModel& Session::scene() const { return impl_->scene; }
const ArmController& Session::arm() const { return *impl_->controller; }
const PhysicsWorld& Session::world() const { return *impl_->world; }
const FoodState* Session::food() const { return impl_->food ? &*impl_->food : nullptr; }
const MealStats& Session::meal() const { return impl_->meal->stats(); }
const std::optional<UserProfile>& Session::initialProfile() const { return impl_->sequencer->initialProfile(); }
const std::vector<ContactEvent>& Session::contactEvents() const { return impl_->world->contactEvents(); }
std::vector<ContactPairSummary> Session::contactSummaries() const { return impl_->world->contactSummaries(); }
const std::set<std::tuple<std::string, std::string, std::string>>& Session::contactStates() const {
  return impl_->contact_states;
}
const std::vector<SafetyStop>& Session::safetyStops() const { return impl_->safety_stops; }
std::string Session::traceSha256() const { return impl_->trace->sha256(); }
void Session::abort(const std::string& message) { impl_->sequencer->fail(message); }
Status Session::finish() { return impl_->trace->finish(); }

}  // namespace feedsim
