// Scenes: where the arm, table, plate and user's head are. A scene file is a Lua chunk that
// returns a table (assets/scenes/default.lua); every field has a default (SceneDef) and is
// checked with a message naming the file and the field. Frames: world z up, metres, radians.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Geometry>

#include "feedsim/error.hpp"
#include "feedsim/food.hpp"
#include "feedsim/limits.hpp"
#include "feedsim/physics.hpp"
#include "feedsim/plate.hpp"

namespace feedsim {

// A pose written in a scene as { xyz = {x, y, z}, rpy = {roll, pitch, yaw} } (m, rad).
struct PoseDef {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)
  Eigen::Isometry3d transform() const;
};

// A contact compliance (PhysicsWorld::setContactCompliance, setSoftContacts), per Bullet manifold of a contact.
struct ComplianceDef {
  double stiffness = 0.0;  // N/m; 0 = rigid
  double damping = 0.0;    // N s/m
};

struct ArmDef {
  std::string urdf = "assets/jaco/j2n6s300.urdf";  // model file (scene-relative or project-relative)
  std::vector<std::string> package_paths;          // folders for package:// mesh URIs
  PoseDef mount;                                   // T_world_root: the arm base on the wheelchair
  std::vector<double> home;                        // joint positions at start (rad), size nq; empty = zeros
  // The utensils' flexibility against the plate and the table (PhysicsWorld::setSoftContacts), per
  // contact point: stiffness 0 = rigid (docs/motion.md §5.7).
  ComplianceDef utensil_contact{5000.0, 100.0};
};

struct TableDef {
  Eigen::Vector3d size{0.8, 1.2, 0.03};  // full extents (m): depth along x, width along y, thickness
  PoseDef top;                           // pose of the centre of the top surface
  ComplianceDef contact;                 // rigid by default; a table mat would be ~5e4 N/m, 300 N s/m (docs/report.md § Invariance)
};

struct PlateSceneDef {
  PlateDef shape;                        // generated plate (plate.hpp)
  std::string mesh;                      // optional mesh file instead of the generated plate
  PoseDef pose;                          // plate frame: centre of the floor top, z up
};

struct HeadDef {
  std::string mesh = "assets/head/head.obj";  // regions "head", "face", "mouth"
  PoseDef pose;                               // head frame: head centre, +x where the face looks
  PoseDef mouth{Eigen::Vector3d(0.095, 0.0, -0.045), Eigen::Vector3d::Zero()};  // mouth frame in the head frame (+x out of the mouth); default: assets/head/head.obj's lips
  ComplianceDef contact;                      // rigid by default; soft tissue would be ~1000 N/m, 30 N s/m (docs/report.md § Invariance)
};

