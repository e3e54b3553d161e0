// `feedsim check` and `feedsim fk` end to end: the acceptance points of the foundation issue and
// one test for each kind of bad input (message and exit code).
#include <gtest/gtest.h>

#include "test_util.hpp"

namespace feedsim {
namespace {

using test::run;
using test::writeFile;

TEST(CliCheck, OurJacoReportsSixActuatedArmJointsWithKinovasLimits) {
  const auto r = run("feedsim", std::string("check ") + test::kOurUrdf + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"robot\": \"j2n6s300\""), std::string::npos);
  EXPECT_NE(r.out.find("\"actuated_joints\": 6"), std::string::npos);
  struct Expect { const char* name; const char* type; const char* lower; const char* upper; const char* velocity; };
  const Expect joints[] = {
      {"j2n6s300_joint_1", "continuous", "null", "null", "0.6283185307179586"},
      {"j2n6s300_joint_2", "revolute", "0.8203047484373349", "5.462880558742252", "0.6283185307179586"},
      {"j2n6s300_joint_3", "revolute", "0.33161255787892263", "5.951572749300664", "0.6283185307179586"},
      {"j2n6s300_joint_4", "continuous", "null", "null", "0.8377580409572781"},
      {"j2n6s300_joint_5", "continuous", "null", "null", "0.8377580409572781"},
      {"j2n6s300_joint_6", "continuous", "null", "null", "0.8377580409572781"},
  };
  for (const auto& j : joints) {
    const size_t at = r.out.find(std::string("\"name\": \"") + j.name + "\",\n      \"type\"");
    ASSERT_NE(at, std::string::npos) << j.name;
    const std::string block = r.out.substr(at, r.out.find('}', at) - at);
    EXPECT_NE(block.find(std::string("\"type\": \"") + j.type + "\""), std::string::npos) << block;
    EXPECT_NE(block.find(std::string("\"lower\": ") + j.lower + ","), std::string::npos) << block;
    EXPECT_NE(block.find(std::string("\"upper\": ") + j.upper + ","), std::string::npos) << block;
    EXPECT_NE(block.find(std::string("\"velocity\": ") + j.velocity + ","), std::string::npos) << block;
  }
  for (const char* link : {"tool_holder", "spoon", "spoon_tip", "pusher", "pusher_tip", "j2n6s300_end_effector"})
    EXPECT_NE(r.out.find(std::string("\"name\": \"") + link + "\""), std::string::npos) << link;
}

TEST(CliCheck, KinovasFixtureLoadsAllTenColladaMeshes) {
  FEEDSIM_REQUIRE_KINOVA_FIXTURE();
  const auto r = run("feedsim", "check " + test::kinovaUrdf() + " --package-path " + test::kinovaFixture() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"meshes_loaded\": 10"), std::string::npos);
  for (const char* mesh : {"base", "shoulder", "arm", "forearm", "wrist", "hand_3finger", "ring_big", "ring_small",
                           "finger_proximal", "finger_distal"})
    EXPECT_NE(r.out.find(std::string("package://kinova_description/meshes/") + mesh + ".dae"), std::string::npos);
}

