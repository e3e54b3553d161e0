// Scenes: the default scene is sensible and reachable; bad scene files give errors that name the
// file, the line (Lua errors) or the field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <tuple>
#include <type_traits>
#include <sstream>

#include "feedsim/data_dir.hpp"
#include "feedsim/kinematics.hpp"
#include "feedsim/scene_fields.hpp"
#include "feedsim/scene_model.hpp"
#include "feedsim/urdf.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

TEST(Scene, DefaultSceneLoadsCompilesAndPopulatesAWorld) {
  auto def = loadSceneFile(defaultScenePath());
  ASSERT_TRUE(def) << def.error().message;
  auto s = compileScene(def.value());
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->arm.nq, 6);
  EXPECT_EQ(s->plate_regions.size(), 3u);
  ASSERT_EQ(s->head_regions.size(), 3u);
  EXPECT_EQ(s->head_regions[2].name, "mouth");
  PhysicsWorld world;
  auto b = populateWorld(s.value(), world);
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_EQ(world.staticBodyCount(), 4);  // table, plate floor (a cylinder), plate wall and rim, head
  EXPECT_EQ(world.bodyName(b->plate_floor), "plate/floor");
  EXPECT_TRUE(world.jointPositions(b->robot).isApprox(s->home));
}

// Bullet pools the contacts the food will make, so that they are not each a heap allocation (the soak).
TEST(Scene, ContactPoolsAreSizedForTheFood) {
  auto def = loadSceneFile(defaultScenePath());
  ASSERT_TRUE(def) << def.error().message;
  EXPECT_EQ(physicsDef(def.value()).contact_pool_size, 4096) << "no food: Bullet's default";
  def->food.volume_ml = 350.0;
  const int n = foodParticleCount(def->food);
  EXPECT_EQ(n, 1857);
  EXPECT_EQ(physicsDef(def.value()).contact_pool_size, 4 * n + 1024);
  def->food.volume_ml = 20.0;  // a little food: still the default
  EXPECT_EQ(physicsDef(def.value()).contact_pool_size, 4096);
}

TEST(Scene, DefaultSceneIsSensible) {
  const SceneDef d = loadSceneFile(defaultScenePath()).value();
  // The plate sits on the table: its floor top is the table top plus the plate's thickness.
  EXPECT_NEAR(d.plate.pose.xyz.z(), d.table.top.xyz.z() + d.plate.shape.thickness, 1e-9);
  // The plate lies on the table top.
  const Eigen::Vector3d rel = d.plate.pose.xyz - d.table.top.xyz;
  const double r = plateTopRadius(d.plate.shape) + d.plate.shape.rim_width;
  EXPECT_LT(std::abs(rel.x()) + r, d.table.size.x() / 2);
  EXPECT_LT(std::abs(rel.y()) + r, d.table.size.y() / 2);
  // The mouth is well above the plate (the Record rule's height threshold relies on it), the
  // head is above the table top, and the arm base is beside the user, behind the table edge.
  EXPECT_GT(d.mouthPose().translation().z() - d.plate.pose.xyz.z(), 0.3);
  EXPECT_GT(d.head.pose.xyz.z() - 0.35, d.table.top.xyz.z());
  EXPECT_LT(d.arm.mount.xyz.x(), d.table.top.xyz.x() - d.table.size.x() / 2);
  EXPECT_LT(d.arm.mount.xyz.y(), -0.2);
  // The rim is at least as high as the utensil heads (paper, Section III.A.3): bowl 12 mm, blade 30 mm.
  EXPECT_GE(d.plate.shape.rim_height, 0.030);
}

