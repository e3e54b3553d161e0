// The scene's fields, each declared once (feedsim/scene_fields.hpp), and what is made of them:
// the rule text, the range check, the docs table.
#include "feedsim/scene_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "feedsim/number_text.hpp"
#include "scene/overloaded.hpp"

namespace feedsim {
namespace {

// The field reached from a SceneDef through the members M...: ref<&SceneDef::user, &UserDef::mode>.
template <auto... M>
SceneFieldRef ref(SceneDef& s) {
  return &(s.*....*M);
}

const char* kPlateCheck = "plate.hpp";
const char* kLimitsCheck = "limits.hpp";
const char* kFoodCheck = "food.hpp";

std::vector<SceneField> declare() {
  using S = SceneDef;
  using U = UserDef;
  return {
      {.name = "name", .at = ref<&S::name>, .doc = "the scene's name in reports; default: the file's stem"},
      {.name = "seed", .at = ref<&S::seed>, .lo = 0, .doc = "seeds everything random in a run (the food's jitter, the scenario's `math.random`); the scene file itself runs with `math.random` seeded with 0"},
      {.name = "arm.urdf", .at = ref<&S::arm, &ArmDef::urdf>, .doc = "the arm's model, must exist. Like every file a scene names (`arm.package_paths`, `plate.mesh`, `head.mesh`), without `--allow-io` a relative path without `..` that stays (symbolic links followed) in the scene's folder or the data folder, and so must the URDF's meshes (docs/reliability.md). The utensils are part of the model: our URDF carries the tool holder with the spoon and the pusher (links `spoon_tip`, `pusher_tip`, §5.4); the feeding mode needs those two tip frames"},
      {.name = "arm.package_paths", .at = ref<&S::arm, &ArmDef::package_paths>, .doc = "folders for `package://` mesh URIs, resolved like other paths"},
      {.name = "arm.mount", .at = ref<&S::arm, &ArmDef::mount>, .doc = "`T_world_root`: the arm base in the world"},
      {.name = "arm.home", .at = ref<&S::arm, &ArmDef::home>, .unit = "rad", .doc = "q at start (q order, §4), nq values each inside the joint limits (`compileScene`); {} = all zeros"},
      {.name = "arm.utensil_stiffness", .at = ref<&S::arm, &ArmDef::utensil_contact, &ComplianceDef::stiffness>, .lo = 0, .hi = 1e7, .unit = "N/m", .doc = "the utensils' flexibility: the spoon's and the pusher's contacts with the plate and the table are a spring with a damper (for each of Bullet's manifolds of the contact — one per convex piece of the utensil that touches — shared among its points by depth), so a utensil meeting the plate loads it over millimetres instead of within one physics step; their contacts with the food and the head stay rigid; 0 = rigid (docs/motion.md §5.7)"},
      {.name = "arm.utensil_damping", .at = ref<&S::arm, &ArmDef::utensil_contact, &ComplianceDef::damping>, .lo = 0, .hi = 1e5, .unit = "N s/m", .doc = "the damper of `arm.utensil_stiffness`"},
      {.name = "table.size", .at = ref<&S::table, &TableDef::size>, .lo = 0, .lo_open = true, .unit = "m", .doc = "full extents; the physics table is a box of this size whose top face is at `table.top`"},
      {.name = "table.top", .at = ref<&S::table, &TableDef::top>, .doc = "`T_world_table`: the centre of the top surface"},
      {.name = "table.contact_stiffness", .at = ref<&S::table, &TableDef::contact, &ComplianceDef::stiffness>, .lo = 0, .hi = 1e7, .unit = "N/m", .doc = "contacts with the table become a spring with a damper (for each of Bullet's manifolds of a contact, shared among its points by depth) instead of a rigid constraint, so their force follows the motion, not the physics step; 0 = rigid. A table mat, 5·10⁴ and 300, made `jog_into_table` invariant across steps but moved the default meal's outcome (docs/report.md § Invariance)"},
      {.name = "table.contact_damping", .at = ref<&S::table, &TableDef::contact, &ComplianceDef::damping>, .lo = 0, .hi = 1e5, .unit = "N s/m", .doc = "the damper of `table.contact_stiffness`"},
      {.name = "plate.inner_radius", .at = ref<&S::plate, &PlateSceneDef::shape, &PlateDef::inner_radius>, .unit = "m", .checked_by = kPlateCheck, .doc = "the generated plate's floor radius (the plates `plate_r080`, `plate_r105`, `plate_r130`: 0.080, 0.105, 0.130)"},
      {.name = "plate.rim_height", .at = ref<&S::plate, &PlateSceneDef::shape, &PlateDef::rim_height>, .unit = "m", .checked_by = kPlateCheck, .doc = "the rim's height above the floor"},
      {.name = "plate.wall_slope_deg", .at = ref<&S::plate, &PlateSceneDef::shape, &PlateDef::wall_slope_deg>, .unit = "deg", .checked_by = kPlateCheck, .doc = "the wall's slope from vertical"},
      {.name = "plate.thickness", .at = ref<&S::plate, &PlateSceneDef::shape, &PlateDef::thickness>, .unit = "m", .checked_by = kPlateCheck, .doc = "the floor's thickness"},
      {.name = "plate.rim_width", .at = ref<&S::plate, &PlateSceneDef::shape, &PlateDef::rim_width>, .unit = "m", .checked_by = kPlateCheck, .doc = "the rim's flat width"},
      {.name = "plate.mesh", .at = ref<&S::plate, &PlateSceneDef::mesh>, .doc = "a mesh file in the plate frame, loaded as regions; \"\" = the generated plate (`makePlate`)"},
      {.name = "plate.pose", .at = ref<&S::plate, &PlateSceneDef::pose>, .doc = "`T_world_plate`"},
      {.name = "limits.linear_speed", .at = ref<&S::limits, &ControlLimits::linear_speed>, .unit = "m/s", .checked_by = kLimitsCheck, .host = true, .doc = "the arm's Cartesian speed limit, in [0.04, 0.20] (the JACO's 15 cm/s)"},
      {.name = "limits.angular_speed", .at = ref<&S::limits, &ControlLimits::angular_speed>, .unit = "rad/s", .checked_by = kLimitsCheck, .host = true, .doc = "in (0, 1.07]"},
      {.name = "limits.linear_accel", .at = ref<&S::limits, &ControlLimits::linear_accel>, .unit = "m/s²", .checked_by = kLimitsCheck, .host = true, .doc = "in (0, 0.64]"},
      {.name = "limits.angular_accel", .at = ref<&S::limits, &ControlLimits::angular_accel>, .unit = "rad/s²", .checked_by = kLimitsCheck, .host = true, .doc = "in (0, 100]"},
      {.name = "limits.joint_limit_margin", .at = ref<&S::limits, &ControlLimits::joint_limit_margin>, .unit = "rad", .checked_by = kLimitsCheck, .doc = "commands towards a position limit slow down inside this, in (0, 1]"},
      {.name = "limits.contact_force_n", .at = ref<&S::limits, &ControlLimits::contact_force_n>, .unit = "N", .checked_by = kLimitsCheck, .doc = "the force limit on motions and jogs (the wrist sensor): a push into a contact stops within the control tick at half of it, and a motion pressing harder than it gives way; in [0, 1000], 0 = off (docs/motion.md §5.3)"},
      {.name = "limits.press_force_n", .at = ref<&S::limits, &ControlLimits::press_force_n>, .unit = "N", .checked_by = kLimitsCheck, .doc = "compliance: the feeding mode's scoop and regroup reach down for the plate floor and ride it, rising to the tip while the wrist sensor's upward force passes this; in [0, contact_force_n / 2], 0 = rigid (docs/motion.md §5.7)"},
      {.name = "limits.press_reach", .at = ref<&S::limits, &ControlLimits::press_reach>, .unit = "m", .checked_by = kLimitsCheck, .doc = "compliance: how far below its plan the scoop or the regroup reaches for the floor (the recorded plate's height tolerance); in [0, 0.05], 0 = rigid"},
      {.name = "limits.press_speed", .at = ref<&S::limits, &ControlLimits::press_speed>, .unit = "m/s", .checked_by = kLimitsCheck, .doc = "compliance: how fast the scoop or the regroup reaches down for the floor; in (0, 0.05]"},
      {.name = "limits.press_friction", .at = ref<&S::limits, &ControlLimits::press_friction>, .checked_by = kLimitsCheck, .doc = "compliance: riding the floor, a horizontal force on the tool up to this times the upward one is the floor's sliding friction, not a push into something, for the within-tick force stop; in [0, 2] (docs/motion.md §5.7)"},
      {.name = "user.mode", .at = ref<&S::user, &U::mode>, .choices = "hold|toggle", .host = true, .doc = "\"hold\": the arm moves only while a button is held; \"toggle\": a press starts a step, the next stops it (paper VII.B)"},
      {.name = "user.mouth_height", .at = ref<&S::user, &U::mouth_height>, .lo = 0, .lo_open = true, .unit = "m", .host = true, .doc = "above the plate floor: Record higher than this registers the mouth (paper IV)"},
      {.name = "user.vertical_tolerance_deg", .at = ref<&S::user, &U::vertical_tolerance_deg>, .lo = 0, .hi = 90, .lo_open = true, .hi_open = true, .unit = "deg", .host = true, .doc = "Record with the pusher (the hand's axis) within this of straight down registers the plate centre"},
      {.name = "user.mouth_slow_speed", .at = ref<&S::user, &U::mouth_slow_speed>, .lo = 0, .lo_open = true, .unit = "m/s", .host = true, .doc = "speed on the last `user.mouth_slow_radius` of the way to the mouth"},
      {.name = "user.mouth_slow_radius", .at = ref<&S::user, &U::mouth_slow_radius>, .lo = 0, .unit = "m", .host = true, .doc = "see `user.mouth_slow_speed`"},
      {.name = "user.edge_height", .at = ref<&S::user, &U::edge_height>, .lo = 0, .hi = 0.1, .unit = "m", .host = true, .doc = "how high above the plate floor the user records edge points (the spoon tip over the wall's foot, as `session/user.lua` does); without a centre press the floor is the edge points' mean height minus this, never their height itself"},
      {.name = "user.fit_max_rms", .at = ref<&S::user, &U::fit_max_rms>, .lo = 0, .hi = 0.02, .lo_open = true, .unit = "m", .host = true, .doc = "an edge point with which the circle fit's rms residual exceeds this is refused (event `refused`), and the last fit kept: a stray Record press cannot move the plate"},
      {.name = "user.clear_hold_s", .at = ref<&S::user, &U::clear_hold_s>, .lo = 0, .hi = 10, .lo_open = true, .unit = "s", .host = true, .doc = "Record held this long at the plate's edge clears the edge points (event `cleared`) and the radius they gave (a centre press's centre and floor stay)"},
      {.name = "user.profile", .at = ref<&S::user, &U::profile>, .doc = "user profile file (relative to the scene's folder): the recorded mouth and plate are saved there and reused (paper III.A.1); docs/formats.md §4; \"\" = none. The sequencer sees it as `profile.file`"},
      {.name = "user.jog_frame", .at = ref<&S::user, &U::jog_frame>, .choices = "tool|world", .host = true, .doc = "the jog keys move along the active utensil tip's axes (\"tool\", as Kinova's joystick) or the world axes"},
      {.name = "user.jog_speed", .at = ref<&S::user, &U::jog_speed>, .lo = 0, .lo_open = true, .unit = "m/s", .host = true, .doc = "a held linear jog key"},
      {.name = "user.jog_angular_speed", .at = ref<&S::user, &U::jog_angular_speed>, .lo = 0, .lo_open = true, .unit = "rad/s", .host = true, .doc = "a held angular jog key"},
      {.name = "user.move_speed", .at = ref<&S::user, &U::move_speed>, .lo = 0, .lo_open = true, .unit = "m/s", .host = true, .doc = "cap of the sequencer's moves (to the plate, the mouth, the plate's bottom); the arm's `limits` still apply"},
      {.name = "user.scoop_spacing", .at = ref<&S::user, &U::scoop_spacing>, .lo = 0, .lo_open = true, .unit = "m", .host = true, .doc = "between scoop targets of the sideways pattern (Fig. 2)"},
      {.name = "user.scoop_margin", .at = ref<&S::user, &U::scoop_margin>, .lo = 0, .unit = "m", .host = true, .doc = "how far every scoop stays inside the inner radius"},
      {.name = "user.scoop_compliant", .at = ref<&S::user, &U::scoop_compliant>, .host = true, .doc = "the scoop reaches down for the plate floor and rides it (`limits.press_*`, docs/motion.md §5.7); false: the paper's curve, rigid (the regroup rides the floor in both)"},
      {.name = "user.scoop_clearance", .at = ref<&S::user, &U::scoop_clearance>, .lo = -0.01, .hi = 0.05, .unit = "m", .host = true, .doc = "the spoon tip's height where the scoop curve ends (it starts `user.scoop_depth` higher), above the recorded plate centre. The simulated user records the centre with the pusher tip 3.1 mm above the floor; the scoop reaches down for the floor from there (`limits.press_reach`) and rides it, so a centre recorded up to 1 cm too high or too low still scoops the bottom layer; `normal_meal` uses 0.0005"},
      {.name = "user.scoop_depth", .at = ref<&S::user, &U::scoop_depth>, .lo = 0, .hi = 0.01, .lo_open = true, .unit = "m", .host = true, .doc = "how far the scoop curve goes down (eq. 9: 5 mm; `arm.scoop`'s `depth`): it starts this much above where it ends"},
      {.name = "user.scoop_length", .at = ref<&S::user, &U::scoop_length>, .lo = 0.01, .hi = 0.05, .unit = "m", .host = true, .doc = "how far the scoop curve goes forward, to where the spoon is level and lifts (eq. 9: 2 cm; `arm.scoop`'s `length`); the scoop targets keep it inside the plate"},
      {.name = "user.regroup_clearance", .at = ref<&S::user, &U::regroup_clearance>, .lo = 0, .unit = "m", .host = true, .doc = "the regroup arc's radius is the plate's inner radius minus this (the pusher blade's half width and its stem)"},
      {.name = "user.regroup_speed", .at = ref<&S::user, &U::regroup_speed>, .lo = 0, .lo_open = true, .unit = "m/s", .host = true, .doc = "along the regroup arc (eq. 10: it lasts πR/v)"},
      {.name = "user.regroup_height", .at = ref<&S::user, &U::regroup_height>, .lo = -0.005, .hi = 0.02, .unit = "m", .host = true, .doc = "the pusher tip's height on the regroup arcs above the recorded plate floor (recorded 3.1 mm above the real floor). The arc and its sweep reach down from there for the floor and ride it (`limits.press_reach`, docs/motion.md §5.7); rigid, at −0.003 the velocity-controlled pusher struck the floor (91 N for 0.05 s)"},
      {.name = "user.regroup_sweep_to", .at = ref<&S::user, &U::regroup_sweep_to>, .hi = 0.05, .unit = "m", .host = true, .doc = "after the regroup's last arc the pusher comes down behind the food piled past the arc's end, blade to the centre, and pushes it straight in until its tip is this far from the centre; < 0 = none (the paper's arcs alone). The default meal uses 0.02 (docs/feeding-mode.md §6)"},
      {.name = "user.regroup_blade_angle_deg", .at = ref<&S::user, &U::regroup_blade_angle_deg>, .lo = -60, .hi = 60, .lo_open = true, .hi_open = true, .unit = "deg", .host = true, .doc = "on the regroup arcs the blade's outer end runs this far ahead of perpendicular to the edge, so the blade ploughs the food inwards; 0 = the paper's. The default meal uses 45 with `user.regroup_clearance` 0.0226"},
      {.name = "user.regroup_passes", .at = ref<&S::user, &U::regroup_passes>, .lo = 1, .hi = 5, .host = true, .doc = "regroup sequences per third Gather press, each further one `user.regroup_pass_step` closer in (paper VII.A)"},
      {.name = "user.regroup_pass_step", .at = ref<&S::user, &U::regroup_pass_step>, .lo = 0, .unit = "m", .host = true, .doc = "the radius decrease of each extra regroup pass"},
      {.name = "user.record_error", .at = ref<&S::user, &U::record_error>, .lo = -0.05, .hi = 0.05, .unit = "m", .doc = "world: where the simulated user (`session.user`'s `record_plate_centre`, scenarios only) records the plate centre off the true one, a user who misjudges it (sweeps: docs/sweeps.md)"},
      {.name = "safety.enabled", .at = ref<&S::safety, &SafetyDef::enabled>, .doc = "the safety monitor (docs/feeding-mode.md §4): it stops the arm when an arm link or the tool holder touches the head, or a utensil presses the head or face harder than `safety.head_force_n` or the mouth harder than `safety.mouth_force_n`"},
      {.name = "safety.head_force_n", .at = ref<&S::safety, &SafetyDef::head_force_n>, .lo = 0, .lo_open = true, .unit = "N", .doc = "sensor-style force limit of a utensil on the head or face"},
      {.name = "safety.mouth_force_n", .at = ref<&S::safety, &SafetyDef::mouth_force_n>, .lo = 0, .lo_open = true, .unit = "N", .doc = "the same on the mouth (eating touches the lips)"},
      {.name = "food.volume_ml", .at = ref<&S::food, &FoodDef::volume_ml>, .unit = "mL", .checked_by = kFoodCheck, .doc = "food on the plate at start, in [0, 5000] (and at most 20,000 particles); 0 = no food. The paper's meal, 1.5 cups of oatmeal, is 350"},
      {.name = "food.diameter", .at = ref<&S::food, &FoodDef::diameter>, .unit = "m", .checked_by = kFoodCheck, .doc = "particle diameter, in [0.002, 0.02]"},
      {.name = "food.packing", .at = ref<&S::food, &FoodDef::packing>, .checked_by = kFoodCheck, .doc = "solid fraction of the heap, in (0.1, 0.74]: a particle stands for (π/6)·d³/packing of food (1,857 particles for 350 mL)"},
      {.name = "food.density", .at = ref<&S::food, &FoodDef::density>, .unit = "kg/m³", .checked_by = kFoodCheck, .doc = "a particle's mass is density × its volume (0.198 g), > 0"},
      {.name = "food.friction", .at = ref<&S::food, &FoodDef::friction>, .checked_by = kFoodCheck, .doc = "Coulomb coefficient, ≥ 0"},
      {.name = "food.rolling_friction", .at = ref<&S::food, &FoodDef::rolling_friction>, .unit = "m", .checked_by = kFoodCheck, .doc = "rolling resistance (Bullet's lever arm), ≥ 0"},
      {.name = "food.spinning_friction", .at = ref<&S::food, &FoodDef::spinning_friction>, .unit = "m", .checked_by = kFoodCheck, .doc = "spinning resistance, ≥ 0; it does not act against the arm's links (docs/food.md §1)"},
      {.name = "food.spread", .at = ref<&S::food, &FoodDef::spread>, .checked_by = kFoodCheck, .doc = "the heap's bottom radius as a share of the plate's inner radius, in (0, 1]"},
      {.name = "food.cohesion", .at = ref<&S::food, &FoodDef::cohesion>, .checked_by = kFoodCheck, .doc = "pull between touching particles and between a particle and the spoon, in particle weights, in [0, 20]; oatmeal is a paste, 0 = dry spheres"},
      {.name = "food.mouth_reach", .at = ref<&S::food, &FoodDef::mouth_reach>, .unit = "m", .checked_by = kFoodCheck, .doc = "food on the spoon this near the mouth is taken (delivered), > 0"},
      {.name = "food.utensil_proxies", .at = ref<&S::food, &FoodDef::utensil_proxies>, .doc = "true: the food touches the spoon and the pusher through rigid bodies welded to them (docs/performance.md §4); faster, but it changes the scoop, so it is off until the meal is tuned for it. The proxies are rigid bodies, which Bullet's split impulse pushes as it pushes the food: use them with `physics.split_impulse_depth` = 0.04"},
      {.name = "head.mesh", .at = ref<&S::head, &HeadDef::mesh>, .doc = "a mesh file in the head frame, loaded as regions (`head`, `face`, `mouth`)"},
      {.name = "head.contact_stiffness", .at = ref<&S::head, &HeadDef::contact, &ComplianceDef::stiffness>, .lo = 0, .hi = 1e7, .unit = "N/m", .doc = "as `table.contact_stiffness`, for the head; rigid by default. Soft tissue is of the order of 1000 N/m and 30 N s/m (docs/report.md § Invariance)"},
      {.name = "head.contact_damping", .at = ref<&S::head, &HeadDef::contact, &ComplianceDef::damping>, .lo = 0, .hi = 1e5, .unit = "N s/m", .doc = "the damper of `head.contact_stiffness`"},
      {.name = "head.pose", .at = ref<&S::head, &HeadDef::pose>, .doc = "`T_world_head`"},
      {.name = "head.mouth", .at = ref<&S::head, &HeadDef::mouth>, .doc = "`T_head_mouth`: by default the front of the lips of `assets/head/head.obj`; `SceneDef::mouthPose()` = `T_world_head · T_head_mouth`"},
      {.name = "physics.step_s", .at = ref<&S::physics, &PhysicsSceneDef::step_s>, .lo = 1e-4, .hi = kControlTick, .unit = "s", .doc = "one physics step; the 10 ms control tick must be a whole number of steps (0.003 is refused; 1/300, the default, is three). Forces are sensor-style (docs/report.md § Forces); docs/performance.md §2 gives the accuracy argument for the default"},
      {.name = "physics.contact_breaking_threshold", .at = ref<&S::physics, &PhysicsSceneDef::contact_breaking_threshold>, .lo = 1e-4, .hi = 0.02, .unit = "m", .doc = "Bullet's contact breaking threshold: how far apart two bodies' points stay in a contact (and are solved as speculative contacts), and how much every bounding box is padded. One value per process in Bullet: the last world made sets it. 1 mm, as the collision margin (docs/conventions.md §7, docs/performance.md §4)"},
      {.name = "physics.merge_fixed_links", .at = ref<&S::physics, &PhysicsSceneDef::merge_fixed_links>, .doc = "true: a link welded to its parent by a fixed joint (the end effector, the tool holder, the utensils and their tips) is part of its parent's Bullet body, so each contact row along the arm walks 6 Bullet links instead of 12; every link keeps its collider, its contacts' name and its pose. false: one Bullet link per URDF link, as URDF importers do (docs/performance.md §4)"},
      {.name = "physics.cached_arm_rows", .at = ref<&S::physics, &PhysicsSceneDef::cached_arm_rows>, .doc = "true: the rows of the arm's contacts with the food and the scene are set up from each touched link's joint twists and the arm's inverse mass matrix, taken once a solve, as Bullet's rows up to rounding; false: Bullet's two walks along the arm for every row (docs/performance.md §4)"},
      {.name = "physics.solver_iterations", .at = ref<&S::physics, &PhysicsSceneDef::solver_iterations>, .lo = 1, .hi = 200, .doc = "the constraint solver's iterations per physics step, for every row at once: the food's contacts, the arm's contact rows, its motors and its joint limits. The rows do not converge in 10, and the default meal's spill depends on it: at 2.5 ms without split impulse 2.9 % of its food at 10, 12 % at 8, 18 % at 12, 16 % at 20 (docs/performance.md §7)"},
      {.name = "physics.split_impulse_depth", .at = ref<&S::physics, &PhysicsSceneDef::split_impulse_depth>, .lo = 0, .hi = 1, .unit = "m", .doc = "a contact deeper than this has its depth corrected by position alone, without a velocity (Bullet's split impulse; the arm's contacts with moving bodies are pushed out the same way, the arm itself not, where `physics.cached_arm_rows` sets their rows up: docs/performance.md §2). Bullet's default is 0.04, which no millimetre contact reaches; 0.1 mm keeps the correction of the food's resting contacts from throwing it off the spoon"},
      {.name = "viewer.keys", .at = ref<&S::viewer, &ViewerDef::keys>, .doc = "the viewer's keys by action name, overriding the defaults: `{ eat = \"Enter\", [\"jog+x\"] = \"W\" }` (docs/viewer.md §2); no effect on a headless run"},
      {.name = "viewer.camera", .at = ref<&S::viewer, &ViewerDef::camera>, .choices = "side|top|user", .doc = "the viewer's starting camera (docs/viewer.md §4)"},
  };
}

std::vector<std::string> choiceList(const char* choices) {
  std::vector<std::string> out;
  std::string cur;
  for (const char* c = choices; *c; ++c) {
    if (*c == '|') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += *c;
    }
  }
  out.push_back(cur);
  return out;
}

// A range's bound as people write it: 0.0001, 10000000, -0.005 (not 1e-04).
std::string boundText(double x) {
  char buf[40];
  if (x == std::round(x) && std::abs(x) < 1e15) std::snprintf(buf, sizeof buf, "%.0f", x);
  else std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string numberRule(const SceneField& f, bool integer) {
  const bool lo = std::isfinite(f.lo), hi = std::isfinite(f.hi);
  if (lo && hi && integer) return "in " + boundText(f.lo) + ".." + boundText(f.hi);
  if (lo && hi)
    return std::string("in ") + (f.lo_open ? "(" : "[") + boundText(f.lo) + ", " + boundText(f.hi) + (f.hi_open ? ")" : "]");
  if (lo) return std::string(f.lo_open ? "> " : ">= ") + boundText(f.lo);
  if (hi) return std::string(f.hi_open ? "< " : "<= ") + boundText(f.hi);
  return "";
}

bool inRange(const SceneField& f, double v) {
  return std::isfinite(v) && (f.lo_open ? v > f.lo : v >= f.lo) && (f.hi_open ? v < f.hi : v <= f.hi);
}

std::string vecText(const Eigen::Vector3d& v) {
  return "{" + shortestNumber(v.x()) + ", " + shortestNumber(v.y()) + ", " + shortestNumber(v.z()) + "}";
}

}  // namespace

const std::vector<SceneField>& sceneFields() {
  static const std::vector<SceneField> fields = declare();
  return fields;
}

const SceneField* findSceneField(std::string_view name) {
  for (const SceneField& f : sceneFields())
    if (name == f.name) return &f;
  return nullptr;
}

std::string sceneFieldType(const SceneField& f) {
  SceneDef d;
  return std::visit(Overloaded{[](double*) { return std::string("number"); }, [](int*) { return std::string("integer"); },
                               [](bool*) { return std::string("boolean"); }, [](std::string*) { return std::string("string"); },
                               [](Eigen::Vector3d*) { return std::string("{x, y, z}"); },
                               [](PoseDef*) { return std::string("pose"); }, [](std::vector<double>*) { return std::string("{numbers}"); },
                               [](std::vector<std::string>*) { return std::string("{strings}"); },
                               [](StringMap*) { return std::string("{name = string}"); }},
                    f.at(d));
}

std::string sceneFieldDefault(const SceneField& f) {
  SceneDef d;
  auto list = [](const auto& v, auto text) {
    std::string s = "{";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + text(v[i]);
    return s + "}";
  };
  return std::visit(
      Overloaded{[](double* v) { return shortestNumber(*v); }, [](int* v) { return std::to_string(*v); },
                 [](bool* v) { return std::string(*v ? "true" : "false"); }, [](std::string* v) { return "\"" + *v + "\""; },
                 [](Eigen::Vector3d* v) { return vecText(*v); },
                 [](PoseDef* p) {
                   if (p->xyz.isZero() && p->rpy.isZero()) return std::string("identity");
                   return "xyz " + vecText(p->xyz) + ", rpy " + vecText(p->rpy);
                 },
                 [&](std::vector<double>* v) { return list(*v, [](double x) { return shortestNumber(x); }); },
                 [&](std::vector<std::string>* v) { return list(*v, [](const std::string& x) { return "\"" + x + "\""; }); },
                 [](StringMap* v) { return std::string(v->empty() ? "{}" : "{...}"); }},
      f.at(d));
}

std::string sceneFieldRule(const SceneField& f) {
  SceneDef d;
  const SceneFieldRef r = f.at(d);
  if (f.choices) {
    const std::vector<std::string> c = choiceList(f.choices);
    std::string s;
    for (std::size_t i = 0; i < c.size(); ++i) s += (i == 0 ? "" : i + 1 == c.size() ? " or " : ", ") + ("\"" + c[i] + "\"");
    return s;
  }
  if (std::holds_alternative<double*>(r)) return numberRule(f, false);
  if (std::holds_alternative<int*>(r)) return numberRule(f, true);
  if (std::holds_alternative<Eigen::Vector3d*>(r)) {
    const std::string rule = numberRule(f, false);
    return rule.empty() ? "" : "each component " + rule;
  }
  return "";
}

Status checkSceneField(const SceneField& f, SceneDef& def) {
  if (f.checked_by) return {};
  const SceneFieldRef r = f.at(def);
  std::string got;
  bool ok = true;
  if (double* const* v = std::get_if<double*>(&r)) {
    ok = inRange(f, **v);
    got = shortestNumber(**v);
  } else if (int* const* i = std::get_if<int*>(&r)) {
    ok = inRange(f, **i);
    got = std::to_string(**i);
  } else if (Eigen::Vector3d* const* e = std::get_if<Eigen::Vector3d*>(&r)) {
    ok = inRange(f, (*e)->x()) && inRange(f, (*e)->y()) && inRange(f, (*e)->z());
    got = vecText(**e);
  } else if (std::string* const* s = std::get_if<std::string*>(&r); s && f.choices) {
    const std::vector<std::string> c = choiceList(f.choices);
    ok = std::find(c.begin(), c.end(), **s) != c.end();
    got = "\"" + **s + "\"";
  }
  if (ok) return {};
  const std::string unit = *f.unit ? std::string(f.unit) + "; " : "";
  return Error{std::string(f.name) + " must be " + sceneFieldRule(f) + " (" + unit + "got " + got + ")"};
}

std::string sceneFieldsMarkdown() {
  std::string s = "| field | type | default | range or values | unit | sequencer | meaning |\n|---|---|---|---|---|---|---|\n";
  for (const SceneField& f : sceneFields()) {
    std::string rule = f.checked_by ? std::string("`validate` (") + f.checked_by + ")" : sceneFieldRule(f);
    std::string def = sceneFieldDefault(f);
    for (std::string* cell : {&rule, &def}) {
      std::string escaped;
      for (char c : *cell) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
      *cell = escaped;
    }
    s += std::string("| `") + f.name + "` | " + sceneFieldType(f) + " | `" + def + "` | " + rule + " | " + f.unit + " | " +
         (f.host ? "yes" : "") + " | " + f.doc + " |\n";
  }
  return s;
}

}  // namespace feedsim
