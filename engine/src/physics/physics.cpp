// PhysicsWorld: robots as btMultiBody, static bodies, stepping.
#include "feedsim/physics.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <set>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "physics/contact_material.hpp"
#include "physics/contact_tracker.hpp"
#include "physics/link_proxy.hpp"
#include "physics/wrench_sensor.hpp"
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>

#include "feedsim/kinematics.hpp"
#include "feedsim/world_log.hpp"
#include "physics/shapes.hpp"

namespace feedsim {

using physics::fromBt;
using physics::toBt;

namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

btQuaternion btQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// Bullet places each link frame at the centre of mass along the principal axes of inertia:
// T_link_com (in the URDF link frame) and the principal moments.
struct ComFrame {
  Eigen::Isometry3d T_link_com = Eigen::Isometry3d::Identity();
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
};

ComFrame comFrame(const Inertial& in) {
  ComFrame f;
  if (in.mass <= 0.0) return f;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(in.inertia);
  Eigen::Matrix3d R = es.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  f.T_link_com = in.T_link_inertial;
  f.T_link_com.linear() = in.T_link_inertial.linear() * R;
  f.moments = es.eigenvalues().cwiseMax(0.0);
  return f;
}

// Bullet's pools of contact manifolds and collision algorithms, each one block per world: sized
// for the contacts expected, so that a meal's thousands of particle contacts are not each a heap
// allocation (beyond a pool, Bullet allocates them one by one, and fragments the heap: the soak,
// docs/reliability.md §4).
btDefaultCollisionConstructionInfo poolInfo(const PhysicsDef& d) {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = std::max(d.contact_pool_size, 1);
  info.m_defaultMaxCollisionAlgorithmPoolSize = std::max(d.contact_pool_size, 1);
  return info;
}

}  // namespace

struct PhysicsWorld::Impl {
  PhysicsDef def;
  btDefaultCollisionConfiguration config{poolInfo(def)};
  btCollisionDispatcher dispatcher{&config};
  // Sweep and prune over ±5 m: btDbvtBroadphase pads its leaves with a fixed 5 cm margin, so
  // millimetre food particles would pair with every particle within ~10 cm (docs/conventions.md §7).
  bt32BitAxisSweep3 broadphase{btVector3(-5, -5, -5), btVector3(5, 5, 5), 65536};
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  physics::ShapeStore shapes;

  struct Robot {
    const RobotModel* model = nullptr;
    std::unique_ptr<btMultiBody> body;
    std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
    std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
    std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;  // per q index
    std::vector<double> motor_force;                              // max force per q index (N m or N)
    std::vector<double> velocity_limit;                           // per q index (rad/s or m/s), 0 = none
    std::vector<ComFrame> com;  // per URDF link
    std::vector<int> q_link;    // Bullet link index per q index
    Eigen::Isometry3d T_world_root = Eigen::Isometry3d::Identity();
    KinematicsData kin;         // scratch for gravity compensation
    RobotBuildInfo info;
  };
  std::vector<Robot> robots;
  std::vector<std::unique_ptr<btCollisionObject>> bodies;  // static and dynamic, by body id
  std::deque<std::string> body_names;  // by body id (a deque: references stay valid as it grows)
  std::vector<bool> in_world;  // by body id: false once removed
  std::vector<bool> frozen;    // by body id: freezeBody()
  std::vector<double> frozen_mass;  // by body id: the mass to give back on thawBody() (kg)
  std::map<double, btCollisionShape*> spheres;  // one shape per radius, shared

  btCollisionShape* sphereShape(double radius) {
    auto [it, fresh] = spheres.try_emplace(radius, nullptr);
    if (fresh) it->second = shapes.keep(new btSphereShape(radius));
    return it->second;
  }
  // Region bodies: per body id, the triangle index each region ends at and its contact name
  // ("plate/floor"; a region named as its body is the body itself).
  std::vector<std::vector<std::pair<int, std::string>>> body_regions;
  // By body id: the name contacts give it, the body's own or its contact group's. The members
  // of a group share the group's one string, so a contact scan sees one name, not one per body.
  std::vector<const std::string*> contact_names;
  std::map<std::string, int> groups;       // contact group -> user index 2 (1, 2, ...)
  std::map<int, double> cohesion;          // user index 2 -> cohesion force (N), when > 0

