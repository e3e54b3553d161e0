// The physics state: a double-precision Bullet world (btMultiBodyDynamicsWorld) holding robots
// as fixed-base btMultiBody articulations and static scene bodies. Built from immutable models;
// the world is the mutable state. Frames: `T_world_*` (world z up, m). Bullet stays private.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "feedsim/contacts.hpp"
#include "feedsim/error.hpp"
#include "feedsim/geom.hpp"
#include "feedsim/model.hpp"
#include "feedsim/world_id.hpp"

namespace feedsim {

// s: the default physics step, 3⅓ ms, three to a 10 ms control tick (docs/performance.md §2): the
// scene's `physics.step_s` and ControllerDef::physics_dt both default to it.
inline constexpr double kDefaultPhysicsStep = 0.01 / 3;

// World settings with defaults; the scene issues will grow this.
struct PhysicsDef {
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // m/s^2, world frame
  double collision_margin = 0.001;           // m; Bullet's 0.04 default is for metre-sized bodies
  double contact_breaking_threshold = 0.001; // m: AABB padding and manifold breaking distance (process-wide in Bullet; docs/performance.md §4)
  int max_hull_vertices = 64;                // convex hulls of meshes are simplified to this
  int solver_iterations = 10;                // constraint solver iterations per step
  double split_impulse_depth = 0.0001;       // m: a contact deeper than this has its depth corrected by position alone (Bullet's split impulse, also for the arm's contacts with moving bodies: physics/multibody_rows.hpp); Bullet's default is 0.04
  bool merge_fixed_links = true;             // a link welded by a fixed joint is part of its parent's Bullet body (a row along the arm walks half the links; physics/link_layout.hpp)
  bool cached_arm_rows = true;               // the arm's contact rows from each touched link's dof twists and M⁻¹, taken once a solve (physics/multibody_rows.hpp); false: Bullet's walk along the arm for every row
  bool gravity_compensation = true;          // robots' joints get gravity-cancelling torques, as on the real arm
  int contact_pool_size = 4096;              // contact manifolds (and pair algorithms) Bullet keeps in one block; more are allocated one by one
  double sensor_period_s = 0.01;             // s: contact forces and wrenches are impulses over this period / the period (contacts.hpp); a step longer than it is its own period
};

// A force and torque (world or a named frame).
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N m, about the frame's origin
};

// A dynamic sphere's material and sleeping thresholds (food particles).
struct SphereDef {
  double radius = 0.003;            // m
  double mass = 1e-4;               // kg
  double friction = 0.5;            // Coulomb coefficient (Bullet multiplies the two bodies' values)
  double rolling_friction = 0.0;    // m: Bullet's rolling resistance, a lever arm on the normal force
  double spinning_friction = 0.0;   // m: the same about the contact normal; not against robot links (physics/contact_material.hpp)
  double restitution = 0.0;
  double sleep_linear = 0.005;      // m/s: below this (and sleep_angular) for Bullet's deactivation time (2 s), it may sleep
  double sleep_angular = 0.5;       // rad/s
  // Contact name of every sphere given this group ("food"): contacts and summaries name the
  // group instead of the body, and pairs within one group are not reported. Empty: the body's name.
  std::string contact_group;
  // Cohesion (N): each step, every touching pair of this group's bodies, and a body of it and a
  // robot link named in cohesive_links, is pulled together by this force along the contact
  // normal (sticky food). 0 = none.
  double cohesion_n = 0.0;
  std::vector<std::string> cohesive_links;  // URDF link names ("spoon")
  // URDF link names ("spoon", "pusher") this group touches only through rigid proxies welded to
  // them: each contact a row between two rigid bodies, not rows along the arm's chain
  // (docs/performance.md §4). Built for every robot before the group's first body; contacts still
  // name the link, and the wrist sensor counts them.
  std::vector<std::string> proxy_links;
};

// What was built for one robot, for summaries and tests.
struct RobotBuildInfo {
  int bullet_links = 0;         // btMultiBody links: one per moving joint (PhysicsDef::merge_fixed_links), else per non-root URDF link
  int collision_shapes = 0;     // primitive or hull shapes across all links
  int hull_vertices = 0;        // total vertices of the simplified convex hulls
};

class WorldLog;

