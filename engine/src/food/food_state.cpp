// FoodState: fates, delivery and the food's sleeping.
#include "feedsim/food_state.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <unordered_map>
#include <vector>

namespace feedsim {

namespace {

// The bowl's inside in the spoon_tip frame (z forward along the bowl, y out of its opening), with
// a particle radius of slack: |x| < 16 mm + r, z within 23.5 mm + r of the centre 17.45 mm behind
// the tip, y from the underside to a heaped particle and a half above the rim
// (tools/assetgen/tool_geometry.hpp).
constexpr double kBowlHalfWidth = 0.016, kBowlCentreZ = -0.01745, kBowlHalfLength = 0.0235, kBowlBottomY = -0.0015,
                 kBowlRimY = 0.012;
bool inBowl(const Eigen::Vector3d& p, double r) {
  return std::abs(p.x()) < kBowlHalfWidth + r && std::abs(p.z() - kBowlCentreZ) < kBowlHalfLength + r &&
         p.y() > kBowlBottomY && p.y() < kBowlRimY + 3.0 * r;
}

// A world box around inBowl's region for the spoon tip at T_world_tip, a millimetre wider: a
// point outside it is not in the bowl.
void bowlBox(const Eigen::Isometry3d& T_world_tip, double r, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo = Eigen::Vector3d::Constant(HUGE_VAL);
  hi = -lo;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1 ? 1 : -1) * (kBowlHalfWidth + r), k & 2 ? kBowlRimY + 3.0 * r : kBowlBottomY,
                                 kBowlCentreZ + (k & 4 ? 1 : -1) * (kBowlHalfLength + r));
    const Eigen::Vector3d w = T_world_tip * corner;
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  lo.array() -= 0.001;
  hi.array() += 0.001;
}

// The box lo..hi (world) overlaps link l's bounding box widened by `margin` (m).
bool reachesLinkBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const FoodView::Link& l, double margin) {
  return (hi.array() > l.min.array() - margin).all() && (lo.array() < l.max.array() + margin).all();
}

bool nearLink(const Eigen::Vector3d& p, const FoodView::Link& l, double margin) {
  if (!reachesLinkBox(p, p, l, margin)) return false;
  for (const auto& [T, half] : l.boxes)
    if (((T.inverse() * p).array().abs() < half.array() + margin).all()) return true;
  return false;
}

// Within `margin` (m) of one of `links`' collision boxes.
bool nearAnyLink(const Eigen::Vector3d& p, const std::vector<const FoodView::Link*>& links, double margin) {
  for (const FoodView::Link* l : links)
    if (nearLink(p, *l, margin)) return true;
  return false;
}

// Sleeping (docs/food.md): a particle still for kStillS freezes unless an arm link is within
// kLinkMargin; a frozen one thaws when an arm link comes that near, or a particle moving faster
// than kWakeSpeed comes within kWakeDistance diameters.
constexpr double kStillSpeed = 0.005;   // m/s
constexpr double kStillSpin = 1.0;      // rad/s
constexpr double kStillS = 0.05;        // s
constexpr double kWakeSpeed = 0.05;     // m/s
constexpr double kWakeDistance = 1.6;   // particle diameters, centre to centre
constexpr double kLinkMargin = 0.004;   // m, from a link's collision boxes

// hypot(x, y) > outer, the call spared where the answer is plain (every particle, every tick):
// hypot is at least the longer leg, and a squared sum this far below outer² cannot round over it.
bool beyondRadius(double x, double y, double outer) {
  const double ax = std::abs(x), ay = std::abs(y);
  if (std::max(ax, ay) > outer) return true;
  if (ax * ax + ay * ay < outer * outer * (1.0 - 1e-9)) return false;
  return std::hypot(x, y) > outer;
}

std::int64_t cellKey(const Eigen::Vector3d& p, double cell) {
  const auto c = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell)) & 0x1FFFFF; };
  return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
}

// The member of `c` that counts fate `f`.
int& count(FoodCounts& c, FoodFate f) {
  switch (f) {
    case FoodFate::OnPlate: return c.on_plate;
    case FoodFate::OnSpoon: return c.on_spoon;
    case FoodFate::Delivered: return c.delivered;
    case FoodFate::Spilled: return c.spilled;
    case FoodFate::OnFace: return c.on_face;
  }
  return c.on_plate;
}

}  // namespace

const char* foodFateName(FoodFate f) {
  switch (f) {
    case FoodFate::OnPlate: return "on_plate";
    case FoodFate::OnSpoon: return "on_spoon";
    case FoodFate::Delivered: return "delivered";
    case FoodFate::Spilled: return "spilled";
    case FoodFate::OnFace: return "on_face";
  }
  return "?";
}