TEST(CliCheck, PackagePathAlsoComesFromRosPackagePath) {
  FEEDSIM_REQUIRE_KINOVA_FIXTURE();
  const auto r = run("feedsim", "check " + test::kinovaUrdf() + " --json");  // no --package-path
  // Without any package folder the error lists what was tried and how to fix it.
  if (std::getenv("ROS_PACKAGE_PATH") == nullptr) {
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("mesh 'package://kinova_description/meshes/base.dae' not found"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--package-path"), std::string::npos) << r.err;
  }
  const auto ok = test::shell("ROS_PACKAGE_PATH=/nonexistent:" + test::kinovaFixture() + " " + FEEDSIM_BIN_DIR +
                              "/feedsim check " + test::kinovaUrdf() + " --json");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(CliCheck, PackagesAreFoundBelowAPackagePathAsInRos) {
  FEEDSIM_REQUIRE_KINOVA_FIXTURE();
  // kinova_description is two levels below ../shared/fixtures.
  const auto r = run("feedsim", "check " + test::kinovaUrdf() + " --package-path " + test::kinovaFixture() + "/.. --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"meshes_loaded\": 10"), std::string::npos);
}

TEST(CliCheck, TextOutputListsTreeJointsMeshesAndMass) {
  const auto r = run("feedsim", std::string("check ") + test::kOurUrdf);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"link tree:", "j2n6s300_link_6  <- j2n6s300_joint_6 (continuous)", "joints:", "axis (0 0 -1)",
                        "limits [0.820305, 5.46288]", "meshes (10 loaded):", "vertices", "total mass"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

// A minimal valid URDF with one revolute joint; `extra` is spliced into the first link.
std::string urdf(const std::string& link_body = "", const std::string& parent = "base",
                 const std::string& mass = "1") {
  return "<?xml version=\"1.0\"?>\n"
         "<robot name=\"tiny\">\n"
         "  <link name=\"base\">" + link_body + "</link>\n"
         "  <link name=\"arm\">\n"
         "    <inertial><mass value=\"" + mass + "\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>\n"
         "  </link>\n"
         "  <joint name=\"elbow\" type=\"revolute\">\n"
         "    <parent link=\"" + parent + "\"/>\n"
         "    <child link=\"arm\"/>\n"
         "    <axis xyz=\"0 0 1\"/>\n"
         "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n"
         "  </joint>\n"
         "</robot>\n";
}

struct BadInput : ::testing::Test {
  std::string dir = test::tempDir();
  test::CommandResult check(const std::string& text, const std::string& name = "robot.urdf") {
    return run("feedsim", "check " + writeFile(dir + "/" + name, text));
  }
};

TEST_F(BadInput, ValidTinyUrdfLoads) {
  const auto r = check(urdf());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(BadInput, MissingFile) {
  const auto r = run("feedsim", "check " + dir + "/nothere.urdf");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir + "/nothere.urdf: cannot open URDF: file not found"), std::string::npos) << r.err;
}

TEST_F(BadInput, MalformedXmlNamesTheLine) {
  std::string text = urdf();
  text.replace(text.find("</joint>"), 8, "</jont>");
  const auto r = check(text);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("robot.urdf:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("malformed XML"), std::string::npos) << r.err;
}

TEST_F(BadInput, NotAUrdf) {
  const auto r = check("<?xml version=\"1.0\"?>\n<robto name=\"x\"/>\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("robot.urdf:2: not a URDF: the root element must be <robot>"), std::string::npos) << r.err;
}

TEST_F(BadInput, JointWithMissingParentNamesJointAndLine) {
  const auto r = check(urdf("", "ghost"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("robot.urdf:8: <joint name=\"elbow\">: parent link 'ghost' is not defined"), std::string::npos)
      << r.err;
}

TEST_F(BadInput, MissingMeshListsTheResolvedPathTried) {
  const auto r = check(urdf("<visual><geometry><mesh filename=\"meshes/nothere.stl\"/></geometry></visual>"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("robot.urdf:3: <link name=\"base\">: mesh 'meshes/nothere.stl' not found (tried: " + dir +
                       "/meshes/nothere.stl)"),
            std::string::npos)
      << r.err;
}

TEST_F(BadInput, MissingPackageMeshListsEveryCandidate) {
  const auto r = run("feedsim", "check " + writeFile(dir + "/p.urdf", urdf("<visual><geometry><mesh filename=\"package://pkg/m.dae\"/></geometry></visual>")) +
                                    " --package-path " + dir + "/a --package-path " + dir + "/pkg");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("tried: " + dir + "/a/pkg/m.dae, " + dir + "/pkg/m.dae, " + dir + "/pkg/pkg/m.dae"), std::string::npos) << r.err;
}

TEST_F(BadInput, UnsupportedMesh) {
  writeFile(dir + "/junk.xyz", "this is not a mesh\n");
  const auto r = check(urdf("<collision><geometry><mesh filename=\"junk.xyz\"/></geometry></collision>"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("<link name=\"base\">: mesh 'junk.xyz': " + dir + "/junk.xyz: unsupported or unreadable mesh"),
            std::string::npos)
      << r.err;
}

TEST_F(BadInput, UnsupportedUriScheme) {
  const auto r = check(urdf("<visual><geometry><mesh filename=\"http://example.com/m.stl\"/></geometry></visual>"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unsupported scheme 'http://'"), std::string::npos) << r.err;
}

TEST_F(BadInput, NegativeMass) {
  const auto r = check(urdf("", "base", "-2"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("robot.urdf:4: <link name=\"arm\">: bad inertia: mass must be finite and >= 0"), std::string::npos)
      << r.err;
}

TEST_F(BadInput, InertiaNotPositiveDefinite) {
  std::string text = urdf();
  text.replace(text.find("ixx=\"0.01\""), 10, "ixx=\"-0.5\"");
  const auto r = check(text);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("<link name=\"arm\">: bad inertia: inertia matrix is not positive semi-definite"), std::string::npos)
      << r.err;
}

TEST_F(BadInput, InertiaViolatingTriangleInequality) {
  std::string text = urdf();
  text.replace(text.find("izz=\"0.01\""), 10, "izz=\"0.05\"");
  const auto r = check(text);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad inertia: principal moments violate the triangle inequality"), std::string::npos) << r.err;
}

TEST_F(BadInput, MovableJointWithMasslessChild) {
  std::string text = urdf();
  text.replace(text.find("<inertial>"), text.find("</inertial>") + 11 - text.find("<inertial>"), "");
  const auto r = check(text);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("<joint name=\"elbow\">: bad inertia: movable joint's child link 'arm' has no mass"),
            std::string::npos)
      << r.err;
}

TEST_F(BadInput, UnknownJointType) {
  std::string text = urdf();
  text.replace(text.find("revolute"), 8, "hinge");
  const auto r = check(text);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("robot.urdf:7: <joint name=\"elbow\">: unknown joint type 'hinge'"), std::string::npos) << r.err;
}

TEST_F(BadInput, UrdfdomErrorsPointAtTheElement) {
  std::string text = urdf();
  text.replace(text.find("<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"), 55, "");
  const auto r = check(text);  // revolute without <limit>: urdfdom refuses it
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("robot.urdf:7: URDF: Joint [elbow] is of type REVOLUTE but it does not specify limits"), std::string::npos) << r.err;
}

TEST_F(BadInput, DuplicateLinkName) {
  std::string text = urdf();
  text.replace(text.find("<link name=\"arm\">"), 17, "<link name=\"base\">");
  const auto r = check(text);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("robot.urdf:4: <link name=\"base\">: duplicate link name (first defined at line 3)"),
            std::string::npos)
      << r.err;
}

TEST(CliUsage, UnknownOptionIsAUsageError) {
  const auto r = run("feedsim", std::string("check ") + test::kOurUrdf + " --jsn");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("feedsim check: unknown option '--jsn' (see 'feedsim check --help')"), std::string::npos) << r.err;
}

TEST(CliUsage, EveryCommandHasHelp) {
  for (const char* cmd : {"check", "fk", "demo"}) {
    const auto r = run("feedsim", std::string(cmd) + " --help");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find(std::string("usage: feedsim ") + cmd), std::string::npos) << cmd;
  }
  const auto top = run("feedsim", "--help");
  EXPECT_EQ(top.exit_code, 0);
  const auto unknown = run("feedsim", "frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown command 'frobnicate'"), std::string::npos);
}