  std::map<int, std::set<std::string>> cohesive_links;  // user index 2 -> link names its bodies stick to
  bool cohesiveLink(int group, const btCollisionObject* o) const {
    if (!btMultiBodyLinkCollider::upcast(o) && !physics::isProxy(o)) return false;
    const auto it = cohesive_links.find(group);
    return it != cohesive_links.end() && it->second.count(nameOf(o, -1)) > 0;
  }

  // Pulls touching cohesive bodies together (SphereDef::cohesion_n), from the last step's manifolds.
  void applyCohesion() {
    if (cohesion.empty()) return;
    for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
      btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
      const int g0 = m->getBody0()->getUserIndex2(), g1 = m->getBody1()->getUserIndex2();
      const auto c0 = g0 > 0 ? cohesion.find(g0) : cohesion.end(), c1 = g1 > 0 ? cohesion.find(g1) : cohesion.end();
      double f = 0.0;
      if (c0 != cohesion.end() && c0 == c1) f = c0->second;  // within one cohesive group
      else if (c0 != cohesion.end() && g1 <= 0 && cohesiveLink(g0, m->getBody1())) f = c0->second;
      else if (c1 != cohesion.end() && g0 <= 0 && cohesiveLink(g1, m->getBody0())) f = c1->second;
      if (f <= 0.0) continue;
      for (int k = 0; k < m->getNumContacts(); ++k) {
        const btManifoldPoint& p = m->getContactPoint(k);
        if (p.getDistance() >= 1e-4) continue;
        const btVector3 pull = p.m_normalWorldOnB * f;  // the normal points from body 1 to body 0
        if (auto* a = btRigidBody::upcast(const_cast<btCollisionObject*>(m->getBody0())); a && a->getInvMass() > 0) {
          a->applyCentralForce(-pull);
          a->activate();
        }
        if (auto* b = btRigidBody::upcast(const_cast<btCollisionObject*>(m->getBody1())); b && b->getInvMass() > 0) {
          b->applyCentralForce(pull);
          b->activate();
        }
        break;  // one pull per pair
      }
    }
  }
  int static_count = 0;
  double time = 0.0;       // sum of the steps' dt (s)
  double last_dt = 0.0;    // the last step's dt (s)
  bool tracking = false;   // contacts tracked after every step
  physics::ContactTracker tracker{def.sensor_period_s};
  physics::LinkProxies proxies;  // of links, for contact groups (link_proxy.hpp)

  // Proxies of `links` (URDF names) on every robot for contact group `group`, once per group.
  void addProxies(int group, const std::vector<std::string>& links) {
    if (!proxies.claim(group)) return;
    if (proxies.empty()) world.getPairCache()->setOverlapFilterCallback(&proxies.filter());
    for (size_t ri = 0; ri < robots.size(); ++ri)
      for (const std::string& name : links) {
        const int l = robots[ri].model->linkIndex(name);
        if (l <= 0 || !robots[ri].body->getLink(l - 1).m_collider) continue;
        physics::LinkProxy lp = physics::makeLinkProxy(*robots[ri].body->getLink(l - 1).m_collider, group);
        btRigidBody* rigid = lp.body.get();
        const int id = addBody(name, std::move(lp.body), false);
        world.addMultiBodyConstraint(lp.weld.get());
        proxies.add({static_cast<int>(ri), l, id, rigid, std::move(lp.weld)});
      }
  }
  // The URDF link of robot `ri` a collision object stands for (a link collider, or a link's
  // proxy), or -1.
  int linkOf(int ri, const btCollisionObject* o) const {
    if (const auto* c = btMultiBodyLinkCollider::upcast(o))
      return c->m_multiBody == robots[static_cast<size_t>(ri)].body.get() ? c->m_link + 1 : -1;
    return physics::isProxy(o) ? proxies.linkOf(ri, o->getUserIndex()) : -1;
  }

  // Pose of a URDF link frame in the world, from the multibody's cached link transforms.
  Eigen::Isometry3d linkPoseOf(int robot, int link) const {
    const Robot& r = robots[static_cast<size_t>(robot)];
    const btTransform T_world_com = link == 0 ? r.body->getBaseWorldTransform() : r.body->getLink(link - 1).m_cachedWorldTransform;
    return fromBt(T_world_com) * r.com[static_cast<size_t>(link)].T_link_com.inverse();
  }

  std::map<int, physics::WrenchSensor> sensors;  // by robot id (addWrenchSensor)

  void senseWrenches(double dt) {
    for (auto& [ri, w] : sensors)
      w.sense(dispatcher, [this, ri = ri](const btCollisionObject* o) { return linkOf(ri, o); }, linkPoseOf(ri, w.frame()).translation(),
              time, dt, def.sensor_period_s);
  }
  std::optional<std::vector<Contact>> last_scan;  // the tracked step's contacts (dropped when tracking is switched)
  std::vector<Contact> untracked_scan;            // contacts() without tracking: its last answer
  WorldLog* log = nullptr;  // setLog(): changes and steps are recorded there

  // A contact side's name (contacts.hpp): link, body (or its contact group), or body/region by
  // triangle index.
  const std::string& nameOf(const btCollisionObject* o, int triangle) const {
    static const std::string unknown = "?";
    if (const btMultiBodyLinkCollider* col = btMultiBodyLinkCollider::upcast(o)) {
      for (const Robot& r : robots)
        if (r.body.get() == col->m_multiBody) return r.model->links[static_cast<size_t>(col->m_link + 1)].name;
      return unknown;
    }
    const int id = o->getUserIndex();  // the body id (addBody)
    if (id < 0 || static_cast<size_t>(id) >= bodies.size() || bodies[static_cast<size_t>(id)].get() != o) return unknown;
    const size_t i = static_cast<size_t>(id);
    for (const auto& [end, region] : body_regions[i])
      if (triangle < end) return region;
    return *contact_names[i];
  }
  std::vector<Contact> scan() {
    return physics::scanContacts(dispatcher, [this](const btCollisionObject* o, int tri) -> const std::string& { return nameOf(o, tri); },
                                 last_dt);
  }

  // The contact group named `group`: its entry (name -> user index 2: 1, 2, ...), made on first use.
  std::map<std::string, int>::iterator group(const std::string& name) {
    return groups.try_emplace(name, static_cast<int>(groups.size()) + 1).first;
  }

  int addBody(const std::string& name, std::unique_ptr<btCollisionObject> obj, bool is_static,
              const std::string& group = "", double cohesion_n = 0.0, const std::vector<std::string>& links = {}) {
    const std::string* contact_name = nullptr;  // set below for a body outside any group
    if (!group.empty()) {
      const auto g = this->group(group);
      obj->setUserIndex2(g->second);
      contact_name = &g->first;
      if (cohesion_n > 0.0) cohesion[g->second] = cohesion_n;
      for (const std::string& l : links) cohesive_links[g->second].insert(l);
    }
    if (is_static) {
      obj->setCollisionFlags(obj->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      world.addCollisionObject(obj.get(), btBroadphaseProxy::StaticFilter,
                               btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
      ++static_count;
    } else {
      world.addRigidBody(static_cast<btRigidBody*>(obj.get()));
    }
    obj->setUserIndex(static_cast<int>(bodies.size()));
    bodies.push_back(std::move(obj));
    body_names.push_back(name);
    contact_names.push_back(contact_name ? contact_name : &body_names.back());
    in_world.push_back(true);
    frozen.push_back(false);
    frozen_mass.push_back(0.0);
    body_regions.emplace_back();
    return static_cast<int>(bodies.size()) - 1;
  }

  explicit Impl(const PhysicsDef& d) : def(d) {
    // Bullet's contact breaking threshold is one process-wide value: it widens every AABB and,
    // with the dispatcher's relative flag off, is each manifold's breaking (and speculative
    // contact) distance. 2 mm instead of 2 cm, which is tuned for metre-sized bodies.
    gContactBreakingThreshold = d.contact_breaking_threshold;
    dispatcher.setDispatcherFlags(dispatcher.getDispatcherFlags() &
                                  ~btCollisionDispatcher::CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD);
    gContactAddedCallback = physics::noSpinningAgainstLinks;  // for bodies with CF_CUSTOM_MATERIAL_CALLBACK
    world.setGravity(bt(d.gravity));
    world.getSolverInfo().m_numIterations = d.solver_iterations;
    world.setForceUpdateAllAabbs(false);  // static bodies never move: only active bodies' AABBs are updated
  }

  ~Impl() {
    for (const auto& p : proxies.list()) world.removeMultiBodyConstraint(p.weld.get());
    for (auto& r : robots) {
      for (auto& c : r.limits) world.removeMultiBodyConstraint(c.get());
      for (auto& c : r.motors) world.removeMultiBodyConstraint(c.get());
      for (auto& c : r.colliders) world.removeCollisionObject(c.get());
      world.removeMultiBody(r.body.get());
    }
    for (size_t i = 0; i < bodies.size(); ++i) {
      if (!in_world[i]) continue;
      if (auto* rb = btRigidBody::upcast(bodies[i].get())) world.removeRigidBody(rb);
      else world.removeCollisionObject(bodies[i].get());
    }
  }

  // Compound of the link's collision elements, in the link's Bullet (COM) frame.
  btCollisionShape* linkShape(const RobotModel& m, const Link& link, const ComFrame& com, RobotBuildInfo& info) {
    if (link.collisions.empty()) return nullptr;
    auto* compound = shapes.keep(new btCompoundShape(true, static_cast<int>(link.collisions.size())));
    for (const Geometry& g : link.collisions) {
      btCollisionShape* s = physics::makeConvexShape(g, m, def.collision_margin, def.max_hull_vertices,
                                                     shapes, info.hull_vertices);
      if (!s) continue;
      compound->addChildShape(toBt(com.T_link_com.inverse() * g.T_link_geom), s);
      ++info.collision_shapes;
    }
    compound->setMargin(def.collision_margin);
    return compound->getNumChildShapes() ? compound : nullptr;
  }

  void updatePoses(Robot& r) {
    btAlignedObjectArray<btQuaternion> q;
    btAlignedObjectArray<btVector3> p;
    r.body->forwardKinematics(q, p);
    r.body->updateCollisionObjectWorldTransforms(q, p);
  }
};

PhysicsWorld::PhysicsWorld(const PhysicsDef& def) : impl_(std::make_unique<Impl>(def)) {}
PhysicsWorld::~PhysicsWorld() {
  if (impl_->log) impl_->log->close(*this);
}

Result<int> PhysicsWorld::addRobot(const RobotModel& m, const Eigen::Isometry3d& T_world_root) {
  if (m.links.empty()) return Error{"addRobot: model '" + m.name + "' has no links"};
  Impl::Robot r;
  r.model = &m;
  const int n = static_cast<int>(m.links.size()) - 1;
  r.com.reserve(m.links.size());
  for (const Link& l : m.links) r.com.push_back(comFrame(l.inertial));

  const ComFrame& base = r.com[0];
  r.body = std::make_unique<btMultiBody>(n, m.links[0].inertial.mass, bt(base.moments), true, false);
  r.body->setBaseWorldTransform(toBt(T_world_root * base.T_link_com));

  for (int i = 1; i <= n; ++i) {
    const Link& link = m.links[static_cast<size_t>(i)];
    const Joint& j = m.joints[static_cast<size_t>(link.parent_joint)];
    const ComFrame& pc = r.com[static_cast<size_t>(j.parent_link)];
    const ComFrame& cc = r.com[static_cast<size_t>(i)];
    // Joint frame in the parent's COM frame, and the child's COM frame in the joint frame.
    const Eigen::Isometry3d A = pc.T_link_com.inverse() * j.T_parent_joint;
    const Eigen::Isometry3d& B = cc.T_link_com;
    const btQuaternion rotParentToThis = btQuat((A.linear() * B.linear()).transpose());
    const btVector3 parentComToPivot = bt(A.translation());
    const btVector3 pivotToCom = bt(B.linear().transpose() * B.translation());
    const btVector3 axis = bt(B.linear().transpose() * j.axis);
    const int li = i - 1, parent = j.parent_link - 1;
    const double mass = link.inertial.mass;
    switch (j.type) {
      case JointType::Fixed:
        r.body->setupFixed(li, mass, bt(cc.moments), parent, rotParentToThis, parentComToPivot, pivotToCom);
        break;
      case JointType::Revolute:
      case JointType::Continuous:
        r.body->setupRevolute(li, mass, bt(cc.moments), parent, rotParentToThis, axis, parentComToPivot,
                              pivotToCom, true);
        break;
      case JointType::Prismatic:
        r.body->setupPrismatic(li, mass, bt(cc.moments), parent, rotParentToThis, axis, parentComToPivot,
                               pivotToCom, true);
        break;
    }
  }
  r.body->finalizeMultiDof();
  r.body->setHasSelfCollision(false);
  impl_->world.addMultiBody(r.body.get());

  for (int i = 0; i <= n; ++i) {
    btCollisionShape* shape = impl_->linkShape(m, m.links[static_cast<size_t>(i)], r.com[static_cast<size_t>(i)], r.info);
    if (!shape) continue;
    auto col = std::make_unique<btMultiBodyLinkCollider>(r.body.get(), i - 1);
    col->setCollisionShape(shape);
    impl_->world.addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    if (i == 0) r.body->setBaseCollider(col.get());
    else r.body->getLink(i - 1).m_collider = col.get();
    r.colliders.push_back(std::move(col));
  }
  for (int i = 1; i <= n; ++i) {
    const Joint& j = m.joints[static_cast<size_t>(m.links[static_cast<size_t>(i)].parent_joint)];
    if (!j.limited) continue;
    auto c = std::make_unique<btMultiBodyJointLimitConstraint>(r.body.get(), i - 1, j.lower, j.upper);
    impl_->world.addMultiBodyConstraint(c.get());
    r.limits.push_back(std::move(c));
  }
  r.motors.resize(static_cast<size_t>(m.nq));
  r.motor_force.resize(static_cast<size_t>(m.nq));
  r.velocity_limit.resize(static_cast<size_t>(m.nq));
  for (int i = 1; i <= n; ++i) {
    const Joint& j = m.joints[static_cast<size_t>(m.links[static_cast<size_t>(i)].parent_joint)];
    if (j.q_index < 0) continue;
    auto motor = std::make_unique<btMultiBodyJointMotor>(r.body.get(), i - 1, 0.0, 0.0);
    impl_->world.addMultiBodyConstraint(motor.get());
    r.motor_force[static_cast<size_t>(j.q_index)] = j.effort > 0.0 ? j.effort : 100.0;
    r.velocity_limit[static_cast<size_t>(j.q_index)] = j.velocity;
    r.motors[static_cast<size_t>(j.q_index)] = std::move(motor);
    r.q_link.resize(static_cast<size_t>(m.nq));
    r.q_link[static_cast<size_t>(j.q_index)] = i - 1;
  }
  r.info.bullet_links = n;
  r.T_world_root = T_world_root;
  impl_->updatePoses(r);
  impl_->robots.push_back(std::move(r));
  return static_cast<int>(impl_->robots.size()) - 1;
}

const RobotBuildInfo& PhysicsWorld::robotInfo(int robot) const { return impl_->robots[static_cast<size_t>(robot)].info; }

void PhysicsWorld::setJointPositions(int robot, const Eigen::VectorXd& q) {
  if (impl_->log) impl_->log->jointPositions(robot, q);
  Impl::Robot& r = impl_->robots[static_cast<size_t>(robot)];
  const RobotModel& m = *r.model;
  for (size_t i = 1; i < m.links.size(); ++i) {
    const Joint& j = m.joints[static_cast<size_t>(m.links[i].parent_joint)];
    if (j.q_index < 0) continue;
    r.body->setJointPos(static_cast<int>(i) - 1, q[j.q_index]);
    r.body->setJointVel(static_cast<int>(i) - 1, 0.0);
  }
  impl_->updatePoses(r);
  for (const auto& p : impl_->proxies.list())  // the proxies where their links now are
    if (p.robot == robot) physics::syncProxy(*p.rigid, *r.body->getLink(p.link - 1).m_collider);
}

Eigen::VectorXd PhysicsWorld::jointPositions(int robot) const {
  const Impl::Robot& r = impl_->robots[static_cast<size_t>(robot)];
  const RobotModel& m = *r.model;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  for (size_t i = 1; i < m.links.size(); ++i) {
    const Joint& j = m.joints[static_cast<size_t>(m.links[i].parent_joint)];
    if (j.q_index >= 0) q[j.q_index] = r.body->getJointPos(static_cast<int>(i) - 1);
  }
  return q;
}

Eigen::Isometry3d PhysicsWorld::linkPose(int robot, int link) const { return impl_->linkPoseOf(robot, link); }

void PhysicsWorld::setJointVelocityTargets(int robot, const Eigen::VectorXd& qd) {
  if (impl_->log) impl_->log->velocityTargets(robot, qd);
  Impl::Robot& r = impl_->robots[static_cast<size_t>(robot)];
  for (size_t k = 0; k < r.motors.size(); ++k) {
    double v = qd[static_cast<Eigen::Index>(k)];
    if (const double lim = r.velocity_limit[k]; lim > 0.0) v = std::clamp(v, -lim, lim);
    r.motors[k]->setVelocityTarget(v);
  }
}

Eigen::VectorXd PhysicsWorld::jointVelocities(int robot) const {
  const Impl::Robot& r = impl_->robots[static_cast<size_t>(robot)];
  const RobotModel& m = *r.model;
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(m.nq);
  for (size_t i = 1; i < m.links.size(); ++i) {
    const Joint& j = m.joints[static_cast<size_t>(m.links[i].parent_joint)];
    if (j.q_index >= 0) qd[j.q_index] = r.body->getJointVel(static_cast<int>(i) - 1);
  }
  return qd;
}

bool PhysicsWorld::linkAabb(int robot, int link, Eigen::Vector3d& min, Eigen::Vector3d& max) const {
  const Impl::Robot& r = impl_->robots[static_cast<size_t>(robot)];
  const btMultiBodyLinkCollider* col = link == 0 ? r.body->getBaseCollider() : r.body->getLink(link - 1).m_collider;
  if (!col) return false;
  btVector3 lo, hi;
  col->getCollisionShape()->getAabb(col->getWorldTransform(), lo, hi);
  min = Eigen::Vector3d(lo.x(), lo.y(), lo.z());
  max = Eigen::Vector3d(hi.x(), hi.y(), hi.z());
  return true;
}

std::vector<std::pair<Eigen::Isometry3d, Eigen::Vector3d>> PhysicsWorld::linkBoxes(int robot, int link) const {
  std::vector<std::pair<Eigen::Isometry3d, Eigen::Vector3d>> out;
  const Impl::Robot& r = impl_->robots[static_cast<size_t>(robot)];
  const btMultiBodyLinkCollider* col = link == 0 ? r.body->getBaseCollider() : r.body->getLink(link - 1).m_collider;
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

int PhysicsWorld::addDynamicSphere(const std::string& name, double radius, double mass, const Eigen::Vector3d& p) {
  SphereDef d;
  d.radius = radius;
  d.mass = mass;
  d.sleep_linear = 0.8;  // Bullet's defaults
  d.sleep_angular = 1.0;
  return addDynamicSphere(name, d, p);
}

int PhysicsWorld::addDynamicSphere(const std::string& name, const SphereDef& d, const Eigen::Vector3d& p) {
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
  if (!d.contact_group.empty() && !d.proxy_links.empty()) {  // before the first of the group: its ids stay contiguous
    impl_->addProxies(impl_->group(d.contact_group)->second, d.proxy_links);
  }
  if (d.spinning_friction > 0.0)  // physics::noSpinningAgainstLinks
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  return impl_->addBody(name, std::move(body), false, d.contact_group, d.cohesion_n, d.cohesive_links);
}

void PhysicsWorld::removeBody(int body) {
  if (impl_->log) impl_->log->remove(body);
  btCollisionObject* o = impl_->bodies[static_cast<size_t>(body)].get();
  if (!impl_->in_world[static_cast<size_t>(body)]) return;
  if (auto* rb = btRigidBody::upcast(o)) impl_->world.removeRigidBody(rb);
  else impl_->world.removeCollisionObject(o);
  impl_->in_world[static_cast<size_t>(body)] = false;
}

bool PhysicsWorld::bodyInWorld(int body) const { return impl_->in_world[static_cast<size_t>(body)]; }

Eigen::Vector3d PhysicsWorld::bodyVelocity(int body) const {
  const auto* rb = btRigidBody::upcast(impl_->bodies[static_cast<size_t>(body)].get());
  if (!rb) return Eigen::Vector3d::Zero();
  const btVector3& v = rb->getLinearVelocity();
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

Eigen::Vector3d PhysicsWorld::bodyAngularVelocity(int body) const {
  const auto* rb = btRigidBody::upcast(impl_->bodies[static_cast<size_t>(body)].get());
  if (!rb) return Eigen::Vector3d::Zero();
  const btVector3& w = rb->getAngularVelocity();
  return Eigen::Vector3d(w.x(), w.y(), w.z());
}

void PhysicsWorld::setBodyVelocity(int body, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  if (impl_->log) impl_->log->bodyVelocity(body, v, w);
  const size_t i = static_cast<size_t>(body);
  auto* rb = btRigidBody::upcast(impl_->bodies[i].get());
  if (!rb || !impl_->in_world[i] || impl_->frozen[i] || rb->isStaticObject()) return;
  rb->setLinearVelocity(bt(v));
  rb->setAngularVelocity(bt(w));
  rb->activate(true);
}

void PhysicsWorld::freezeBody(int body) {
  if (impl_->log) impl_->log->freeze(body);
  const size_t i = static_cast<size_t>(body);
  auto* rb = btRigidBody::upcast(impl_->bodies[i].get());
  if (!rb || !impl_->in_world[i] || impl_->frozen[i]) return;
  impl_->world.removeRigidBody(rb);
  impl_->frozen[i] = true;
  impl_->frozen_mass[i] = 1.0 / rb->getInvMass();
  rb->setLinearVelocity(btVector3(0, 0, 0));
  rb->setAngularVelocity(btVector3(0, 0, 0));
  rb->setMassProps(0.0, btVector3(0, 0, 0));  // also marks it static
  rb->updateInertiaTensor();
  impl_->world.addRigidBody(rb, btBroadphaseProxy::StaticFilter, btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
}

void PhysicsWorld::thawBody(int body) {
  if (impl_->log) impl_->log->thaw(body);
  const size_t i = static_cast<size_t>(body);
  auto* rb = btRigidBody::upcast(impl_->bodies[i].get());
  if (!rb || !impl_->in_world[i] || !impl_->frozen[i]) return;
  impl_->world.removeRigidBody(rb);
  impl_->frozen[i] = false;
  btVector3 inertia(0, 0, 0);
  rb->getCollisionShape()->calculateLocalInertia(impl_->frozen_mass[i], inertia);
  rb->setMassProps(impl_->frozen_mass[i], inertia);
  rb->updateInertiaTensor();
  rb->setLinearVelocity(btVector3(0, 0, 0));
  rb->setAngularVelocity(btVector3(0, 0, 0));
  impl_->world.addRigidBody(rb);
  rb->activate(true);
}

bool PhysicsWorld::bodyFrozen(int body) const { return impl_->frozen[static_cast<size_t>(body)]; }

std::vector<std::pair<int, std::string>> PhysicsWorld::groupContacts(const std::string& group) const {
  std::vector<std::pair<int, std::string>> out;
  const auto g = impl_->groups.find(group);
  if (g == impl_->groups.end()) return out;
  const btDispatcher& d = impl_->dispatcher;
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = const_cast<btDispatcher&>(d).getManifoldByIndexInternal(i);
    const bool in0 = m->getBody0()->getUserIndex2() == g->second, in1 = m->getBody1()->getUserIndex2() == g->second;
    if (in0 == in1) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      if (p.getDistance() >= 1e-4) continue;
      const btCollisionObject* member = in0 ? m->getBody0() : m->getBody1();
      const btCollisionObject* other = in0 ? m->getBody1() : m->getBody0();
      out.emplace_back(member->getUserIndex(), impl_->nameOf(other, in0 ? p.m_index1 : p.m_index0));
      break;
    }
  }
  return out;
}


Eigen::Isometry3d PhysicsWorld::bodyPose(int body) const {
  return fromBt(impl_->bodies[static_cast<size_t>(body)]->getWorldTransform());
}

Eigen::Vector3d PhysicsWorld::bodyPosition(int body) const {
  const btVector3& p = impl_->bodies[static_cast<size_t>(body)]->getWorldTransform().getOrigin();
  return Eigen::Vector3d(p.x(), p.y(), p.z());
}

const std::string& PhysicsWorld::bodyName(int body) const { return impl_->body_names[static_cast<size_t>(body)]; }

int PhysicsWorld::addStaticMesh(const std::string& name, const geom::TriMesh& mesh, const Eigen::Isometry3d& T) {
  auto obj = std::make_unique<btCollisionObject>();
  obj->setCollisionShape(physics::makeStaticMeshShape(mesh, impl_->def.collision_margin, impl_->shapes));
  obj->setWorldTransform(toBt(T));
  return impl_->addBody(name, std::move(obj), true);
}

int PhysicsWorld::addStaticBox(const std::string& name, const Eigen::Vector3d& size, const Eigen::Isometry3d& T) {
  auto obj = std::make_unique<btCollisionObject>();
  auto* shape = impl_->shapes.keep(new btBoxShape(bt(size / 2)));
  shape->setMargin(impl_->def.collision_margin);
  obj->setCollisionShape(shape);
  obj->setWorldTransform(toBt(T));
  return impl_->addBody(name, std::move(obj), true);
}

int PhysicsWorld::addStaticCylinder(const std::string& name, double radius, double height, const Eigen::Isometry3d& T) {
  auto obj = std::make_unique<btCollisionObject>();
  auto* shape = impl_->shapes.keep(new btCylinderShapeZ(btVector3(radius, radius, height / 2)));
  shape->setMargin(impl_->def.collision_margin);
  obj->setCollisionShape(shape);
  obj->setWorldTransform(toBt(T));
  return impl_->addBody(name, std::move(obj), true);
}

void PhysicsWorld::setLog(WorldLog* log) {
  if (impl_->log) impl_->log->close(*this);
  impl_->log = log;
  if (log) log->open(*this);
}

int PhysicsWorld::robotCount() const { return static_cast<int>(impl_->robots.size()); }

int PhysicsWorld::staticBodyCount() const { return impl_->static_count; }
int PhysicsWorld::bodyCount() const { return static_cast<int>(impl_->bodies.size()); }

int PhysicsWorld::addStaticMesh(const std::string& name, const std::vector<geom::TriMesh>& regions,
                                const Eigen::Isometry3d& T) {
  geom::TriMesh all;
  all.name = name;
  std::vector<std::pair<int, std::string>> ends;
  for (const geom::TriMesh& r : regions) {
    geom::append(all, r);
    ends.emplace_back(static_cast<int>(all.triangles.size()), r.name.empty() || r.name == name ? name : name + "/" + r.name);
  }
  const int id = addStaticMesh(name, all, T);
  impl_->body_regions[static_cast<size_t>(id)] = std::move(ends);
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
    forwardKinematics(*r.model, jointPositions(static_cast<int>(ri)), r.kin);
    const Eigen::VectorXd tau = gravityTorques(*r.model, r.kin, r.T_world_root.linear().transpose() * impl_->def.gravity);
    for (size_t k = 0; k < r.q_link.size(); ++k) r.body->addJointTorque(r.q_link[k], tau[static_cast<Eigen::Index>(k)]);
  }
  impl_->applyCohesion();
  impl_->world.stepSimulation(dt, 0, dt);
  impl_->time += dt;
  impl_->last_dt = dt;
  if (impl_->tracking)  // one scan serves the tracker and contacts() until the next step
    impl_->last_scan = impl_->tracker.update(impl_->scan(), impl_->time, dt);
  if (!impl_->sensors.empty()) impl_->senseWrenches(dt);
}

void PhysicsWorld::addWrenchSensor(int robot, int frame, const std::vector<int>& links) {
  std::vector<bool> sensed(impl_->robots[static_cast<size_t>(robot)].model->links.size(), false);
  for (int l : links)
    if (l > 0 && static_cast<size_t>(l) < sensed.size()) sensed[static_cast<size_t>(l)] = true;  // the root is fixed: never sensed
  impl_->sensors.insert_or_assign(robot, physics::WrenchSensor(frame, std::move(sensed)));
}

Wrench PhysicsWorld::sensedWrench(int robot) const {
  const auto it = impl_->sensors.find(robot);
  if (it == impl_->sensors.end()) return {};
  const auto [f, tau] = it->second.reading(std::max(impl_->def.sensor_period_s, impl_->last_dt));
  const Eigen::Matrix3d R = linkPose(robot, it->second.frame()).linear();
  return {R.transpose() * f, R.transpose() * tau};
}

std::vector<Contact> PhysicsWorld::takeContactPeaks() { return impl_->tracker.takePeaks(); }

void PhysicsWorld::setContactCompliance(int body, double stiffness, double damping) {
  // Bullet combines the two sides' stiffness in series (the rigid side's is huge) and adds the
  // dampings; the solver turns them into the contact rows' ERP and CFM.
  impl_->bodies[static_cast<size_t>(body)]->setContactStiffnessAndDamping(stiffness, damping);
}

}  // namespace feedsim
