// The URDF front-end and mesh loading: mesh formats (OBJ, STL, COLLADA), URI forms, and mesh
// scale and origin honoured all the way into the Bullet collision shapes.
#include <gtest/gtest.h>

#include "feedsim/kinematics.hpp"
#include "feedsim/physics.hpp"
#include "feedsim/urdf.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

// A unit cube (side 1 m, centred on the origin) in ASCII STL.
std::string cubeStl() {
  const geom::TriMesh m = geom::box(Eigen::Vector3d(0.5, 0.5, 0.5));
  std::string s = "solid cube\n";
  for (const auto& t : m.triangles) {
    s += "facet normal 0 0 0\n outer loop\n";
    for (int i : t) {
      const Eigen::Vector3d& v = m.vertices[static_cast<size_t>(i)];
      s += "  vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
    }
    s += " endloop\nendfacet\n";
  }
  return s + "endsolid cube\n";
}

std::string oneLinkUrdf(const std::string& mesh_uri, const std::string& origin, const std::string& scale) {
  return "<robot name=\"r\">\n"
         "  <link name=\"base\"/>\n"
         "  <link name=\"body\">\n"
         "    <inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial>\n"
         "    <collision>" + origin + "<geometry><mesh filename=\"" + mesh_uri + "\" scale=\"" + scale + "\"/></geometry></collision>\n"
         "  </link>\n"
         "  <joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"body\"/><axis xyz=\"0 0 1\"/></joint>\n"
         "</robot>\n";
}

struct Loaded {
  RobotModel model;
  Eigen::Vector3d min, max;
};

Loaded loadAndMeasure(const std::string& urdf_path, const UrdfOptions& opt = {}) {
  Loaded out;
  auto m = loadUrdfFile(urdf_path, opt);
  EXPECT_TRUE(m) << (m ? "" : m.error().message);
  if (!m) return out;
  out.model = std::move(m.value());
  PhysicsDef def;
  def.collision_margin = 1e-6;
  PhysicsWorld world(def);
  const RobotId r = world.addRobot(out.model, Eigen::Isometry3d::Identity()).value();
  EXPECT_TRUE(world.linkAabb(r, out.model.linkIndex("body"), out.min, out.max));
  return out;
}

TEST(Urdf, StlMeshWithScaleAndOriginReachesBullet) {
  const std::string dir = test::tempDir();
  test::writeFile(dir + "/meshes/cube.stl", cubeStl());
  const auto L = loadAndMeasure(test::writeFile(
      dir + "/r.urdf", oneLinkUrdf("meshes/cube.stl", "<origin xyz=\"0.1 -0.2 0.3\" rpy=\"0 0 0\"/>", "0.2 0.1 0.4")));
  ASSERT_EQ(L.model.meshes.size(), 1u);
  EXPECT_EQ(L.model.meshes[0].mesh.triangles.size(), 12u);
  EXPECT_TRUE(L.min.isApprox(Eigen::Vector3d(0.0, -0.25, 0.1), 1e-4)) << L.min.transpose();
  EXPECT_TRUE(L.max.isApprox(Eigen::Vector3d(0.2, -0.15, 0.5), 1e-4)) << L.max.transpose();
}

TEST(Urdf, ObjMeshThroughFileUriWithRotatedOrigin) {
  const std::string dir = test::tempDir();
  test::writeFile(dir + "/cube.obj", geom::toObj({geom::box(Eigen::Vector3d(0.5, 0.5, 0.5))}));
  // Absolute file:// URI; origin turns the box 90 deg about z, so the x and y extents swap.
  const auto L = loadAndMeasure(test::writeFile(
      dir + "/r.urdf", oneLinkUrdf("file://" + dir + "/cube.obj", "<origin xyz=\"0 0 0\" rpy=\"0 0 1.5707963267948966\"/>",
                                   "0.2 0.1 0.1")));
  EXPECT_NEAR(L.max.x() - L.min.x(), 0.1, 1e-4);
  EXPECT_NEAR(L.max.y() - L.min.y(), 0.2, 1e-4);
}

TEST(Urdf, RelativeFileUriAndSharedMeshesLoadOnce) {
  const std::string dir = test::tempDir();
  test::writeFile(dir + "/m/cube.obj", geom::toObj({geom::box(Eigen::Vector3d(0.5, 0.5, 0.5))}));
  std::string text = oneLinkUrdf("file://m/cube.obj", "", "1 1 1");
  text.replace(text.find("  </link>"), 0,
               "    <visual><geometry><mesh filename=\"m/cube.obj\"/></geometry></visual>\n");
  auto m = loadUrdfFile(test::writeFile(dir + "/r.urdf", text));
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->meshes.size(), 1u) << "the same file is loaded once";
}