// Every call taking a RobotId or a BodyId throws StaleIdError (world_id.hpp) for an id this
// world did not make: a programming error, never bad input.
class PhysicsWorld {
 public:
  explicit PhysicsWorld(const PhysicsDef& def = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Adds `model` as a fixed-base articulation with its root link at T_world_root; returns the
  // robot id. Meshes become simplified convex hulls. `model` must outlive this world.
  Result<RobotId> addRobot(const RobotModel& model, const Eigen::Isometry3d& T_world_root);
  const RobotBuildInfo& robotInfo(RobotId robot) const;

  // Sets joint positions (size nq, model q order) with zero velocities and updates link poses.
  void setJointPositions(RobotId robot, const Eigen::VectorXd& q);
  // Current joint positions (size nq).
  Eigen::VectorXd jointPositions(RobotId robot) const;
  // Pose of a URDF link frame in the world, read from the Bullet multibody.
  Eigen::Isometry3d linkPose(RobotId robot, int link) const;
  // World-frame bounding box {min, max} (m) of a link's collision shapes, margins included;
  // false when the link has no collision shape.
  bool linkAabb(RobotId robot, int link, Eigen::Vector3d& min, Eigen::Vector3d& max) const;

  // The link's collision shapes as world-frame oriented boxes: {T_world_box, half extents (m)},
  // each the local bounding box of one compound child, margins included.
  std::vector<std::pair<Eigen::Isometry3d, Eigen::Vector3d>> linkBoxes(RobotId robot, int link) const;

  // Sets the joint velocity motors' targets (size nq, rad/s or m/s), each clamped to its URDF
  // velocity limit (when the URDF gives one). Every actuated joint has a
  // velocity motor limited by its URDF effort (or 100 N m / N when none is given); targets start
  // at 0, so a robot holds its pose against gravity until told otherwise.
  void setJointVelocityTargets(RobotId robot, const Eigen::VectorXd& qd);
  // Current joint velocities (size nq).
  Eigen::VectorXd jointVelocities(RobotId robot) const;

  // Adds a dynamic sphere (radius m, mass kg) at p_world; returns its body id.
  BodyId addDynamicSphere(const std::string& name, double radius, double mass, const Eigen::Vector3d& p_world);
  // The same with surface and sleeping properties (SphereDef).
  BodyId addDynamicSphere(const std::string& name, const SphereDef& def, const Eigen::Vector3d& p_world);
  // Takes a dynamic body out of the world (food eaten); its id stays valid for bodyPose() (last
  // pose) and bodyName(), and it no longer collides.
  void removeBody(BodyId body);
  // False once removeBody() took it out.
  bool bodyInWorld(BodyId body) const;
  // Linear velocity of a dynamic body (world, m/s); zero for static bodies.
  Eigen::Vector3d bodyVelocity(BodyId body) const;
  // Angular velocity of a dynamic body (world, rad/s); zero for static bodies.
  Eigen::Vector3d bodyAngularVelocity(BodyId body) const;
  // Sets a dynamic body's linear (m/s) and angular (rad/s) velocity, world frame, and wakes it
  // from Bullet's sleep; does nothing to a static, frozen or removed body.
  void setBodyVelocity(BodyId body, const Eigen::Vector3d& v_world, const Eigen::Vector3d& w_world);
  // Freezes a dynamic body where it is: it becomes a fixed obstacle (zero velocity, no gravity,
  // no contact with static or other frozen bodies) until thawBody(). The food's own sleeping
  // (food_state.hpp, docs/food.md §2): Bullet's island sleeping wakes a whole heap whenever
  // anything touches it.
  void freezeBody(BodyId body);
  // Makes a frozen body dynamic again, at rest.
  void thawBody(BodyId body);
  bool bodyFrozen(BodyId body) const;
  // Bodies of contact group `group` (SphereDef) touching a body outside the group after the last
  // step (closest points within 0.1 mm): {body id, the other side's contact name}, in manifold order.
  std::vector<std::pair<BodyId, std::string>> groupContacts(const std::string& group) const;
  // Pose of a static or dynamic body in the world.
  Eigen::Isometry3d bodyPose(BodyId body) const;
  // Position of a static or dynamic body's origin in the world (m): bodyPose(body).translation().
  Eigen::Vector3d bodyPosition(BodyId body) const;
  // Name given when the body was added.
  const std::string& bodyName(BodyId body) const;

  // Adds a static triangle-mesh body (concave allowed) at T_world_body; returns its body id.
  BodyId addStaticMesh(const std::string& name, const geom::TriMesh& mesh, const Eigen::Isometry3d& T_world_body);
  // Adds a static box (full extents, m) at T_world_body; returns its body id.
  BodyId addStaticBox(const std::string& name, const Eigen::Vector3d& size, const Eigen::Isometry3d& T_world_body);
  // Adds a static cylinder (radius, full height, m) about the z axis of T_world_body, centred on
  // its origin; returns its body id. (A flat floor as a cylinder: one cheap convex contact per
  // particle instead of a triangle-mesh query.)
  BodyId addStaticCylinder(const std::string& name, double radius, double height, const Eigen::Isometry3d& T_world_body);
  // Contacts with static body `body` become springs with dampers (soft tissue, a mat): each
  // contact pushes back stiffness * penetration + damping * approach speed (N/m, N s/m, > 0, for
  // each of its manifolds, shared among the manifold's points by depth) instead of a rigid
  // constraint: the force then follows the bodies' motion, not the solver's step (docs/report.md
  // § Invariance).
  void setContactCompliance(BodyId body, double stiffness, double damping);
  // Contacts between the links `links` of `robot` and the static bodies `surfaces` become springs
  // with dampers in the same way (stiffness > 0, damping >= 0, per manifold: a flexible
  // utensil on the plate), while those links' other contacts (the food, the head) stay as they
  // are. Error for an unknown link; a link without collision geometry touches nothing and is
  // passed over.
  Status setSoftContacts(RobotId robot, const std::vector<std::string>& links, const std::vector<BodyId>& surfaces,
                         double stiffness, double damping);
  // Number of static bodies.
  int staticBodyCount() const;
  // Number of bodies (static and dynamic); their ids' indices are 0 .. bodyCount()-1.
  int bodyCount() const;
  // The id of the body added `index`-th (0 ..  bodyCount()-1): for a walk over every body, and
  // for records kept by index (world_log.hpp). StaleIdError outside that range.
  BodyId bodyAt(int index) const;

  // Adds a static triangle-mesh body made of named regions (each mesh's `name`): contacts with
  // it are named "NAME/REGION" (contacts.hpp).
  BodyId addStaticMesh(const std::string& name, const std::vector<geom::TriMesh>& regions, const Eigen::Isometry3d& T_world_body);

  // The pairs touching after the last step (closest points within 0.1 mm, or overlapping), one
  // entry per pair in ascending name order; links of one robot never collide with each other.
  // With trackContacts, forces are sensor-style (contacts.hpp); without, there is no history and
  // a force is the last step's impulse / its dt. Valid until the next step or call.
  const std::vector<Contact>& contacts() const;
  // Keeps track of contacts after every step from now on: begin and end events and per-pair
  // summaries (pairs within one contact group, SphereDef, are left out).
  void trackContacts(bool on);
  const std::vector<ContactEvent>& contactEvents() const;  // every begin and end so far
  std::vector<ContactPairSummary> contactSummaries() const;  // every pair that touched, ascending (a, b)
  // Simulated time: the sum of the steps' dt (s).
  double time() const;

  // Advances the simulation by dt seconds (one fixed physics step).
  void step(double dt);

  // Records every change made through this interface from now on (joint positions and velocity
  // targets, body velocities, freeze, thaw, remove) and every step into `log` (world_log.hpp),
  // until setLog(nullptr) or the world's end; nullptr: records nothing (the default). `log` must
  // outlive the recording.
  void setLog(WorldLog* log);
  // A wrist force-torque sensor on `robot`: the contact impulses (normal and friction) on the
  // links `links` (URDF link indices), as a wrench about the origin of link `frame`. Replaces the
  // robot's earlier sensor.
  void addWrenchSensor(RobotId robot, int frame, const std::vector<int>& links);
  // The sensor's reading after the last step: the wrench impulse over the last sensor period /
  // the period, in the frame of its `frame` link (zero without a sensor).
  Wrench sensedWrench(RobotId robot) const;
  // Every pair that touched in any step since the last call (with trackContacts), each at the step
  // of its largest sensor-style force: force = that force (N), impulse = the pair's largest
  // one-step impulse since the last call (N s). What a monitor judging every step needs.
  std::vector<Contact> takeContactPeaks();

  // Number of robots; their ids' indices are 0 .. robotCount()-1.
  int robotCount() const;
  // The id of the robot added `index`-th (0 .. robotCount()-1); StaleIdError outside that range.
  RobotId robotAt(int index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace feedsim
