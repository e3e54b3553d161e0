// PhysicsWorld's articulations (physics.hpp): robots as fixed-base btMultiBody, their joints,
// link poses and shapes, and their wrist sensors.
#include "physics/world_impl.hpp"

namespace feedsim {

using physics::btQuat;

namespace {

// One value per q index of robot `r`, read from its Bullet joint (getJointPos, getJointVel).
template <typename Robot>
Eigen::VectorXd perQ(const Robot& r, btScalar (btMultiBody::*get)(int) const) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(r.model->nq);
  for (std::size_t k = 0; k < r.q_link.size(); ++k) v[static_cast<Eigen::Index>(k)] = (r.body.get()->*get)(r.q_link[k]);
  return v;
}

}  // namespace

Result<RobotId> PhysicsWorld::addRobot(const RobotModel& m, const Eigen::Isometry3d& T_world_root) {
  if (m.links.empty()) return Error{"addRobot: model '" + m.name + "' has no links"};
  Impl::Robot r;
  r.model = &m;
  auto layout = physics::linkLayout(m, impl_->def.merge_fixed_links);
  if (!layout) return Error{"addRobot: model '" + m.name + "': " + layout.error().message};
  r.layout = std::move(layout.value());
  const physics::LinkLayout& L = r.layout;
  const int n = L.btLinks();

  r.body = physics::buildMultiBody(m, L, T_world_root);
  r.body->setHasSelfCollision(false);
  impl_->world.addMultiBody(r.body.get());

  // One collider per URDF link with geometry, on its body's Bullet link; the first of a body is
  // the one Bullet moves, the others ride on it (rider_collider.hpp). A collider's user index is
  // its URDF link (contact names, wrenches).
  r.link_collider.assign(m.links.size(), nullptr);
  std::vector<btMultiBodyLinkCollider*> body_collider(m.links.size(), nullptr);
  for (size_t i = 0; i < m.links.size(); ++i) {
    btCollisionShape* shape = impl_->linkShape(m, m.links[i], L.T_com_link[i], r.info);
    if (!shape) continue;
    const int b = L.bt_link[i];
    auto col = std::make_unique<btMultiBodyLinkCollider>(r.body.get(), b);
    col->setCollisionShape(shape);
    col->setUserIndex(static_cast<int>(i));
    impl_->world.addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    btMultiBodyLinkCollider*& own = body_collider[static_cast<size_t>(L.body_of[i])];
    if (!own) {
      own = col.get();
      if (b < 0) r.body->setBaseCollider(col.get());
      else r.body->getLink(b).m_collider = col.get();
    } else {
      impl_->world.addRider(*col, *own);
    }
    r.link_collider[i] = col.get();
    r.colliders.push_back(std::move(col));
  }
  const int links = static_cast<int>(m.links.size()) - 1;
  for (int i = 1; i <= links; ++i) {
    const Joint& j = m.joints[static_cast<size_t>(m.links[static_cast<size_t>(i)].parent_joint)];
    if (!j.limited || j.type == JointType::Fixed) continue;
    auto c = std::make_unique<btMultiBodyJointLimitConstraint>(r.body.get(), L.bt_link[static_cast<size_t>(i)], j.lower, j.upper);
    impl_->world.addMultiBodyConstraint(c.get());
    r.limits.push_back(std::move(c));
  }
  r.motors.resize(static_cast<size_t>(m.nq));
  r.motor_force.resize(static_cast<size_t>(m.nq));
  r.velocity_limit.resize(static_cast<size_t>(m.nq));
  for (int i = 1; i <= links; ++i) {
    const Joint& j = m.joints[static_cast<size_t>(m.links[static_cast<size_t>(i)].parent_joint)];
    if (j.q_index < 0) continue;
    auto motor = std::make_unique<physics::JointMotor>(r.body.get(), L.bt_link[static_cast<size_t>(i)], 0.0, 0.0);
    impl_->world.addMultiBodyConstraint(motor.get());
    r.motor_force[static_cast<size_t>(j.q_index)] = j.effort > 0.0 ? j.effort : 100.0;
    r.velocity_limit[static_cast<size_t>(j.q_index)] = j.velocity;
    r.motors[static_cast<size_t>(j.q_index)] = std::move(motor);
    r.q_link.resize(static_cast<size_t>(m.nq));
    r.q_link[static_cast<size_t>(j.q_index)] = L.bt_link[static_cast<size_t>(i)];
  }
  r.info.bullet_links = n;
  r.T_world_root = T_world_root;
  impl_->updatePoses(r);
  impl_->robots.push_back(std::move(r));
  return RobotId(static_cast<int>(impl_->robots.size()) - 1, impl_->stamp);
}

const RobotBuildInfo& PhysicsWorld::robotInfo(RobotId robot) const { return impl_->robot(robot, "robotInfo").info; }

