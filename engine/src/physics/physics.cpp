// PhysicsWorld (physics.hpp): the world, its static and dynamic bodies, stepping and contacts;
// its robots are in physics_robots.cpp.
#include "physics/world_impl.hpp"

#include "feedsim/kinematics.hpp"
#include "feedsim/world_log.hpp"

namespace feedsim {

PhysicsWorld::PhysicsWorld(const PhysicsDef& def) : impl_(std::make_unique<Impl>(def)) {}
PhysicsWorld::~PhysicsWorld() {
  if (impl_->log) impl_->log->close(*this);
}

BodyId PhysicsWorld::addDynamicSphere(const std::string& name, double radius, double mass, const Eigen::Vector3d& p) {
  SphereDef d;
  d.radius = radius;
  d.mass = mass;
  d.sleep_linear = 0.8;  // Bullet's defaults
  d.sleep_angular = 1.0;
  return addDynamicSphere(name, d, p);
}

BodyId PhysicsWorld::addDynamicSphere(const std::string& name, const SphereDef& d, const Eigen::Vector3d& p) {
  btCollisionShape* shape = impl_->sphereShape(d.radius);
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(d.mass, inertia);
  btTransform T = btTransform::getIdentity();
  T.setOrigin(bt(p));
  btRigidBody::btRigidBodyConstructionInfo info(d.mass, nullptr, shape, inertia);
  info.m_startWorldTransform = T;
  info.m_friction = d.friction;
  info.m_rollingFriction = d.rolling_friction;
  info.m_spinningFriction = d.spinning_friction;
  info.m_restitution = d.restitution;
  info.m_linearSleepingThreshold = d.sleep_linear;
  info.m_angularSleepingThreshold = d.sleep_angular;
  auto body = std::make_unique<btRigidBody>(info);
  // A sphere's inertia is the same about every axis, so its gyroscopic torque w x Iw is zero:
  // Bullet's implicit gyroscopic step (on by default) would only add rounding.
  body->setFlags(body->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  if (!d.contact_group.empty() && !d.proxy_links.empty()) {  // before the first of the group: its ids stay contiguous
    impl_->addProxies(impl_->group(d.contact_group)->second, d.proxy_links);
  }
  if (d.spinning_friction > 0.0)  // physics::contactMaterial
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  return BodyId(impl_->addBody(name, std::move(body), false, d.contact_group, d.cohesion_n, d.cohesive_links), impl_->stamp);
}

void PhysicsWorld::removeBody(BodyId body) {
  const size_t i = impl_->index(body, "removeBody");
  if (impl_->log) impl_->log->remove(body.index());
  btCollisionObject* o = impl_->bodies[i].get();
  if (!impl_->in_world[i]) return;
  if (auto* rb = btRigidBody::upcast(o)) impl_->world.removeRigidBody(rb);
  else impl_->world.removeCollisionObject(o);
  impl_->in_world[i] = false;
}

bool PhysicsWorld::bodyInWorld(BodyId body) const { return impl_->in_world[impl_->index(body, "bodyInWorld")]; }

Eigen::Vector3d PhysicsWorld::bodyVelocity(BodyId body) const {
  const auto* rb = btRigidBody::upcast(impl_->bodies[impl_->index(body, "bodyVelocity")].get());
  if (!rb) return Eigen::Vector3d::Zero();
  const btVector3& v = rb->getLinearVelocity();
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

Eigen::Vector3d PhysicsWorld::bodyAngularVelocity(BodyId body) const {
  const auto* rb = btRigidBody::upcast(impl_->bodies[impl_->index(body, "bodyAngularVelocity")].get());
  if (!rb) return Eigen::Vector3d::Zero();
  const btVector3& w = rb->getAngularVelocity();
  return Eigen::Vector3d(w.x(), w.y(), w.z());
}

void PhysicsWorld::setBodyVelocity(BodyId body, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  const size_t i = impl_->index(body, "setBodyVelocity");
  if (impl_->log) impl_->log->bodyVelocity(body.index(), v, w);
  auto* rb = btRigidBody::upcast(impl_->bodies[i].get());
  if (!rb || !impl_->in_world[i] || impl_->frozen[i] || rb->isStaticObject()) return;
  rb->setLinearVelocity(bt(v));
  rb->setAngularVelocity(bt(w));
  rb->activate(true);
}

void PhysicsWorld::freezeBody(BodyId body) {
  const size_t i = impl_->index(body, "freezeBody");
  if (impl_->log) impl_->log->freeze(body.index());
  auto* rb = btRigidBody::upcast(impl_->bodies[i].get());
  if (!rb || !impl_->in_world[i] || impl_->frozen[i]) return;
  impl_->frozen[i] = true;
  impl_->frozen_mass[i] = 1.0 / rb->getInvMass();
  physics::freezeInPlace(*rb, impl_->world, impl_->broadphase);
}

void PhysicsWorld::thawBody(BodyId body) {
  const size_t i = impl_->index(body, "thawBody");
  if (impl_->log) impl_->log->thaw(body.index());
  auto* rb = btRigidBody::upcast(impl_->bodies[i].get());
  if (!rb || !impl_->in_world[i] || !impl_->frozen[i]) return;
  impl_->frozen[i] = false;
  physics::thawInPlace(*rb, impl_->frozen_mass[i], impl_->world, impl_->broadphase);
}

bool PhysicsWorld::bodyFrozen(BodyId body) const { return impl_->frozen[impl_->index(body, "bodyFrozen")]; }

std::vector<std::pair<BodyId, std::string>> PhysicsWorld::groupContacts(const std::string& group) const {
  std::vector<std::pair<BodyId, std::string>> out;
  const auto g = impl_->groups.find(group);
  if (g == impl_->groups.end()) return out;
  for (const btPersistentManifold* m : impl_->dispatcher.crossGroupManifolds()) {  // a member and a non-member
    const bool in0 = m->getBody0()->getUserIndex2() == g->second, in1 = m->getBody1()->getUserIndex2() == g->second;
    if (in0 == in1) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      if (p.getDistance() >= 1e-4) continue;
      const btCollisionObject* member = in0 ? m->getBody0() : m->getBody1();
      const btCollisionObject* other = in0 ? m->getBody1() : m->getBody0();
      out.emplace_back(BodyId(member->getUserIndex(), impl_->stamp), impl_->nameOf(other, in0 ? p.m_index1 : p.m_index0));
      break;
    }
  }
  return out;
}


Eigen::Isometry3d PhysicsWorld::bodyPose(BodyId body) const {
  return fromBt(impl_->bodies[impl_->index(body, "bodyPose")]->getWorldTransform());
}

Eigen::Vector3d PhysicsWorld::bodyPosition(BodyId body) const {
  const btVector3& p = impl_->bodies[impl_->index(body, "bodyPosition")]->getWorldTransform().getOrigin();
  return Eigen::Vector3d(p.x(), p.y(), p.z());
}

const std::string& PhysicsWorld::bodyName(BodyId body) const { return impl_->body_names[impl_->index(body, "bodyName")]; }

BodyId PhysicsWorld::addStaticMesh(const std::string& name, const geom::TriMesh& mesh, const Eigen::Isometry3d& T) {
  auto obj = std::make_unique<btCollisionObject>();
  obj->setCollisionShape(physics::makeStaticMeshShape(mesh, impl_->def.collision_margin, impl_->shapes));
  obj->setWorldTransform(toBt(T));
  return BodyId(impl_->addBody(name, std::move(obj), true), impl_->stamp);
}

BodyId PhysicsWorld::addStaticBox(const std::string& name, const Eigen::Vector3d& size, const Eigen::Isometry3d& T) {
  auto obj = std::make_unique<btCollisionObject>();
  auto* shape = impl_->shapes.keep(new btBoxShape(bt(size / 2)));
  shape->setMargin(physics::marginInside(bt(size / 2), impl_->def.collision_margin));
  obj->setCollisionShape(shape);
  obj->setWorldTransform(toBt(T));
  return BodyId(impl_->addBody(name, std::move(obj), true), impl_->stamp);
}

BodyId PhysicsWorld::addStaticCylinder(const std::string& name, double radius, double height, const Eigen::Isometry3d& T) {
  auto obj = std::make_unique<btCollisionObject>();
  auto* shape = impl_->shapes.keep(new btCylinderShapeZ(btVector3(radius, radius, height / 2)));
  shape->setMargin(physics::marginInside(btVector3(radius, radius, height / 2), impl_->def.collision_margin));
  obj->setCollisionShape(shape);
  obj->setWorldTransform(toBt(T));
  return BodyId(impl_->addBody(name, std::move(obj), true), impl_->stamp);
}

void PhysicsWorld::setLog(WorldLog* log) {
  if (impl_->log) impl_->log->close(*this);
  impl_->log = log;
  if (log) log->open(*this);
}

int PhysicsWorld::staticBodyCount() const { return impl_->static_count; }
int PhysicsWorld::bodyCount() const { return static_cast<int>(impl_->bodies.size()); }

BodyId PhysicsWorld::bodyAt(int index) const {
  const BodyId id(index, impl_->stamp);
  impl_->index(id, "bodyAt");
  return id;
}

BodyId PhysicsWorld::addStaticMesh(const std::string& name, const std::vector<geom::TriMesh>& regions,
                                const Eigen::Isometry3d& T) {
  geom::TriMesh all;
  all.name = name;
  std::vector<std::pair<int, std::string>> ends;
  for (const geom::TriMesh& r : regions) {
    geom::append(all, r);
    ends.emplace_back(static_cast<int>(all.triangles.size()), r.name.empty() || r.name == name ? name : name + "/" + r.name);
  }
  const BodyId id = addStaticMesh(name, all, T);
  impl_->body_regions[static_cast<size_t>(id.index())] = std::move(ends);
  return id;
}

const std::vector<Contact>& PhysicsWorld::contacts() const {
  if (impl_->last_scan) return *impl_->last_scan;  // the tracker's scan: no copy on the step watch's path
  std::vector<Contact>& now = impl_->untracked_scan;
  now = impl_->scan();
  now.erase(std::remove_if(now.begin(), now.end(), [](const Contact& c) { return !physics::touching(c); }), now.end());
  return now;
}

void PhysicsWorld::trackContacts(bool on) {
  impl_->tracking = on;
  impl_->last_scan.reset();
}
const std::vector<ContactEvent>& PhysicsWorld::contactEvents() const { return impl_->tracker.events(); }
std::vector<ContactPairSummary> PhysicsWorld::contactSummaries() const { return impl_->tracker.summaries(); }
double PhysicsWorld::time() const { return impl_->time; }

void PhysicsWorld::step(double dt) {
  if (impl_->log) impl_->log->step(dt);
  for (size_t ri = 0; ri < impl_->robots.size(); ++ri) {
    Impl::Robot& r = impl_->robots[ri];
    for (size_t k = 0; k < r.motors.size(); ++k) r.motors[k]->setMaxAppliedImpulse(r.motor_force[k] * dt);  // impulse per step
    if (!impl_->def.gravity_compensation) continue;
    forwardKinematics(*r.model, jointPositions(RobotId(static_cast<int>(ri), impl_->stamp)), r.kin);
    const Eigen::VectorXd tau = gravityTorques(*r.model, r.kin, r.T_world_root.linear().transpose() * impl_->def.gravity);
    for (size_t k = 0; k < r.q_link.size(); ++k) r.body->addJointTorque(r.q_link[k], tau[static_cast<Eigen::Index>(k)]);
  }
  impl_->applyCohesion();
  impl_->world.stepSimulation(dt, 0, dt);
  impl_->world.followRiders();
  impl_->time += dt;
  impl_->last_dt = dt;
  if (impl_->tracking)  // one scan serves the tracker and contacts() until the next step
    impl_->last_scan = impl_->tracker.update(impl_->scan(), impl_->time, dt);
  if (!impl_->sensors.empty()) impl_->senseWrenches(dt);
}

std::vector<Contact> PhysicsWorld::takeContactPeaks() { return impl_->tracker.takePeaks(); }

void PhysicsWorld::setContactCompliance(BodyId body, double stiffness, double damping) {
  // Bullet combines the two sides' stiffness in series (the rigid side's is huge) and adds the
  // dampings; the solver turns them into the contact rows' ERP and CFM.
  impl_->bodies[impl_->index(body, "setContactCompliance")]->setContactStiffnessAndDamping(stiffness, damping);
}

Status PhysicsWorld::setSoftContacts(RobotId robot, const std::vector<std::string>& links, const std::vector<BodyId>& surfaces,
                                     double stiffness, double damping) {
  if (!(stiffness > 0.0) || !(damping >= 0.0)) return Error{"setSoftContacts: stiffness must be > 0 and damping >= 0"};
  Impl::Robot& r = impl_->robot(robot, "setSoftContacts");
  auto soft = std::make_unique<physics::SoftContact>();
  soft->stiffness = stiffness;
  soft->damping = damping;
  for (BodyId b : surfaces) soft->surfaces.push_back(impl_->bodies[impl_->index(b, "setSoftContacts")].get());
  for (const std::string& name : links) {
    const int l = r.model->linkIndex(name);
    if (l <= 0) return Error{"setSoftContacts: the arm has no link '" + name + "'"};
    btMultiBodyLinkCollider* c = r.colliderOf(l);
    if (!c) continue;  // no collision geometry: it touches nothing
    c->setUserPointer(soft.get());  // physics::pairCompliance
  }
  r.soft.push_back(std::move(soft));
  return {};
}

}  // namespace feedsim
