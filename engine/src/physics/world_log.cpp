// WorldLog: recording and replaying the changes made to a PhysicsWorld; worldDigest.
#include "feedsim/world_log.hpp"

#include <algorithm>

#include "feedsim/physics.hpp"
#include "feedsim/sha256.hpp"

namespace feedsim {

void WorldLog::vector(Kind kind, int id, const Eigen::VectorXd& v) {
  Op op{kind, id};
  op.first = static_cast<std::uint32_t>(values_.size());
  op.size = static_cast<std::uint32_t>(v.size());
  values_.insert(values_.end(), v.data(), v.data() + v.size());
  ops_.push_back(op);
}

void WorldLog::body(Kind kind, int body) { ops_.push_back(Op{kind, body}); }

void WorldLog::jointPositions(int robot, const Eigen::VectorXd& q) { vector(Kind::JointPositions, robot, q); }
void WorldLog::velocityTargets(int robot, const Eigen::VectorXd& qd) { vector(Kind::VelocityTargets, robot, qd); }
void WorldLog::bodyVelocity(int b, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  Eigen::VectorXd vw(6);
  vw << v, w;
  vector(Kind::BodyVelocity, b, vw);
}
void WorldLog::freeze(int b) { body(Kind::Freeze, b); }
void WorldLog::thaw(int b) { body(Kind::Thaw, b); }
void WorldLog::remove(int b) { body(Kind::Remove, b); }

void WorldLog::step(double dt) {
  ++steps_;
  sim_time_ += dt;
  if (!ops_.empty() && ops_.back().kind == Kind::Steps && ops_.back().dt == dt) {
    ++ops_.back().count;
    return;
  }
  Op op{Kind::Steps, 0};
  op.count = 1;
  op.dt = dt;
  ops_.push_back(op);
}

void WorldLog::open(const PhysicsWorld& world) {
  *this = WorldLog{};
  start_digest_ = worldDigest(world);
  bodies_ = world.bodyCount();
  robots_ = world.robotCount();
}

void WorldLog::close(const PhysicsWorld& world) { end_digest_ = worldDigest(world); }

Status WorldLog::replay(PhysicsWorld& world, long long from, long long to,
                        const std::function<void(long long)>& after_step) const {
  if (to < 0 || to > steps_) to = steps_;
  if (world.bodyCount() != bodies_)
    return Error{"world log: the world has " + std::to_string(world.bodyCount()) + " bodies, the recorded one had " +
                 std::to_string(bodies_)};
  if (world.robotCount() != robots_)
    return Error{"world log: the world has " + std::to_string(world.robotCount()) + " robots, the recorded one had " +
                 std::to_string(robots_)};
  if (from == 0 && worldDigest(world) != start_digest_)
    return Error{"world log: the world's state differs from the recorded world's at the start"};
  long long step = 0;  // index of the next recorded step
  for (const Op& op : ops_) {
    if (op.kind == Kind::Steps) {
      const long long end = step + op.count;
      for (long long k = std::max(step, from); k < std::min(end, to); ++k) {
        world.step(op.dt);
        if (after_step) after_step(k);
      }
      step = end;
      if (step >= to && to < steps_) break;
      continue;
    }
    if (step < from) continue;  // a change before a step that is not replayed
    switch (op.kind) {
      case Kind::JointPositions:
      case Kind::VelocityTargets: {
        const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(values_.data() + op.first, op.size);
        if (op.kind == Kind::JointPositions) world.setJointPositions(world.robotAt(op.id), v);
        else world.setJointVelocityTargets(world.robotAt(op.id), v);
        break;
      }
      case Kind::BodyVelocity:
        world.setBodyVelocity(world.bodyAt(op.id), Eigen::Vector3d(values_.data() + op.first), Eigen::Vector3d(values_.data() + op.first + 3));
        break;
      case Kind::Freeze: world.freezeBody(world.bodyAt(op.id)); break;
      case Kind::Thaw: world.thawBody(world.bodyAt(op.id)); break;
      case Kind::Remove: world.removeBody(world.bodyAt(op.id)); break;
      case Kind::Steps: break;
    }
  }
  return {};
}

std::string worldDigest(const PhysicsWorld& world) {
  Sha256 h;
  auto add = [&h](const double* v, std::size_t n) { h.update(std::string_view(reinterpret_cast<const char*>(v), n * sizeof(double))); };
  const double t = world.time();
  add(&t, 1);
  for (int i = 0; i < world.bodyCount(); ++i) {
    const BodyId b = world.bodyAt(i);
    const Eigen::Isometry3d T = world.bodyPose(b);
    const Eigen::Vector3d v = world.bodyVelocity(b), w = world.bodyAngularVelocity(b);
    const double flags[2] = {world.bodyInWorld(b) ? 1.0 : 0.0, world.bodyFrozen(b) ? 1.0 : 0.0};
    add(T.matrix().data(), 16);
    add(v.data(), 3);
    add(w.data(), 3);
    add(flags, 2);
  }
  for (int i = 0; i < world.robotCount(); ++i) {
    const RobotId r = world.robotAt(i);
    const Eigen::VectorXd q = world.jointPositions(r), qd = world.jointVelocities(r);
    add(q.data(), static_cast<std::size_t>(q.size()));
    add(qd.data(), static_cast<std::size_t>(qd.size()));
  }
  return h.hexDigest();
}

}  // namespace feedsim