TEST(Scene, PlateAndMouthAreReachableFromHome) {
  const SceneModel s = compileScene(loadSceneFile(defaultScenePath()).value()).value();
  const RobotModel& m = s.arm;
  const int tip = m.linkIndex("spoon_tip");
  ASSERT_GE(tip, 0);
  const Eigen::Isometry3d T_world_root = s.def.arm.mount.transform();
  KinematicsData data;
  forwardKinematics(m, s.home, data);
  const Eigen::Vector3d tip_home = T_world_root * data.T_root_link[static_cast<size_t>(tip)].translation();
  EXPECT_NEAR(tip_home.x(), s.def.plate.pose.xyz.x(), 0.01);
  EXPECT_NEAR(tip_home.y(), s.def.plate.pose.xyz.y(), 0.01);
  EXPECT_NEAR(tip_home.z() - s.def.plate.pose.xyz.z(), 0.10, 0.01);
  // Every point of the plate's floor within 7 cm of the centre, spoon tip down there, position only.
  IkOptions pos;
  pos.orientation = false;
  for (int k = 0; k < 8; ++k) {
    const double a = k * M_PI / 4;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = s.def.plate.pose.xyz + Eigen::Vector3d(0.07 * std::cos(a), 0.07 * std::sin(a), 0.008);
    EXPECT_TRUE(solveIk(m, tip, T_world_root.inverse() * T, s.home, pos).ok()) << "plate point " << k;
  }
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  M.translation() = s.def.mouthPose().translation();
  EXPECT_TRUE(solveIkMultiStart(m, tip, T_world_root.inverse() * M, s.home, pos).ok()) << "mouth";
}