// How the user works the three buttons, and the thresholds of the feeding mode (paper Section IV).
struct UserDef {
  std::string mode = "hold";          // "hold": the arm moves only while a button is held; "toggle": a press starts a step, another stops it (Section VII.B)
  double mouth_height = 0.25;         // m above the plate floor: Record higher than this registers the mouth
  double vertical_tolerance_deg = 20.0;  // Record with the pusher (the hand's axis) within this of straight down registers the plate centre
  // m in [0, 0.1]: edge points are recorded with the spoon tip this far above the plate floor
  // (over the wall's foot); without a centre press the floor is their mean height minus this
  double edge_height = 0.025;
  double fit_max_rms = 0.003;         // m in (0, 0.02]: an edge point that leaves the plate fit's rms residual above this is refused, the last fit kept
  double clear_hold_s = 2.0;          // s in (0, 10]: a Record press at the edge held this long clears the edge points and the radius they gave
  double mouth_slow_speed = 0.06;     // m/s: speed on the last mouth_slow_radius of the way to the mouth
  double mouth_slow_radius = 0.10;    // m
  std::string profile;                // user profile file (the recorded mouth is saved and reused); empty = none
  std::string jog_frame = "tool";     // jog keys move along the "tool" frame's axes (as Kinova's joystick) or the "world" axes
  double jog_speed = 0.05;            // m/s of a linear jog key
  double jog_angular_speed = 0.35;    // rad/s of an angular jog key
  double move_speed = 0.15;           // m/s cap of the sequencer's moves (to the plate, to the mouth, to the bottom); the limits still apply
  double scoop_spacing = 0.02;        // m between successive scoop targets (the sideways pattern of Fig. 2)
  double scoop_margin = 0.035;        // m: scoop targets stay this far inside the plate's inner radius
  bool scoop_compliant = true;        // the scoop reaches down for the floor and rides it (limits.press_*; docs/motion.md §5.7)
  double scoop_clearance = 0.0;       // m: the spoon tip's height where the scoop curve ends, above the recorded plate centre, in [-0.01, 0.05]
  double scoop_depth = 0.005;         // m in (0, 0.01]: how far the scoop curve goes down (eq. 9's 5 mm; motion::ScoopDef::depth)
  double scoop_length = 0.02;         // m in [0.01, 0.05]: how far it goes forward, to where the spoon is level (eq. 9's 2 cm)
  double regroup_clearance = 0.03;    // m: the regroup arc's radius is the plate's inner radius minus this
  double regroup_speed = 0.05;        // m/s along the regroup arc
  double regroup_height = 0.002;      // m: the pusher tip's height above the recorded plate floor on the regroup arcs, in [-0.005, 0.02]
  // m: after each regroup arc the pusher, turned to face the centre, pushes the food it gathered
  // straight in until its tip is this far from the centre; < 0 = no inward push (the paper's arcs alone)
  double regroup_sweep_to = -1.0;
  double regroup_blade_angle_deg = 0.0;  // deg in (-60, 60): the blade's outer end ahead of perpendicular to the edge on the arcs (ploughs food inwards); 0 = the paper's
  int regroup_passes = 1;             // regroup sequences per third Gather press; extra passes shrink the radius (Section VII.A)
  double regroup_pass_step = 0.015;   // m: radius decrease of each extra pass
  // m, world: where the simulated user's Record of the plate centre lands off the true centre
  // (scenario helpers only: session/user.lua; each component within ±0.05); zero = exactly on it
  Eigen::Vector3d record_error = Eigen::Vector3d::Zero();
};

// The safety monitor (Session): it stops the arm, recording a safety_stop event, when any arm
// link or the tool holder touches the head, or a utensil presses on the head or the face harder
// than head_force_n, or on the mouth harder than mouth_force_n.
struct SafetyDef {
  bool enabled = true;
  double head_force_n = 10.0;   // N: utensil on head/face
  double mouth_force_n = 2.0;   // N: utensil on head/mouth (eating touches the lips)
};

// The physics simulation of the scene (docs/performance.md §2).
struct PhysicsSceneDef {
  // s: one physics step; the 10 ms control tick must be a whole number of steps. Forces are
  // sensor-style (contacts.hpp), so they do not depend on it. 3⅓ ms (three a tick):
  // docs/performance.md §2.
  double step_s = kDefaultPhysicsStep;
  // The Bullet settings a scene may change; their defaults are PhysicsDef's (physics.hpp).
  double contact_breaking_threshold = PhysicsDef{}.contact_breaking_threshold;  // m
  bool merge_fixed_links = PhysicsDef{}.merge_fixed_links;
  bool cached_arm_rows = PhysicsDef{}.cached_arm_rows;
  int solver_iterations = PhysicsDef{}.solver_iterations;
  double split_impulse_depth = PhysicsDef{}.split_impulse_depth;  // m
};
constexpr double kControlTick = 0.01;  // s: the controller's tick (100 Hz, as Kinova's Cartesian velocity interface)

// How the interactive viewer (`feedsim view`, docs/viewer.md) shows the scene and which keys it
// reads; no effect on a headless run or its trace.
struct ViewerDef {
  std::vector<std::pair<std::string, std::string>> keys;  // action -> key name ({"eat", "E"}), overriding the defaults; sorted by action
  std::string camera = "side";                            // starting camera: "side", "top" or "user"
};