TEST(CliUsage, MissingPositionalAndRepeatedOption) {
  EXPECT_EQ(run("feedsim", "check").exit_code, 2);
  const auto r = run("feedsim", std::string("fk ") + test::kOurUrdf + " --q 0,0,0,0,0,0 --link spoon --link pusher");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("option '--link' given more than once"), std::string::npos) << r.err;
}

TEST(CliFk, WrongNumberOfJointValues) {
  const auto r = run("feedsim", std::string("fk ") + test::kOurUrdf + " --q 1,2,3 --link spoon_tip");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--q: got 3 values; expected 6 (the actuated joints from the root to 'spoon_tip': "
                       "j2n6s300_joint_1, j2n6s300_joint_2"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty()) << "no partial output";
}

TEST(CliFk, BadNumberUnknownLinkAndMissingQ) {
  auto r = run("feedsim", std::string("fk ") + test::kOurUrdf + " --q 0,0,x,0,0,0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--q: item 3 'x' is not a number"), std::string::npos) << r.err;
  r = run("feedsim", std::string("fk ") + test::kOurUrdf + " --q 0,0,0,0,0,0 --link elbow");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--link: no link named 'elbow'"), std::string::npos) << r.err;
  r = run("feedsim", std::string("fk ") + test::kOurUrdf + " --q 0,0,0,0,0,0 --relative-to nowhere");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--relative-to: no link named 'nowhere'"), std::string::npos) << r.err;
  r = run("feedsim", std::string("fk ") + test::kOurUrdf);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing --q"), std::string::npos) << r.err;
}

TEST(CliFk, TextAndJsonOutput) {
  const auto r = run("feedsim", std::string("fk ") + test::kOurUrdf +
                                    " --q 0,3.141592653589793,3.141592653589793,0,0,0 --link j2n6s300_end_effector --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"link\":\"j2n6s300_end_effector\",\"relative_to\":\"j2n6s300_link_base\",\"position\":[", 0), 0u)
      << r.out;
  const auto t = run("feedsim", std::string("fk ") + test::kOurUrdf + " --q 0,3.14159,3.14159,0,0,0");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("position   (m)"), std::string::npos);
}

}  // namespace
}  // namespace feedsim