TEST(Scene, DemoPrintsTheSummaryAndReach) {
  const auto r = test::run("feedsim", "demo");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  for (const char* s : {"scene 'default'", "6 actuated joints", "4 static bodies", "scoop        reachable",
                        "mouth        reachable"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

struct BadScene : ::testing::Test {
  std::string dir = test::tempDir();
  Result<SceneDef> load(const std::string& text) { return loadSceneFile(test::writeFile(dir + "/s.lua", text)); }
  void expectError(const std::string& text, const std::string& message) {
    auto r = load(text);
    ASSERT_FALSE(r.ok()) << "accepted: " << text;
    EXPECT_NE(r.error().message.find(message), std::string::npos) << r.error().message;
  }
};

TEST_F(BadScene, EmptyTableTakesAllDefaults) {
  auto r = load("return {}");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->plate.shape.inner_radius, PlateDef{}.inner_radius);
  EXPECT_EQ(r->arm.urdf, "assets/jaco/j2n6s300.urdf");
  EXPECT_TRUE(compileScene(r.value()).ok());
}

TEST_F(BadScene, ErrorsNameTheFileAndField) {
  expectError("return { plate = { raduis = 0.1 } }", "s.lua: unknown field 'plate.raduis'");
  expectError("return { plate = { inner_radius = 'big' } }", "s.lua: plate.inner_radius must be a number (got string)");
  expectError("return { plate = { inner_radius = -0.1 } }", "plate.inner_radius must be > 0");
  expectError("return { table = { size = { 1, 2 } } }", "s.lua: table.size must have 3 numbers {x, y, z} (got 2)");
  expectError("return { head = { pose = { xyz = { 0, 0, 'x' } } } }", "s.lua: head.pose.xyz[3] must be a finite number");
  expectError("return { seed = 1.5 }", "s.lua: seed must be an integer");
  expectError("return { arm = { urdf = 'nothere.urdf' } }", "s.lua: arm.urdf: file 'nothere.urdf' not found");
  expectError("return 42", "s.lua: the scene must be a table (got number)");
  expectError("return { 1, 2 }", "must have only named fields");
}

// The files a scene names (and its URDF's meshes) stay in its folder or the data folder unless
// --allow-io (SceneLoadOptions::allow_io); C++ callers of loadUrdfFile are not confined.
TEST_F(BadScene, TheFilesASceneNamesStayInItsOrTheDataFolder) {
  const std::string head = dataPath("assets/head/head.obj");
  expectError("return { arm = { urdf = '" + dataPath("assets/jaco/j2n6s300.urdf") + "' } }",
              "s.lua: arm.urdf '" + dataPath("assets/jaco/j2n6s300.urdf") +
                  "': must be a relative path without '..' (absolute paths and '..' need --allow-io)");
  expectError("return { head = { mesh = '../x/head.obj' } }", "s.lua: head.mesh '../x/head.obj': must be a relative path");
  expectError("return { plate = { mesh = '/etc/passwd' } }", "s.lua: plate.mesh '/etc/passwd': must be a relative path");
  expectError("return { arm = { package_paths = { 'ok', '/etc' } } }", "s.lua: arm.package_paths '/etc': must be a relative path");
  // a symbolic link leading out of both folders
  const std::string elsewhere = test::tempDir();
  test::writeFile(elsewhere + "/head.obj", test::readFile(head));
  std::filesystem::create_directory_symlink(elsewhere, dir + "/out");
  expectError("return { head = { mesh = 'out/head.obj' } }",
              "s.lua: head.mesh 'out/head.obj': leads outside its folder (through a symbolic link) to " +
                  std::filesystem::canonical(elsewhere).string() + "/head.obj (needs --allow-io)");
  // --allow-io, and a field the command line set (--set), are not confined
  const std::string path = test::writeFile(dir + "/s.lua", "return { head = { mesh = '" + elsewhere + "/head.obj' } }");
  auto trusted = loadSceneFile(path, {}, SceneLoadOptions{true, {}});
  ASSERT_TRUE(trusted) << trusted.error().message;
  EXPECT_TRUE(trusted->confine_to.empty());
  EXPECT_TRUE(compileScene(trusted.value()));
  auto set = loadSceneFile(test::writeFile(dir + "/t.lua", "return {}"), {{"head.mesh", elsewhere + "/head.obj"}},
                           SceneLoadOptions{false, {"head.mesh"}});
  ASSERT_TRUE(set) << set.error().message;
  EXPECT_FALSE(loadSceneFile(dir + "/t.lua", {{"head.mesh", elsewhere + "/head.obj"}}));
  // a URDF in the scene's folder whose mesh leads out: refused when the scene is compiled
  test::writeFile(dir + "/r.urdf", "<robot name='r'><link name='a'><visual><geometry><mesh filename='" + elsewhere +
                                       "/head.obj'/></geometry></visual></link></robot>\n");
  auto arm = load("return { arm = { urdf = 'r.urdf' } }");
  ASSERT_TRUE(arm) << arm.error().message;
  auto compiled = compileScene(arm.value());
  ASSERT_FALSE(compiled);
  EXPECT_NE(compiled.error().message.find("s.lua: arm.urdf: " + dir + "/r.urdf:1: <link name=\"a\">: mesh '" + elsewhere +
                                          "/head.obj' leads outside the allowed folders to "),
            std::string::npos)
      << compiled.error().message;
  arm->confine_to.clear();  // as --allow-io
  EXPECT_TRUE(compileScene(arm.value())) << compileScene(arm.value()).error().message;
  // the URDF's own folder and relative meshes inside it are fine; so is the loader called from C++
  test::writeFile(dir + "/m.obj", test::readFile(head));
  test::writeFile(dir + "/r.urdf", "<robot name='r'><link name='a'><visual><geometry><mesh filename='m.obj'/></geometry></visual></link></robot>\n");
  EXPECT_TRUE(compileScene(load("return { arm = { urdf = 'r.urdf' } }").value()));
  if (!test::kinovaFixture().empty()) {
    UrdfOptions kinova;
    kinova.packages.dirs = {test::kinovaFixture()};
    EXPECT_TRUE(loadUrdfFile(test::kinovaUrdf(), kinova));
  }
}

TEST_F(BadScene, AHugeStringUnderTheMemoryCapNamesTheLine) {
  expectError("local s = 'x'\nfor i = 1, 40 do s = s .. s end\nreturn {}",
              dir + "/s.lua:2: Lua memory limit of 256 MB exceeded (not enough memory)");
}

TEST_F(BadScene, MathRandomIsReproducibleAndDefaultsAreSensible) {
  const std::string text = "return { seed = math.random(1, 1000000) }";
  auto a = load(text), b = load(text);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->seed, b->seed);
  // Without a head.mouth field the mouth is at the lips of assets/head/head.obj, not inside the skull.
  EXPECT_TRUE(a->head.mouth.xyz.isApprox(Eigen::Vector3d(0.095, 0.0, -0.045)));
}

TEST_F(BadScene, LimitsAndUserSettingsAreReadAndChecked) {
  auto r = load("return { limits = { linear_speed = 0.10 }, user = { mode = 'toggle', mouth_height = 0.3 } }");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->limits.linear_speed, 0.10);
  EXPECT_EQ(r->limits.linear_accel, ControlLimits{}.linear_accel);
  EXPECT_EQ(r->user.mode, "toggle");
  EXPECT_EQ(r->user.mouth_height, 0.3);
  expectError("return { limits = { linear_speed = 0.3 } }", "s.lua: limits.linear_speed must be in [0.04, 0.2] (got 0.3)");
  expectError("return { limits = { linear_accel = 1 } }", "s.lua: limits.linear_accel must be in (0, 0.64]");
  expectError("return { limits = { top_speed = 1 } }", "s.lua: unknown field 'limits.top_speed'");
  expectError("return { user = { mode = 'press' } }", "s.lua: user.mode must be \"hold\" or \"toggle\" (got \"press\")");
  expectError("return { user = { vertical_tolerance_deg = 95 } }", "s.lua: user.vertical_tolerance_deg must be in (0, 90)");
  expectError("return { user = { edge_height = -0.01 } }", "s.lua: user.edge_height must be in [0, 0.1]");
  expectError("return { user = { fit_max_rms = 0 } }", "s.lua: user.fit_max_rms must be in (0, 0.02]");
  expectError("return { user = { clear_hold_s = 11 } }", "s.lua: user.clear_hold_s must be in (0, 10]");
  expectError("return { user = { mouth_height = -1 } }", "s.lua: user.mouth_height must be > 0");
  expectError("return { user = { jog_frame = 'base' } }", "s.lua: user.jog_frame must be \"tool\" or \"world\" (got \"base\")");
  expectError("return { user = { regroup_passes = 0 } }", "s.lua: user.regroup_passes must be in 1..5");
  expectError("return { user = { scoop_spacing = 0 } }", "s.lua: user.scoop_spacing must be > 0");
  expectError("return { user = { regroup_clearance = -0.01 } }", "s.lua: user.regroup_clearance must be >= 0 (m; got -0.01)");
  expectError("return { user = { regroup_sweep_to = 0.06 } }", "s.lua: user.regroup_sweep_to must be <= 0.05 (m; got 0.06)");
  expectError("return { user = { regroup_height = 0.03 } }", "s.lua: user.regroup_height must be in [-0.005, 0.02] (m; got 0.03)");
  // The physics step: a whole number of steps per 10 ms control tick.
  auto step = load("return { physics = { step_s = 0.0025 } }");
  ASSERT_TRUE(step) << step.error().message;
  EXPECT_EQ(step->physics.step_s, 0.0025);
  EXPECT_EQ(controllerDef(step.value()).physics_dt, 0.0025);
  EXPECT_EQ(controllerDef(step.value()).control_dt, 0.01);
  expectError("return { physics = { step_s = 0.003 } }",
              "s.lua: physics.step_s must divide the 0.01 s control tick into whole steps (got 0.003 s: 3.3333333333333335 steps a tick)");
  expectError("return { physics = { step_s = 0.02 } }", "s.lua: physics.step_s must be in [0.0001, 0.01] (s; got 0.02)");
  expectError("return { physics = { step_s = 0 } }", "s.lua: physics.step_s must be in [0.0001, 0.01] (s; got 0)");
  expectError("return { physics = { dt = 0.001 } }", "s.lua: unknown field 'physics.dt'");
  auto iterations = load("return { physics = { solver_iterations = 20 } }");
  ASSERT_TRUE(iterations) << iterations.error().message;
  EXPECT_EQ(physicsDef(iterations.value()).solver_iterations, 20) << "the scene's iterations reach the world's PhysicsDef";
  EXPECT_EQ(physicsDef(load("return {}").value()).solver_iterations, PhysicsDef{}.solver_iterations);
  expectError("return { physics = { solver_iterations = 0 } }", "s.lua: physics.solver_iterations must be in 1..200 (got 0)");
  expectError("return { physics = { solver_iterations = 2.5 } }", "s.lua: physics.solver_iterations must be an integer (got 2.500000)");
  expectError("return { food = { utensil_proxies = 1 } }", "s.lua: food.utensil_proxies must be true or false (got number)");
  // The default scene says what the defaults are.
  auto d = loadSceneFile(defaultScenePath());
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->user.mode, "hold");
  EXPECT_EQ(d->limits.linear_speed, 0.15);
}