FoodState::FoodState(const FoodDef& def, const PlateDef& plate, const Eigen::Isometry3d& T_world_plate, std::uint64_t seed,
                     PhysicsWorld& world)
    : def_(def), plate_(plate), T_world_plate_(T_world_plate) {
  SphereDef s;
  s.radius = def.diameter / 2;
  s.mass = foodParticleMass(def);
  s.friction = def.friction;
  s.rolling_friction = def.rolling_friction;
  s.spinning_friction = def.spinning_friction;
  s.contact_group = "food";
  s.cohesion_n = def.cohesion * s.mass * 9.81;
  s.cohesive_links = {"spoon"};  // oatmeal sticks to the spoon; the pusher pushes it
  if (def.utensil_proxies) s.proxy_links = {"spoon", "pusher"};
  const std::vector<Eigen::Vector3d> at = foodLayout(def, plate, T_world_plate, seed);
  bodies_.reserve(at.size());
  for (size_t i = 0; i < at.size(); ++i) bodies_.push_back(world.addDynamicSphere("food/" + std::to_string(i), s, at[i]));
  for (BodyId b : bodies_) world.freezeBody(b);  // the layout is a resting heap: it sleeps until something comes near
  fates_.assign(at.size(), FoodFate::OnPlate);
  counts_.initial = counts_.on_plate = static_cast<int>(at.size());
  still_s_.assign(at.size(), 0.0);
  settled_.assign(at.size(), 0);
  live_.assign(at.size(), 1);
  frozen_.assign(at.size(), 1);
  pos_.assign(at.size(), Eigen::Vector3d::Zero());  // read at the first update
  watched_.resize(at.size());
  for (size_t i = 0; i < at.size(); ++i) watched_[i] = i;
}