TEST(Urdf, ColladaMeshesOfKinovasFixtureKeepTheirSize) {
  FEEDSIM_REQUIRE_KINOVA_FIXTURE();
  auto mesh = loadMeshFile(test::kinovaFixture() + "/kinova_description/meshes/arm.dae");
  ASSERT_TRUE(mesh) << mesh.error().message;
  const auto b = geom::bounds(mesh.value());
  // The upper arm is 0.41 m between its joint axes: its mesh is a bit longer, in metres (Z-up kept).
  EXPECT_GT((b[1] - b[0]).maxCoeff(), 0.40);
  EXPECT_LT((b[1] - b[0]).maxCoeff(), 0.55);
}

TEST(Urdf, JointsAndLinksInTopologicalAndDocumentOrder) {
  auto m = loadUrdfFile(test::kOurUrdf);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->links[0].name, "j2n6s300_link_base");
  for (size_t j = 0; j < m->joints.size(); ++j) {
    EXPECT_EQ(m->joints[j].child_link, static_cast<int>(j) + 1);
    EXPECT_LT(m->joints[j].parent_link, m->joints[j].child_link);
  }
  const std::vector<int> q = m->actuatedJoints();
  ASSERT_EQ(q.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(m->joints[static_cast<size_t>(q[static_cast<size_t>(k)])].name, "j2n6s300_joint_" + std::to_string(k + 1));
  EXPECT_EQ(m->chainJoints(m->linkIndex("pusher_tip")), q);
}

TEST(Urdf, PrismaticJointsMoveAlongTheirAxisInBulletAndInOurFk) {
  const std::string dir = test::tempDir();
  const std::string path = test::writeFile(dir + "/slide.urdf",
      "<robot name=\"slide\">\n"
      "  <link name=\"base\"/>\n"
      "  <link name=\"carriage\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>\n"
      "  <joint name=\"rail\" type=\"prismatic\"><parent link=\"base\"/><child link=\"carriage\"/>\n"
      "    <origin xyz=\"0 0 0.5\" rpy=\"0 0 1.5707963267948966\"/><axis xyz=\"1 0 0\"/>\n"
      "    <limit lower=\"-0.2\" upper=\"0.3\" effort=\"10\" velocity=\"0.1\"/></joint>\n"
      "</robot>\n");
  auto m = loadUrdfFile(path);
  ASSERT_TRUE(m) << m.error().message;
  ASSERT_EQ(m->nq, 1);
  EXPECT_EQ(m->joints[0].type, JointType::Prismatic);
  PhysicsWorld world;
  const RobotId r = world.addRobot(m.value(), Eigen::Isometry3d::Identity()).value();
  world.setJointPositions(r, Eigen::VectorXd::Constant(1, 0.25));
  // The axis is x of the joint frame, which is turned 90 deg about z: the carriage moves along world y.
  EXPECT_TRUE(world.linkPose(r, 1).translation().isApprox(Eigen::Vector3d(0.0, 0.25, 0.5), 1e-12))
      << world.linkPose(r, 1).translation().transpose();
  KinematicsData d;
  forwardKinematics(m.value(), Eigen::VectorXd::Constant(1, 0.25), d);
  EXPECT_TRUE(d.T_root_link[1].translation().isApprox(Eigen::Vector3d(0.0, 0.25, 0.5), 1e-12));
  const Eigen::MatrixXd J = jacobian(m.value(), d, 1);
  EXPECT_TRUE(J.col(0).isApprox((Eigen::Matrix<double, 6, 1>() << 0, 1, 0, 0, 0, 0).finished(), 1e-12));
}

TEST(Urdf, FloatingAndPlanarJointsAreRefusedByName) {
  const std::string dir = test::tempDir();
  for (const char* type : {"floating", "planar"}) {
    const std::string path = test::writeFile(dir + "/" + type + ".urdf",
        std::string("<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n"
                    "  <joint name=\"free\" type=\"") + type + "\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n");
    auto m = loadUrdfFile(path);
    ASSERT_FALSE(m.ok()) << type;
    EXPECT_NE(m.error().message.find(std::string(":4: <joint name=\"free\">: joint type '") + type + "' is not supported"),
              std::string::npos)
        << m.error().message;
  }
}

}  // namespace
}  // namespace feedsim