void PhysicsWorld::setJointPositions(RobotId robot, const Eigen::VectorXd& q) {
  Impl::Robot& r = impl_->robot(robot, "setJointPositions");
  if (impl_->log) impl_->log->jointPositions(robot.index(), q);
  const RobotModel& m = *r.model;
  for (size_t i = 1; i < m.links.size(); ++i) {
    const Joint& j = m.joints[static_cast<size_t>(m.links[i].parent_joint)];
    if (j.q_index < 0) continue;
    r.body->setJointPos(r.layout.bt_link[i], q[j.q_index]);
    r.body->setJointVel(r.layout.bt_link[i], 0.0);
  }
  impl_->updatePoses(r);
  for (const auto& p : impl_->proxies.list())  // the proxies where their links now are
    if (p.robot == robot.index()) physics::syncProxy(*p.rigid, *r.colliderOf(p.link), p.offset);
}

Eigen::VectorXd PhysicsWorld::jointPositions(RobotId robot) const {
  return perQ(impl_->robot(robot, "jointPositions"), &btMultiBody::getJointPos);
}

Eigen::Isometry3d PhysicsWorld::linkPose(RobotId robot, int link) const {
  return impl_->linkPoseOf(static_cast<int>(impl_->index(robot, "linkPose")), link);
}

void PhysicsWorld::setJointVelocityTargets(RobotId robot, const Eigen::VectorXd& qd) {
  Impl::Robot& r = impl_->robot(robot, "setJointVelocityTargets");
  if (impl_->log) impl_->log->velocityTargets(robot.index(), qd);
  for (size_t k = 0; k < r.motors.size(); ++k) {
    double v = qd[static_cast<Eigen::Index>(k)];
    if (const double lim = r.velocity_limit[k]; lim > 0.0) v = std::clamp(v, -lim, lim);
    r.motors[k]->setVelocityTarget(v);
  }
}

Eigen::VectorXd PhysicsWorld::jointVelocities(RobotId robot) const {
  return perQ(impl_->robot(robot, "jointVelocities"), &btMultiBody::getJointVel);
}

bool PhysicsWorld::linkAabb(RobotId robot, int link, Eigen::Vector3d& min, Eigen::Vector3d& max) const {
  const Impl::Robot& r = impl_->robot(robot, "linkAabb");
  const btMultiBodyLinkCollider* col = r.colliderOf(link);
  if (!col) return false;
  // The union of the children's boxes: the same whichever Bullet body (and so frame) carries the
  // link (the compound's own box is its local box turned, so it would depend on that frame).
  const auto* compound = static_cast<const btCompoundShape*>(col->getCollisionShape());
  btVector3 lo(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT), hi = -lo;
  for (int i = 0; i < compound->getNumChildShapes(); ++i) {
    btVector3 a, b;
    compound->getChildShape(i)->getAabb(col->getWorldTransform() * compound->getChildTransform(i), a, b);
    lo.setMin(a);
    hi.setMax(b);
  }
  min = Eigen::Vector3d(lo.x(), lo.y(), lo.z());
  max = Eigen::Vector3d(hi.x(), hi.y(), hi.z());
  return true;
}

std::vector<std::pair<Eigen::Isometry3d, Eigen::Vector3d>> PhysicsWorld::linkBoxes(RobotId robot, int link) const {
  std::vector<std::pair<Eigen::Isometry3d, Eigen::Vector3d>> out;
  const Impl::Robot& r = impl_->robot(robot, "linkBoxes");
  const btMultiBodyLinkCollider* col = r.colliderOf(link);
  if (!col) return out;
  const auto* compound = static_cast<const btCompoundShape*>(col->getCollisionShape());
  for (int i = 0; i < compound->getNumChildShapes(); ++i) {
    btVector3 lo, hi;
    compound->getChildShape(i)->getAabb(btTransform::getIdentity(), lo, hi);
    const btVector3 c = (lo + hi) / 2, h = (hi - lo) / 2;
    btTransform T_child = compound->getChildTransform(i);
    T_child.setOrigin(T_child * c);
    out.emplace_back(fromBt(col->getWorldTransform() * T_child), Eigen::Vector3d(h.x(), h.y(), h.z()));
  }
  return out;
}

int PhysicsWorld::robotCount() const { return static_cast<int>(impl_->robots.size()); }

RobotId PhysicsWorld::robotAt(int index) const {
  const RobotId id(index, impl_->stamp);
  impl_->index(id, "robotAt");
  return id;
}

void PhysicsWorld::addWrenchSensor(RobotId robot, int frame, const std::vector<int>& links) {
  const int ri = static_cast<int>(impl_->index(robot, "addWrenchSensor"));
  std::vector<bool> sensed(impl_->robots[static_cast<size_t>(ri)].model->links.size(), false);
  for (int l : links)
    if (l > 0 && static_cast<size_t>(l) < sensed.size()) sensed[static_cast<size_t>(l)] = true;  // the root is fixed: never sensed
  impl_->sensors.insert_or_assign(ri, physics::WrenchSensor(frame, std::move(sensed)));
}

Wrench PhysicsWorld::sensedWrench(RobotId robot) const {
  const auto it = impl_->sensors.find(static_cast<int>(impl_->index(robot, "sensedWrench")));
  if (it == impl_->sensors.end()) return {};
  const auto [f, tau] = it->second.reading(std::max(impl_->def.sensor_period_s, impl_->last_dt));
  const Eigen::Matrix3d R = linkPose(robot, it->second.frame()).linear();
  return {R.transpose() * f, R.transpose() * tau};
}

}  // namespace feedsim