int FoodState::update(PhysicsWorld& world, const FoodView& view, double dt) {
  const size_t n = bodies_.size();
  if (n == 0) return 0;
  const double r = def_.diameter / 2, outer = plateTopRadius(plate_) + plate_.rim_width;
  std::vector<char>& on_head = scratch_.on_head;
  std::vector<char>& on_table = scratch_.on_table;
  on_head.assign(n, 0);
  on_table.assign(n, 0);
  for (const auto& [body, other] : world.groupContacts("food")) {
    const size_t i = static_cast<size_t>(body.index() - bodies_.front().index());
    if (i >= n) continue;
    if (nameMatches("head", other)) on_head[i] = 1;
    else if (other == "table") on_table[i] = 1;
  }
  const Eigen::Isometry3d T_tip_world = view.T_world_spoon_tip.inverse(), T_plate_world = T_world_plate_.inverse();
  Eigen::Vector3d bowl_lo, bowl_hi;
  bowlBox(view.T_world_spoon_tip, r, bowl_lo, bowl_hi);
  int delivered = 0;
  std::vector<Eigen::Vector3d>& pos = pos_;
  // The particles whose fate is judged, in particle order: the watched ones, and the settled ones
  // (frozen since their fate was last judged: not moved, touching nothing static, as a frozen
  // body pairs with none) that the bowl's box came over, found by their columns.
  std::vector<size_t>& judged = scratch_.judged;
  std::vector<size_t>& under_bowl = scratch_.under_bowl;
  under_bowl.clear();
  if (columns_ready_) {
    gatherColumns(bowl_lo, bowl_hi, under_bowl);
    under_bowl.erase(std::remove_if(under_bowl.begin(), under_bowl.end(),
                                    [&](size_t i) {
                                      return !settled_[i] || ((pos[i] - bowl_hi).array() > 0.0 || (bowl_lo - pos[i]).array() > 0.0).any();
                                    }),
                     under_bowl.end());
    std::sort(under_bowl.begin(), under_bowl.end());
  }
  judged.clear();
  std::merge(watched_.begin(), watched_.end(), under_bowl.begin(), under_bowl.end(), std::back_inserter(judged));
  for (size_t i : judged) {
    const FoodFate was = fates_[i];
    settled_[i] = frozen_[i];
    pos[i] = world.bodyPosition(bodies_[i]);
    if (was == FoodFate::Spilled) {
      if ((T_plate_world * pos[i]).z() < -0.5 && live_[i]) remove(world, i);  // on the floor
      continue;
    }
    const Eigen::Vector3d q = T_plate_world * pos[i];
    FoodFate f;
    if (inBowl(T_tip_world * pos[i], r)) {
      settled_[i] = 0;  // the fate is the bowl's doing, judged again next tick
      f = FoodFate::OnSpoon;
      if ((pos[i] - view.mouth).norm() < def_.mouth_reach) {
        f = FoodFate::Delivered;
        remove(world, i);
        ++delivered;
      }
    } else if (on_table[i] || q.z() < -0.02 || (q.z() < plate_.rim_height + r && beyondRadius(q.x(), q.y(), outer))) {
      f = FoodFate::Spilled;  // on the table, fallen, or off the plate at the plate's height
    } else {
      f = on_head[i] ? FoodFate::OnFace : FoodFate::OnPlate;
    }
    if (f != was) {
      --count(counts_, was);
      ++count(counts_, f);
      fates_[i] = f;
    }
  }
  watched_.clear();
  for (size_t i : judged)
    if (fates_[i] != FoodFate::Delivered && !(frozen_[i] && settled_[i])) watched_.push_back(i);
  if (!columns_ready_) {  // the first update: every position is known now
    columns_ready_ = true;
    for (size_t i = 0; i < n; ++i)
      if (frozen_[i]) addColumn(i);
  }

  // Sleeping: thaw first (in particle order, for determinism), then freeze. Who is frozen and
  // awake is read below before the one pass that thaws and freezes.
  const double d = def_.diameter, wake2 = kWakeDistance * d * kWakeDistance * d;
  const double cell = kWakeDistance * d;  // m: the wake distance, the grid's cell size
  std::vector<size_t>& awake = scratch_.awake;  // live and not frozen, in particle order
  awake.clear();
  for (size_t i : watched_)  // every particle in the world and not frozen is watched
    if (live_[i] && !frozen_[i]) awake.push_back(i);
  std::vector<size_t>& fast = scratch_.fast;  // the fast particles
  fast.clear();
  Eigen::Vector3d moving_lo = Eigen::Vector3d::Constant(HUGE_VAL), moving_hi = -moving_lo;  // their bounding box
  for (size_t i : awake) {
    if (world.bodyVelocity(bodies_[i]).norm() <= kWakeSpeed) continue;
    fast.push_back(i);
    moving_lo = moving_lo.cwiseMin(pos[i]);
    moving_hi = moving_hi.cwiseMax(pos[i]);
  }
  // Fewer fast particles than the 27 cells a grid lookup visits: each is tested directly (the same
  // test); more: they are found by the cells around a point.
  const bool use_grid = fast.size() > 27;
  std::unordered_map<std::int64_t, std::vector<size_t>> moving;  // cells of fast particles
  if (use_grid)
    for (size_t i : fast) moving[cellKey(pos[i], cell)].push_back(i);
  if (frozen_box_stale_) {  // the frozen particles' bounding box, when the frozen set changed
    frozen_lo_ = Eigen::Vector3d::Constant(HUGE_VAL);
    frozen_hi_ = -frozen_lo_;
    for (size_t i = 0; i < n; ++i)
      if (frozen_[i]) {
        frozen_lo_ = frozen_lo_.cwiseMin(pos[i]);
        frozen_hi_ = frozen_hi_.cwiseMax(pos[i]);
      }
    frozen_box_stale_ = false;
  }
  // Farther than the wake distance from the fast particles' box on some axis: near none of them.
  const double reach = cell * (1.0 + 1e-9);  // a hair over sqrt(wake2): the test stays exact
  auto outsideMovingBox = [&](const Eigen::Vector3d& p) {
    return ((p - moving_hi).array() >= reach).any() || ((moving_lo - p).array() >= reach).any();
  };
  // Every link, and those whose box (with the margin) reaches the frozen particles' box: no other
  // link is near a frozen particle. Over the settled heap that is the hand and the utensils at
  // most, often none.
  std::vector<const FoodView::Link*> links, near_frozen;
  for (const auto& link : view.links) {
    links.push_back(&link);
    if (reachesLinkBox(frozen_lo_, frozen_hi_, link, kLinkMargin)) near_frozen.push_back(&link);
  }
  auto nearMoving = [&](const Eigen::Vector3d& p) {
    if (!use_grid) {
      for (size_t j : fast)
        if ((pos[j] - p).squaredNorm() < wake2) return true;
      return false;
    }
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = moving.find(cellKey(p + cell * Eigen::Vector3d(dx, dy, dz), cell));
          if (it == moving.end()) continue;
          for (size_t j : it->second)
            if ((pos[j] - p).squaredNorm() < wake2) return true;
        }
    return false;
  };
  // The frozen particles that may be near a link or a fast particle, found by their columns;
  // the thawing rule is then judged on each.
  std::vector<size_t>& thaw = scratch_.thaw;
  thaw.clear();
  // (A link's test is reachesLinkBox's: strictly inside its box widened by the margin. A fast
  // particle's reach is widened by 1 % against the rounding of the wake distance.)
  const Eigen::Vector3d wake = Eigen::Vector3d::Constant(1.01 * cell);
  for (const FoodView::Link* l : near_frozen)
    gatherColumns((l->min.array() - kLinkMargin).max(frozen_lo_.array()).matrix(),
                  (l->max.array() + kLinkMargin).min(frozen_hi_.array()).matrix(), thaw);
  for (size_t j : fast) gatherColumns(pos[j] - wake, pos[j] + wake, thaw);
  // Each candidate judged once (the columns of the links and the fast particles overlap), then
  // the ones that thaw put in particle order.
  if (++generation_ == 0) std::fill(seen_.begin(), seen_.end(), 0u);  // (after 2^32 updates)
  if (seen_.size() < n) seen_.resize(n, 0u);
  size_t kept = 0;
  for (size_t k = 0; k < thaw.size(); ++k) {
    const size_t i = thaw[k];
    if (seen_[i] == generation_) continue;
    seen_[i] = generation_;
    if (nearAnyLink(pos[i], near_frozen, kLinkMargin) || (!fast.empty() && !outsideMovingBox(pos[i]) && nearMoving(pos[i])))
      thaw[kept++] = i;
  }
  thaw.resize(kept);
  std::sort(thaw.begin(), thaw.end());
  // In particle order, as one pass would: each thaw, and each awake particle's stillness.
  size_t t = 0;
  for (size_t i : awake) {
    for (; t < thaw.size() && thaw[t] < i; ++t) thawParticle(world, thaw[t]);
    const BodyId b = bodies_[i];
    const bool still = world.bodyVelocity(b).norm() < kStillSpeed && world.bodyAngularVelocity(b).norm() < kStillSpin;
    still_s_[i] = still ? still_s_[i] + dt : 0.0;
    if (still_s_[i] >= kStillS && fates_[i] != FoodFate::OnSpoon && !nearAnyLink(pos[i], links, kLinkMargin))
      freezeParticle(world, i);
  }
  for (; t < thaw.size(); ++t) thawParticle(world, thaw[t]);
  if (!thaw.empty()) {  // a thawed particle is watched again
    judged.clear();
    std::set_union(watched_.begin(), watched_.end(), thaw.begin(), thaw.end(), std::back_inserter(judged));
    watched_.swap(judged);
  }
  return delivered;
}

