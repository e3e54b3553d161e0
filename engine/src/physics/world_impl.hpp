// PhysicsWorld's private state (physics.hpp), shared by its two sources: physics.cpp (the world,
// its bodies, stepping and contacts) and physics_robots.cpp (the articulations). Bullet stays
// inside engine/src/physics/.
#pragma once

#include "feedsim/physics.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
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

#include "physics/body_freeze.hpp"
#include "physics/contact_material.hpp"
#include "physics/contact_tracker.hpp"
#include "physics/group_dispatcher.hpp"
#include "physics/link_layout.hpp"
#include "physics/link_proxy.hpp"
#include "physics/rider_collider.hpp"
#include "physics/wrench_sensor.hpp"
#include <BulletCollision/CollisionDispatch/btSphereBoxCollisionAlgorithm.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>

#include "feedsim/kinematics.hpp"
#include "feedsim/world_log.hpp"
#include "physics/shapes.hpp"

namespace feedsim {

namespace physics {

// Bullet's pools of contact manifolds and collision algorithms, each one block per world: sized
// for the contacts expected, so that a meal's thousands of particle contacts are not each a heap
// allocation (beyond a pool, Bullet allocates them one by one, and fragments the heap: the soak,
// docs/reliability.md §4).
inline btDefaultCollisionConstructionInfo poolInfo(const PhysicsDef& d) {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = std::max(d.contact_pool_size, 1);
  info.m_defaultMaxCollisionAlgorithmPoolSize = std::max(d.contact_pool_size, 1);
  return info;
}

}  // namespace physics

using physics::bt;
using physics::fromBt;
using physics::toBt;

struct PhysicsWorld::Impl {
  PhysicsDef def;
  // This world's stamp on its ids (world_id.hpp): 1, 2, ... per world made in this process.
  const std::uint32_t stamp = [] {
    static std::atomic<std::uint32_t> worlds{0};
    return ++worlds;
  }();
  btDefaultCollisionConfiguration config{physics::poolInfo(def)};
  // Sphere-box pairs (the food against the utensils' boxes) in closed form, with Bullet's own
  // algorithm, which its default configuration leaves unregistered: the same rounded box as its
  // GJK (on boxes with their margin inside, physics::marginInside), ~5 % of a meal's time less
  // (docs/performance.md §4).
  btSphereBoxCollisionAlgorithm::CreateFunc sphere_box, box_sphere;
  physics::GroupDispatcher dispatcher{&config};
  // Sweep and prune over ±5 m: btDbvtBroadphase pads its leaves with a fixed 5 cm margin, so
  // millimetre food particles would pair with every particle within ~10 cm (docs/conventions.md §7).
  physics::SweepBroadphase broadphase{btVector3(-5, -5, -5), btVector3(5, 5, 5), 65536};
  physics::CompliantContactSolver solver;  // Bullet's, sharing each compliant contact among its points
  physics::RiderWorld world{&dispatcher, &broadphase, &solver, &config};  // Bullet's, keeping merged links' colliders in their arm's island
  physics::ShapeStore shapes;

  struct Robot {
    const RobotModel* model = nullptr;
    std::unique_ptr<btMultiBody> body;
    std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // one per URDF link with collision geometry
    std::vector<btMultiBodyLinkCollider*> link_collider;               // per URDF link: its collider, or null
    // The collider of URDF link `link`, or null (no geometry, or no such link).
    btMultiBodyLinkCollider* colliderOf(int link) const {
      return link >= 0 && static_cast<size_t>(link) < link_collider.size() ? link_collider[static_cast<size_t>(link)] : nullptr;
    }
    std::vector<std::unique_ptr<physics::SoftContact>> soft;  // the user pointers of its soft links (setSoftContacts)
    std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
    std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;  // per q index
    std::vector<double> motor_force;                              // max force per q index (N m or N)
    std::vector<double> velocity_limit;                           // per q index (rad/s or m/s), 0 = none
    physics::LinkLayout layout;  // which Bullet link carries each URDF link, and where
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
  std::vector<double> cohesion;            // by user index 2: cohesion force (N), 0 for none (empty: no group has one)
  double cohesionOf(int group) const {
    return group > 0 && static_cast<size_t>(group) < cohesion.size() ? cohesion[static_cast<size_t>(group)] : 0.0;
  }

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
      const double f0 = cohesionOf(g0), f1 = cohesionOf(g1);
      double f = 0.0;
      if (f0 > 0.0 && g0 == g1) f = f0;  // within one cohesive group
      else if (f0 > 0.0 && g1 <= 0 && cohesiveLink(g0, m->getBody1())) f = f0;
      else if (f1 > 0.0 && g0 <= 0 && cohesiveLink(g1, m->getBody0())) f = f1;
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
        btMultiBodyLinkCollider* link = l > 0 ? robots[ri].colliderOf(l) : nullptr;
        if (!link) continue;
        physics::LinkProxy lp = physics::makeLinkProxy(*link, group);
        btRigidBody* rigid = lp.body.get();
        const int id = addBody(name, std::move(lp.body), false);
        world.addMultiBodyConstraint(lp.weld.get());
        proxies.add({static_cast<int>(ri), l, id, rigid, std::move(lp.weld), std::move(lp.shape), lp.offset});
      }
  }
  // The URDF link of robot `ri` a collision object stands for (a link collider, or a link's
  // proxy), or -1.
  int linkOf(int ri, const btCollisionObject* o) const {
    if (const auto* c = btMultiBodyLinkCollider::upcast(o))
      return c->m_multiBody == robots[static_cast<size_t>(ri)].body.get() ? c->getUserIndex() : -1;  // its URDF link (addRobot)
    return physics::isProxy(o) ? proxies.linkOf(ri, o->getUserIndex()) : -1;
  }

