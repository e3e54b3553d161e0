// The food during a session: the particles in a PhysicsWorld, where each one is (its fate), the
// food taken at the mouth, and the food's own sleeping. Model: docs/food.md. World frame; m, s.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "feedsim/food.hpp"
#include "feedsim/contacts.hpp"
#include "feedsim/physics.hpp"

namespace feedsim {

// Where a particle is. Delivered and spilled are final (a delivered particle is eaten: removed).
enum class FoodFate { OnPlate, OnSpoon, Delivered, Spilled, OnFace };
const char* foodFateName(FoodFate fate);  // "on_plate", "on_spoon", "delivered", "spilled", "on_face"

// Particles per fate.
struct FoodCounts {
  int initial = 0, on_plate = 0, on_spoon = 0, delivered = 0, spilled = 0, on_face = 0;
};

// What FoodState::update needs to know of the arm and the scene this tick.
struct FoodView {
  Eigen::Isometry3d T_world_spoon_tip = Eigen::Isometry3d::Identity();  // the spoon_tip frame (bowl axes)
  Eigen::Vector3d mouth = Eigen::Vector3d::Zero();  // the user's mouth (world)
  // The arm's links: each link's world AABB {min, max} and its collision shapes as oriented
  // boxes {T_world_box, half extents} (PhysicsWorld::linkBoxes). Particles near them stay awake.
  struct Link {
    Eigen::Vector3d min, max;
    std::vector<std::pair<Eigen::Isometry3d, Eigen::Vector3d>> boxes;
  };
  std::vector<Link> links;
};

class FoodState {
 public:
  // Adds foodParticleCount(def) particles heaped on the plate (foodLayout) to `world`, named
  // "food/0" ... and in contact group "food". `T_world_plate`: the plate frame; food beyond the
  // plate's outer rim radius counts as spilled.
  FoodState(const FoodDef& def, const PlateDef& plate, const Eigen::Isometry3d& T_world_plate, std::uint64_t seed,
            PhysicsWorld& world);

  // Once per control tick, after the physics steps: fates (on the spoon: inside the bowl, see
  // docs/food.md; on the face: touching the head; spilled: off the plate), delivery (on the
  // spoon within def.mouth_reach of the mouth: counted, then removed), and sleeping. Returns the
  // particles delivered this tick.
  int update(PhysicsWorld& world, const FoodView& view, double dt);

  FoodCounts counts() const { return counts_; }
  // Share of the particles on the plate whose centre lies within a third of the plate's inner
  // radius of its centre (0 when none is on the plate).
  double centralShare(const PhysicsWorld& world) const;
  // Particles awake (simulated) now, and frozen by the food's sleeping.
  int awake(const PhysicsWorld& world) const;
  const std::vector<BodyId>& bodies() const { return bodies_; }
  FoodFate fate(size_t i) const { return fates_[i]; }
  const FoodDef& def() const { return def_; }

 private:
  FoodDef def_;
  PlateDef plate_;
  Eigen::Isometry3d T_world_plate_;
  std::vector<BodyId> bodies_;   // by particle index (their indices are consecutive)
  std::vector<FoodFate> fates_;  // by particle index
  FoodCounts counts_;            // fates_ counted, kept with every change
  std::vector<double> still_s_;  // time each particle has been still (s)
  std::vector<char> settled_;    // frozen when its fate was last judged, and frozen since: the fate stands (update)
  std::vector<size_t> watched_;  // the particles neither delivered nor settled, in particle order: judged every update
  // The particles' sleeping, kept here (this class alone freezes, thaws and removes them).
  std::vector<char> live_, frozen_;     // in the world; frozen (PhysicsWorld::freezeBody)
  std::vector<Eigen::Vector3d> pos_;    // m, world: where each was when last read (a frozen one stays there)
  // The frozen particles by column (x, y cells a hair wider than the wake distance), and their box.
  std::unordered_map<std::int64_t, std::vector<size_t>> columns_;
  bool columns_ready_ = false;
  Eigen::Vector3d frozen_lo_ = Eigen::Vector3d::Zero(), frozen_hi_ = Eigen::Vector3d::Zero();
  bool frozen_box_stale_ = true;
  // update()'s per-particle scratch, kept so that a tick allocates nothing (by particle index).
  struct Scratch {
    std::vector<char> on_head, on_table;
    std::vector<size_t> awake, thaw, fast, judged, under_bowl;
  } scratch_;
  std::vector<std::uint32_t> seen_;  // by particle: the update that last judged its thawing (generation_)
  std::uint32_t generation_ = 0;

  void freezeParticle(PhysicsWorld& world, size_t i);
  void thawParticle(PhysicsWorld& world, size_t i);
  void remove(PhysicsWorld& world, size_t i);  // out of the world (delivered, or on the floor)
  std::int64_t column(double v) const;
  static std::int64_t columnKey(std::int64_t x, std::int64_t y);
  void addColumn(size_t i);
  // Appends the frozen particles in the columns that the box lo..hi (world) spans, column by column.
  void gatherColumns(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<size_t>& out) const;
  void removeColumn(size_t i);
};

}  // namespace feedsim
