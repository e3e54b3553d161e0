#include "feedsim/scene_model.hpp"

#include <algorithm>
#include <filesystem>

#include "feedsim/mesh_io.hpp"
#include "feedsim/urdf.hpp"

namespace feedsim {

Result<SceneModel> compileScene(const SceneDef& def) {
  SceneModel s;
  s.def = def;
  UrdfOptions opt;
  for (const auto& p : def.arm.package_paths) opt.packages.dirs.push_back(def.resolve(p));
  const std::string urdf = def.resolve(def.arm.urdf);
  if (!def.confine_to.empty()) {  // its meshes stay in its own folder, its packages' or the scene's folders
    opt.confine_meshes_to = def.confine_to;
    opt.confine_meshes_to.push_back(std::filesystem::path(urdf).parent_path().string());
    for (const std::string& d : opt.packages.dirs) opt.confine_meshes_to.push_back(d);
  }
  auto arm = loadUrdfFile(urdf, opt);
  if (!arm) return fail(def.source, "arm.urdf: " + arm.error().message);
  s.arm = std::move(arm.value());
  s.home = Eigen::VectorXd::Zero(s.arm.nq);
  if (!def.arm.home.empty()) {
    if (static_cast<int>(def.arm.home.size()) != s.arm.nq)
      return fail(def.source, "arm.home must have " + std::to_string(s.arm.nq) + " values, one per actuated joint (got " +
                                  std::to_string(def.arm.home.size()) + ")");
    const std::vector<int> actuated = s.arm.actuatedJoints();
    for (int k = 0; k < s.arm.nq; ++k) {
      const Joint& j = s.arm.joints[static_cast<size_t>(actuated[static_cast<size_t>(k)])];
      const double v = def.arm.home[static_cast<size_t>(k)];
      if (j.limited && (v < j.lower || v > j.upper))
        return fail(def.source, "arm.home[" + std::to_string(k + 1) + "] = " + std::to_string(v) + " is outside " + j.name +
                                    "'s limits [" + std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
      s.home[k] = v;
    }
  }
  if (def.plate.mesh.empty()) {
    s.plate_regions = makePlate(def.plate.shape);
  } else {
    auto plate = loadMeshRegions(def.resolve(def.plate.mesh));
    if (!plate) return fail(def.source, "plate.mesh: " + plate.error().message);
    s.plate_regions = std::move(plate.value());
  }
  auto head = loadMeshRegions(def.resolve(def.head.mesh));
  if (!head) return fail(def.source, "head.mesh: " + head.error().message);
  s.head_regions = std::move(head.value());
  return s;
}

PhysicsDef physicsDef(const SceneDef& def) {
  PhysicsDef p;
  p.sensor_period_s = kControlTick;
  p.contact_breaking_threshold = def.physics.contact_breaking_threshold;
  p.merge_fixed_links = def.physics.merge_fixed_links;
  p.cached_arm_rows = def.physics.cached_arm_rows;
  p.solver_iterations = def.physics.solver_iterations;
  p.split_impulse_depth = def.physics.split_impulse_depth;
  // a heap of particles touches ~4 neighbours each (the default meal's 1,857: up to ~7,600 pairs)
  if (def.food.volume_ml > 0.0) p.contact_pool_size = std::max(p.contact_pool_size, 4 * foodParticleCount(def.food) + 1024);
  return p;
}

ControllerDef controllerDef(const SceneDef& def) {
  ControllerDef c;
  c.control_dt = kControlTick;
  c.physics_dt = def.physics.step_s;
  c.limits = def.limits;
  return c;
}

motion::ScoopDef scoopDef(const SceneDef& def) {
  motion::ScoopDef s;
  s.depth = def.user.scoop_depth;
  s.length = def.user.scoop_length;
  return s;
}

Result<SceneBodies> populateWorld(const SceneModel& s, PhysicsWorld& world) {
  SceneBodies b;
  auto robot = world.addRobot(s.arm, s.def.arm.mount.transform());
  if (!robot) return robot.error();
  b.robot = robot.value();
  world.setJointPositions(b.robot, s.home);
  Eigen::Isometry3d T_table = s.def.table.top.transform();
  T_table.translate(Eigen::Vector3d(0, 0, -s.def.table.size.z() / 2));  // box centre below the top surface
  b.table = world.addStaticBox("table", s.def.table.size, T_table);
  if (s.def.table.contact.stiffness > 0) world.setContactCompliance(b.table, s.def.table.contact.stiffness, s.def.table.contact.damping);
  const Eigen::Isometry3d T_plate = s.def.plate.pose.transform();
  if (s.def.plate.mesh.empty()) {  // generated: the flat floor as a cylinder, the wall and rim as a mesh
    std::vector<geom::TriMesh> rest;
    for (const geom::TriMesh& r : s.plate_regions)
      if (r.name != "floor") rest.push_back(r);
    // The floor's solid reaches kFloorBelow below its thickness (into the table, which it does not
    // touch): a particle the utensil pinches on the floor is pushed back out of the top, never
    // through a thin floor and out below it.
    constexpr double kFloorBelow = 0.02;  // m
    const double t = s.def.plate.shape.thickness + kFloorBelow;
    b.plate_floor = world.addStaticCylinder("plate/floor", s.def.plate.shape.inner_radius, t,
                                            T_plate * Eigen::Translation3d(0, 0, -t / 2));
    b.plate = world.addStaticMesh("plate", rest, T_plate);
  } else {
    b.plate = world.addStaticMesh("plate", s.plate_regions, T_plate);
  }
  b.head = world.addStaticMesh("head", s.head_regions, s.def.head.pose.transform());
  if (s.def.arm.utensil_contact.stiffness > 0) {  // the flexible utensils on the plate and the table
    std::vector<BodyId> surfaces{b.table, b.plate};
    if (b.plate_floor.valid()) surfaces.push_back(b.plate_floor);
    std::vector<std::string> utensils;  // those the arm's model has (another URDF may have none)
    for (const char* name : {"spoon", "pusher"})
      if (s.arm.linkIndex(name) > 0) utensils.push_back(name);
    if (Status st = world.setSoftContacts(b.robot, utensils, surfaces, s.def.arm.utensil_contact.stiffness,
                                          s.def.arm.utensil_contact.damping);
        !st.ok())
      return fail(s.def.source, "arm.utensil_stiffness: " + st.error().message);
  }
  if (s.def.head.contact.stiffness > 0) world.setContactCompliance(b.head, s.def.head.contact.stiffness, s.def.head.contact.damping);
  return b;
}

}  // namespace feedsim
