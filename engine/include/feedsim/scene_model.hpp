// A compiled scene: the scene definition with everything it names loaded and checked (robot
// model, plate and head meshes, home joint vector). Immutable; populateWorld() builds state.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "feedsim/controller.hpp"
#include "feedsim/error.hpp"
#include "feedsim/geom.hpp"
#include "feedsim/model.hpp"
#include "feedsim/physics.hpp"
#include "feedsim/scene.hpp"
#include "feedsim/trajectory.hpp"

namespace feedsim {

struct SceneModel {
  SceneDef def;
  RobotModel arm;                            // the arm's model
  Eigen::VectorXd home;                      // home joint positions (size arm.nq, rad)
  std::vector<geom::TriMesh> plate_regions;  // in the plate frame: "floor", "wall", "rim"
  std::vector<geom::TriMesh> head_regions;   // in the head frame: "head", "face", "mouth"
};

// Loads the arm (URDF + meshes), the plate (generated, or its mesh) and the head; checks that
// arm.home has one value per actuated joint inside the joint limits.
Result<SceneModel> compileScene(const SceneDef& def);

// The world settings a scene asks for: defaults, with the force sensor's period = the control tick
// and Bullet's contact pools sized for the food (4 per particle + 1024, at least the default 4096).
PhysicsDef physicsDef(const SceneDef& def);
// The controller settings a scene asks for: its limits, its physics step, the 10 ms control tick.
ControllerDef controllerDef(const SceneDef& def);
// The scoop curve a scene asks for: user.scoop_depth and user.scoop_length (m), the default speed and lift.
motion::ScoopDef scoopDef(const SceneDef& def);

// The head, the plate and the table do not overlap the arm's collision shapes' boxes (shrunk by
// 2 mm) in the home pose. Error: "scene.lua: head overlaps the arm's link 'L' in the home pose
// (at x, y, z m); move the head or the arm's mount". Runs (feedsim run, replay) check it before
// their session starts.
Status checkHomeClearance(const SceneModel& scene);

// Ids of the bodies populateWorld() created.
struct SceneBodies {
  RobotId robot;
  BodyId table, plate, head;      // static bodies
  BodyId plate_floor;             // a generated plate's floor (cylinder "plate/floor"); invalid for a mesh plate
};

// Adds the arm at its mount in the home pose, the table, the plate and the head to `world`.
// A generated plate's floor is a cylinder body "plate/floor" (its wall and rim stay a mesh).
Result<SceneBodies> populateWorld(const SceneModel& scene, PhysicsWorld& world);

}  // namespace feedsim