struct SceneDef {
  std::string name = "scene";
  std::string source;                    // file it was read from
  std::string dir;                       // folder of that file
  int seed = 1;                          // random seed for everything random in a run
  ArmDef arm;
  TableDef table;
  PlateSceneDef plate;
  HeadDef head;
  ControlLimits limits;                  // the arm's Cartesian limits (limits.hpp)
  UserDef user;
  SafetyDef safety;
  FoodDef food;                          // the meal on the plate (food.hpp)
  ViewerDef viewer;                      // the interactive viewer's keys and camera
  PhysicsSceneDef physics;               // the physics step
  // Folders the files the scene names must stay in, their symbolic links followed: its URDF's
  // meshes (compileScene); empty = anywhere (--allow-io, or a SceneDef built in C++). A scene
  // file read without --allow-io gets its own folder and the data folder.
  std::vector<std::string> confine_to;

  // Resolves a path written in the scene (resolvePath from the scene's folder).
  std::string resolve(const std::string& path) const;
  // Mouth frame in the world.
  Eigen::Isometry3d mouthPose() const { return head.pose.transform() * head.mouth.transform(); }
};

// A path written in a file of folder `dir`: absolute (or empty) as is; else relative to `dir` when
// that file exists, else relative to the data folder (dataDir(), data_dir.hpp).
std::string resolvePath(const std::string& dir, const std::string& path);
// A path named by a file we did not write (a scene, a scenario, a key log), usable without
// --allow-io: relative, without "..", and `resolved` (the file it names), its symbolic links
// followed, below one of `folders` (none given: not checked).
// Error: "WHAT 'PATH': must be a relative path without '..' (absolute paths and '..' need --allow-io)".
Status checkConfinedPath(const std::string& path, const std::string& what, const std::string& resolved = "",
                         const std::vector<std::string>& folders = {});

// One scene field set from outside the scene file: a scenario's set_scene(), a key log's
// "# set:" header. `field` is the dotted path of the scene table ("user.mode", "plate.pose.xyz").
struct SceneSetting {
  using Value = std::variant<double, bool, std::string, std::vector<double>>;
  std::string field;
  Value value;
  bool operator==(const SceneSetting&) const = default;
};
// "FIELD = LITERAL" with LITERAL as Lua text: 0.13, true, "toggle", {0.5, 0, 0.75} (numbers
// shortest round-trip, so parseSceneSetting(formatSceneSetting(s)) == s bit for bit).
std::string formatSceneSetting(const SceneSetting& setting);
// Parses "FIELD = LITERAL"; errors say what is wrong ("expected FIELD = VALUE", "bad value ...").
Result<SceneSetting> parseSceneSetting(std::string_view text);

// How a scene file is read. Without allow_io the files it names (arm.urdf, arm.package_paths,
// plate.mesh, head.mesh) must be relative paths without ".." that stay, symbolic links followed,
// in the scene's folder or the data folder, and so must its URDF's meshes (SceneDef::confine_to).
struct SceneLoadOptions {
  bool allow_io = false;                    // --allow-io: they may be anywhere
  std::vector<std::string> trusted_fields;  // fields set from the command line (--set): not confined
};

// Reads a scene file. Errors: "scene.lua:12: syntax error ..." for Lua errors,
// "scene.lua: plate.inner_radius must be > 0 (got -1)" for bad fields, and unknown fields are
// errors ("scene.lua: unknown field 'plate.raduis'").
Result<SceneDef> loadSceneFile(const std::string& path);
// The same with `settings` applied, in order, to the file's table before it is checked; a
// setting through a field that is not a table is an error naming it.
Result<SceneDef> loadSceneFile(const std::string& path, const std::vector<SceneSetting>& settings);
Result<SceneDef> loadSceneFile(const std::string& path, const std::vector<SceneSetting>& settings,
                               const SceneLoadOptions& options);
// The fields of a scene that name files (arm.urdf, arm.package_paths and its elements, plate.mesh,
// head.mesh): what a scene setting from a scenario or a key log may only set to a confined path.
bool isScenePathField(const std::string& field);
// A setting from a file we did not write (a scenario's set_scene, a key log's "# set:", a sweep
// spec's values), usable without --allow-io: a scene file field as checkConfinedPath(PATH, what),
// a user.profile also below `folder` (the one it is read from; "" = "."). Other fields: no check.
Status checkConfinedSetting(const std::string& field, const SceneSetting::Value& value, const std::string& what,
                            const std::string& folder);

// The project's default scene, assets/scenes/default.lua.
std::string defaultScenePath();

}  // namespace feedsim