  // Pose of a URDF link frame in the world, from the multibody's cached link transforms.
  Eigen::Isometry3d linkPoseOf(int robot, int link) const {
    const Robot& r = robots[static_cast<size_t>(robot)];
    const size_t l = static_cast<size_t>(link);
    const int b = r.layout.bt_link[l];
    const btTransform T_world_com = b < 0 ? r.body->getBaseWorldTransform() : r.body->getLink(b).m_cachedWorldTransform;
    return fromBt(T_world_com) * r.layout.T_com_link[l];
  }

  std::map<int, physics::WrenchSensor> sensors;  // by robot id (addWrenchSensor)

  void senseWrenches(double dt) {
    for (auto& [ri, w] : sensors)
      w.sense(dispatcher.crossGroupManifolds(), [this, ri = ri](const btCollisionObject* o) { return linkOf(ri, o); }, linkPoseOf(ri, w.frame()).translation(),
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
        if (r.body.get() == col->m_multiBody) return r.model->links[static_cast<size_t>(col->getUserIndex())].name;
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
    return physics::scanContacts(dispatcher.crossGroupManifolds(), [this](const btCollisionObject* o, int tri) -> const std::string& { return nameOf(o, tri); },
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
      if (cohesion_n > 0.0) {
        if (cohesion.size() <= static_cast<size_t>(g->second)) cohesion.resize(static_cast<size_t>(g->second) + 1, 0.0);
        cohesion[static_cast<size_t>(g->second)] = cohesion_n;
      }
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
    gContactAddedCallback = physics::contactMaterial;  // for bodies with CF_CUSTOM_MATERIAL_CALLBACK
    box_sphere.m_swapped = true;
    dispatcher.registerCollisionCreateFunc(SPHERE_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE, &sphere_box);
    dispatcher.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, SPHERE_SHAPE_PROXYTYPE, &box_sphere);
    world.setGravity(bt(d.gravity));
    world.getSolverInfo().m_numIterations = d.solver_iterations;
    world.getSolverInfo().m_splitImpulsePenetrationThreshold = -d.split_impulse_depth;  // Bullet's default: -0.04
    solver.setCached(d.cached_arm_rows);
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

  // Compound of the link's collision elements, in its Bullet body's (COM) frame; T_com_link: the
  // link's frame in that frame (LinkLayout::T_com_link).
  btCollisionShape* linkShape(const RobotModel& m, const Link& link, const Eigen::Isometry3d& T_com_link, RobotBuildInfo& info) {
    if (link.collisions.empty()) return nullptr;
    auto* compound = shapes.keep(new btCompoundShape(true, static_cast<int>(link.collisions.size())));
    for (const Geometry& g : link.collisions) {
      btCollisionShape* s = physics::makeConvexShape(g, m, def.collision_margin, def.max_hull_vertices,
                                                     shapes, info.hull_vertices);
      if (!s) continue;
      compound->addChildShape(toBt(T_com_link * g.T_link_geom), s);
      ++info.collision_shapes;
    }
    compound->setMargin(def.collision_margin);
    return compound->getNumChildShapes() ? compound : nullptr;
  }

  // The index of `id` in this world; StaleIdError naming `fn` for an id it did not make.
  std::size_t index(BodyId id, const char* fn) const { return checked(id.index(), id.world(), bodies.size(), "body", fn); }
  std::size_t index(RobotId id, const char* fn) const { return checked(id.index(), id.world(), robots.size(), "robot", fn); }
  // (The check is on every body read, thousands a tick: the valid case inline, the error apart.)
  std::size_t checked(int i, std::uint32_t world, std::size_t count, const char* what, const char* fn) const {
    if (world == stamp && i >= 0 && static_cast<std::size_t>(i) < count) [[likely]] return static_cast<std::size_t>(i);
    staleId(i, world, count, what, fn);
  }
  [[noreturn]] [[gnu::noinline]] void staleId(int i, std::uint32_t world, std::size_t count, const char* what, const char* fn) const {
    const std::string id = std::string(what) + " " + std::to_string(i);
    throw StaleIdError("PhysicsWorld::" + std::string(fn) + ": " +
                       (world == 0 ? std::string("no ") + what + " (a default id)"
                        : world != stamp ? id + " is of another world"
                                         : id + " does not exist (the world has " + std::to_string(count) + ")"));
  }
  Robot& robot(RobotId id, const char* fn) { return robots[index(id, fn)]; }
  const Robot& robot(RobotId id, const char* fn) const { return robots[index(id, fn)]; }

  void updatePoses(Robot& r) {
    btAlignedObjectArray<btQuaternion> q;
    btAlignedObjectArray<btVector3> p;
    r.body->forwardKinematics(q, p);
    r.body->updateCollisionObjectWorldTransforms(q, p);
    world.followRiders();
  }
};

}  // namespace feedsim
