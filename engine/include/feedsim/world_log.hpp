// A record of what was done to a PhysicsWorld from outside once it was built (the joint
// positions and velocity targets, each body's velocity set, each body frozen, thawed or removed)
// and of the physics steps between those changes, to replay into a world built the same way:
// the same physics work without the layers that decided it (`feedsim bench`'s floor,
// docs/performance.md). Recording is PhysicsWorld::setLog; a world without a log records nothing.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "feedsim/error.hpp"

namespace feedsim {

class PhysicsWorld;

class WorldLog {
 public:
  // PhysicsWorld's side: one call per change or step, in order; robots and bodies by their ids'
  // indices (world_id.hpp), replayed into the same indices of the world given to replay().
  void jointPositions(int robot, const Eigen::VectorXd& q);     // setJointPositions (rad or m)
  void velocityTargets(int robot, const Eigen::VectorXd& qd);   // setJointVelocityTargets (rad/s or m/s, before clamping)
  void bodyVelocity(int body, const Eigen::Vector3d& v, const Eigen::Vector3d& w);  // setBodyVelocity (m/s, rad/s, world)
  void freeze(int body);
  void thaw(int body);
  void remove(int body);
  void step(double dt);                                         // one physics step of dt (s)
  // When recording starts (open: clears what the log held) and stops (setLog(nullptr), or the
  // world's end): the world's state (worldDigest) and its body and robot counts.
  void open(const PhysicsWorld& world);
  void close(const PhysicsWorld& world);

  long long steps() const { return steps_; }          // physics steps recorded
  double simTime() const { return sim_time_; }        // their sum of dt (s)
  std::size_t changes() const { return ops_.size(); } // entries, runs of steps included
  const std::string& startDigest() const { return start_digest_; }
  const std::string& endDigest() const { return end_digest_; }  // empty while recording
  int bodyCount() const { return bodies_; }

  // Applies the recorded steps [from, to) (step indices from 0; to < 0: to the end), each with
  // the changes made before it, in order, to `world`; the changes after the last step too when
  // replaying to the end. `after_step(i)`, when given, is called after step i. Error, before
  // anything is applied, when the world's body or robot count differs from the recorded one, or (from =
  // 0) its state differs from the recorded world's at the start. Replaying [a, b) then [b, c)
  // is replaying [a, c).
  Status replay(PhysicsWorld& world, long long from = 0, long long to = -1,
                const std::function<void(long long)>& after_step = {}) const;

 private:
  enum class Kind : std::uint8_t { JointPositions, VelocityTargets, BodyVelocity, Freeze, Thaw, Remove, Steps };
  struct Op {
    Kind kind;
    int id;                    // robot or body id
    std::uint32_t first = 0;   // vectors: where their values start in values_
    std::uint32_t size = 0;    // vectors: how many values
    std::int64_t count = 0;    // Steps: how many
    double dt = 0.0;           // Steps: each step's dt (s)
  };
  void vector(Kind kind, int id, const Eigen::VectorXd& v);
  void body(Kind kind, int body);

  std::vector<Op> ops_;
  std::vector<double> values_;
  long long steps_ = 0;
  double sim_time_ = 0.0;
  int bodies_ = 0, robots_ = 0;
  std::string start_digest_, end_digest_;
};

// SHA-256 (hex) of a world's state, bit for bit: every body's pose, velocities, frozen and
// in-world flags, every robot's joint positions and velocities, and the simulated time.
std::string worldDigest(const PhysicsWorld& world);

}  // namespace feedsim