void FoodState::freezeParticle(PhysicsWorld& world, size_t i) {
  world.freezeBody(bodies_[i]);
  frozen_[i] = 1;
  addColumn(i);
  frozen_box_stale_ = true;
}

void FoodState::thawParticle(PhysicsWorld& world, size_t i) {
  world.thawBody(bodies_[i]);
  frozen_[i] = 0;
  settled_[i] = 0;
  still_s_[i] = 0.0;
  removeColumn(i);
  frozen_box_stale_ = true;
}

void FoodState::remove(PhysicsWorld& world, size_t i) {
  world.removeBody(bodies_[i]);
  if (frozen_[i]) {
    removeColumn(i);
    frozen_box_stale_ = true;
  }
  live_[i] = frozen_[i] = 0;
}

void FoodState::gatherColumns(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<size_t>& out) const {
  const std::int64_t x0 = column(lo.x()), x1 = column(hi.x()), y0 = column(lo.y()), y1 = column(hi.y());
  for (std::int64_t x = x0; x <= x1; ++x)
    for (std::int64_t y = y0; y <= y1; ++y) {
      const auto it = columns_.find(columnKey(x, y));
      if (it != columns_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
    }
}

std::int64_t FoodState::column(double v) const {
  // A hair wider than the wake distance: a point within it of another lies in a neighbouring column.
  return static_cast<std::int64_t>(std::floor(v / (kWakeDistance * def_.diameter * (1.0 + 1e-6))));
}

std::int64_t FoodState::columnKey(std::int64_t x, std::int64_t y) {
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(x) << 32) ^ (static_cast<std::uint64_t>(y) & 0xFFFFFFFFu));
}

void FoodState::addColumn(size_t i) {
  if (!columns_ready_) return;
  columns_[columnKey(column(pos_[i].x()), column(pos_[i].y()))].push_back(i);
}

void FoodState::removeColumn(size_t i) {
  if (!columns_ready_) return;
  auto it = columns_.find(columnKey(column(pos_[i].x()), column(pos_[i].y())));
  if (it == columns_.end()) return;
  auto& list = it->second;
  list.erase(std::remove(list.begin(), list.end(), i), list.end());
}

double FoodState::centralShare(const PhysicsWorld& world) const {
  const Eigen::Isometry3d T_plate_world = T_world_plate_.inverse();
  const double third = plate_.inner_radius / 3;
  int on = 0, central = 0;
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (fates_[i] != FoodFate::OnPlate) continue;
    const Eigen::Vector3d q = T_plate_world * world.bodyPose(bodies_[i]).translation();
    ++on;
    central += std::hypot(q.x(), q.y()) < third;
  }
  return on ? static_cast<double>(central) / on : 0.0;
}

int FoodState::awake(const PhysicsWorld& world) const {
  int a = 0;
  for (BodyId b : bodies_) a += world.bodyInWorld(b) && !world.bodyFrozen(b);
  return a;
}

}  // namespace feedsim