TEST_F(BadScene, LuaErrorsCarryFileAndLine) {
  expectError("return {\n  plate = { inner_radius = 0.1 \n", "s.lua:3:");  // syntax error at end of file
  expectError("local x = nil\nreturn { seed = x.y }", "s.lua:2: attempt to index a nil value");
  expectError("return { seed = io.open('x') }", "s.lua:1: attempt to index a nil value (global 'io')");
  expectError("return dofile('x.lua')", "s.lua:1: attempt to call a nil value (global 'dofile')");
}

TEST_F(BadScene, HomeIsCheckedAgainstTheModel) {
  auto r = load("return { arm = { home = { 0, 3, 3 } } }");
  ASSERT_TRUE(r) << r.error().message;
  auto c = compileScene(r.value());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("arm.home must have 6 values, one per actuated joint (got 3)"), std::string::npos)
      << c.error().message;
  c = compileScene(load("return { arm = { home = { 0, 0.1, 3, 0, 0, 0 } } }").value());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("arm.home[2] = 0.100000 is outside j2n6s300_joint_2's limits"), std::string::npos)
      << c.error().message;
}

TEST(Assets, GeneratedAssetsAreUpToDate) {
  const std::string out = test::tempDir();
  const auto r = test::run("feedsim-assetgen", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int files = 0;
  std::istringstream list(r.out);
  for (std::string rel; std::getline(list, rel);) {
    ++files;
    EXPECT_TRUE(test::readFile(out + "/" + rel) == test::readFile("assets/" + rel))
        << "assets/" << rel << " differs from what feedsim-assetgen writes: run `make assets`";
  }
  EXPECT_GE(files, 16);
}

// A scene whose static bodies cut into the arm in its home pose is refused before a run (it would
// run with safety stops and huge forces).
TEST(HomeClearance, StaticBodiesOverlappingTheArmAreRefusedAtLoad) {
  const SceneDef good = loadSceneFile(defaultScenePath()).value();
  ASSERT_TRUE(compileScene(good));
  EXPECT_TRUE(test::ok(checkHomeClearance(compileScene(good).value())));
  SceneDef d = good;
  d.head.pose.xyz = d.arm.mount.xyz + Eigen::Vector3d(0, 0, 0.05);  // the head in the arm's base
  Status s = checkHomeClearance(compileScene(d).value());
  ASSERT_FALSE(test::ok(s));
  EXPECT_NE(s.error().message.find("default.lua: head overlaps the arm's link 'j2n6s300_link_"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("in the home pose"), std::string::npos);
  d = good;
  d.table.top.xyz = d.arm.mount.xyz + Eigen::Vector3d(0, 0, 0.2);  // a thin table top through the arm
  d.table.size = Eigen::Vector3d(2, 2, 0.03);
  s = checkHomeClearance(compileScene(d).value());
  ASSERT_FALSE(test::ok(s));
  EXPECT_NE(s.error().message.find("table overlaps the arm's link"), std::string::npos) << s.error().message;
  // a run refuses it before its session starts
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(dir + "/s.lua", "return { arm = { mount = { xyz = { 0.25, -0.5, 0.72 } } }, head = { pose = { xyz = { 0.25, -0.5, 0.77 } } } }\n");
  const auto r = test::run("feedsim", "replay " + test::writeFile(dir + "/k.keys", "0 eat down\n") + " --quiet --scene " + scene);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("s.lua: head overlaps the arm's link"), std::string::npos) << r.err;
}

// --- sceneFields(): one declaration per field --------------------------------------------------

TEST(SceneFields, NamesAreUniqueAndEachTableIsDeclaredInOnePiece) {
  std::set<std::string> names, tables_done;
  std::string table;
  for (const SceneField& f : sceneFields()) {
    EXPECT_TRUE(names.insert(f.name).second) << "declared twice: " << f.name;
    const std::string name = f.name;
    const std::string t = name.find('.') == std::string::npos ? "" : name.substr(0, name.find('.'));
    if (t != table) {
      EXPECT_FALSE(tables_done.count(t)) << "table '" << t << "' is declared in two pieces (at " << name << ")";
      tables_done.insert(table);
      table = t;
    }
    EXPECT_NE(std::string(f.doc), "") << f.name << " has no doc";
    EXPECT_EQ(findSceneField(f.name), &f);
  }
  EXPECT_EQ(findSceneField("user.no_such_field"), nullptr);
  EXPECT_GE(sceneFields().size(), 60u);
}

// The reader reads every declared field (set to its default, the scene still loads and keeps it)
// and refuses every declared range just outside its bounds, with the field's name; the bounds
// themselves load.
TEST(SceneFields, EveryFieldIsReadAndEveryRangeHoldsAtItsBounds) {
  const std::string scene = test::writeFile(test::tempDir() + "/fields.lua", "return {}\n");
  auto load = [&](const std::string& field, SceneSetting::Value v) { return loadSceneFile(scene, {SceneSetting{field, std::move(v)}}); };
  SceneDef defaults;
  int ranges = 0;
  for (const SceneField& f : sceneFields()) {
    const SceneFieldRef r = f.at(defaults);
    std::vector<std::pair<std::string, SceneSetting::Value>> same;
    if (auto* d = std::get_if<double*>(&r)) same = {{f.name, **d}};
    else if (auto* i = std::get_if<int*>(&r)) same = {{f.name, static_cast<double>(**i)}};
    else if (auto* b = std::get_if<bool*>(&r)) same = {{f.name, **b}};
    else if (auto* t = std::get_if<std::string*>(&r)) same = {{f.name, **t}};
    else if (auto* v = std::get_if<Eigen::Vector3d*>(&r)) same = {{f.name, std::vector<double>{(*v)->x(), (*v)->y(), (*v)->z()}}};
    else if (auto* p = std::get_if<PoseDef*>(&r))
      same = {{std::string(f.name) + ".xyz", std::vector<double>{(*p)->xyz.x(), (*p)->xyz.y(), (*p)->xyz.z()}}};
    else same = {{f.name, std::vector<double>{}}};  // an empty list or map
    if (std::string(f.name) == "name") same = {{f.name, std::string("fields")}};
    if (std::string(f.name) == "arm.home") continue;  // {} = zeros, checked against the model later (compileScene)
    for (auto& [field, value] : same) {
      auto d = load(field, value);
      ASSERT_TRUE(d) << field << " set to its default: " << d.error().message;
      if (std::string(f.name) == "name") continue;
      SceneDef got = d.value();
      const bool kept = std::visit(
          [&](auto* g) {
            using T = std::remove_pointer_t<decltype(g)>;
            const T& want = **std::get_if<T*>(&r);
            if constexpr (std::is_same_v<T, PoseDef>) return g->xyz == want.xyz && g->rpy == want.rpy;
            else return *g == want;
          },
          f.at(got));
      EXPECT_TRUE(kept) << field << " read back is not its default " << sceneFieldDefault(f);
    }
    if (f.checked_by || f.choices) continue;
    const bool integer = std::holds_alternative<int*>(r), vec = std::holds_alternative<Eigen::Vector3d*>(r);
    if (!integer && !vec && !std::holds_alternative<double*>(r)) continue;
    auto value = [&](double x) -> SceneSetting::Value {
      if (vec) return std::vector<double>{x, x, x};
      return x;
    };
    const double step = integer ? 1.0 : 1e-9 * std::max(1.0, std::abs(std::isfinite(f.lo) ? f.lo : f.hi));
    for (auto [bound, open, outside] : {std::tuple{f.lo, f.lo_open, -1.0}, std::tuple{f.hi, f.hi_open, 1.0}}) {
      if (!std::isfinite(bound)) continue;
      ++ranges;
      auto out = load(f.name, value(open ? bound : bound + outside * step));
      ASSERT_FALSE(out) << f.name << " just outside " << sceneFieldRule(f) << " loaded";
      EXPECT_NE(out.error().message.find(std::string(f.name) + " must be " + sceneFieldRule(f)), std::string::npos) << out.error().message;
      if (std::string(f.name) == "physics.step_s" && outside > 0) continue;
      if (!open) {
        auto in = load(f.name, value(bound));
        EXPECT_TRUE(in) << f.name << " = " << bound << ": " << in.error().message;
      }
    }
  }
  EXPECT_GE(ranges, 30);
}

TEST(SceneFields, ChoicesAreRefusedByName) {
  const std::string scene = test::writeFile(test::tempDir() + "/choices.lua", "return {}\n");
  for (const SceneField& f : sceneFields()) {
    if (!f.choices) continue;
    auto d = loadSceneFile(scene, {SceneSetting{f.name, std::string("bogus")}});
    ASSERT_FALSE(d) << f.name;
    EXPECT_NE(d.error().message.find(std::string(f.name) + " must be " + sceneFieldRule(f) + " (got \"bogus\")"), std::string::npos)
        << d.error().message;
  }
}

// docs/conventions.md §9.2 holds sceneFieldsMarkdown() between its markers (`make docs` writes it).
TEST(SceneFields, TheDocsTableIsTheDeclaration) {
  std::ifstream in(std::string(FEEDSIM_SOURCE_DIR) + "/docs/conventions.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::string begin = "<!-- scene fields: generated by `feedsim fields --markdown` (make docs) -->\n", end = "<!-- end of scene fields -->";
  const std::size_t a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos) << "docs/conventions.md has no '" << begin << "'";
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), sceneFieldsMarkdown())
      << "docs/conventions.md §9.2 is stale: run `make docs`";
}

}  // namespace
}  // namespace feedsim
