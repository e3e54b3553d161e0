// The URDF loader against hostile input: what it refuses before any parser, urdfdom or Bullet sees
// the file (size, XML depth, DOCTYPE, link count), non-trees, non-finite and out-of-range numbers,
// and broken meshes. Each is an error naming the file and line, never a crash.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "feedsim/mesh_io.hpp"
#include "feedsim/urdf.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

const char* kInertial =
    "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial>";

// A robot of `links` (the link elements' text) and `joints`.
std::string robot(const std::string& links, const std::string& joints) {
  return "<robot name=\"r\">\n" + links + joints + "</robot>\n";
}

std::string link(const std::string& name, const std::string& body = kInertial) {
  return "<link name=\"" + name + "\">" + body + "</link>\n";
}

std::string joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/></joint>\n";
}

// The error of loading `xml` as "r.urdf" ("" if it loaded).
std::string errorOf(const std::string& xml, const std::string& dir = ".", const UrdfOptions& opt = {}) {
  auto m = loadUrdfString(xml, "r.urdf", dir, opt);
  return m ? "" : m.error().message;
}

// A chain base -> l1 -> ... -> l<n-1>, fixed joints.
std::string chain(int n) {
  std::string links = link("l0"), joints;
  for (int i = 1; i < n; ++i) {
    links += link("l" + std::to_string(i));
    joints += joint("j" + std::to_string(i), "l" + std::to_string(i - 1), "l" + std::to_string(i));
  }
  return robot(links, joints);
}

TEST(UrdfLimits, AJointFromALinkToItselfIsRefused) {
  EXPECT_EQ(errorOf(robot(link("a") + link("b"), joint("j", "a", "b") + joint("loop", "b", "b"))),
            "r.urdf:5: <joint name=\"loop\">: parent and child are the same link 'b'");
}

TEST(UrdfLimits, ALinkWithTwoParentsIsRefused) {
  EXPECT_EQ(errorOf(robot(link("a") + link("b") + link("c"), joint("j1", "a", "c") + joint("j2", "b", "c"))),
            "r.urdf:6: <joint name=\"j2\">: link 'c' is already the child of joint 'j1' (line 5); a link has one parent");
}

TEST(UrdfLimits, LinksOnACycleOfJointsAreRefused) {
  EXPECT_EQ(errorOf(robot(link("root") + link("a") + link("b"), joint("j1", "a", "b") + joint("j2", "b", "a"))),
            "r.urdf:3: <link name=\"a\">: not connected to the root link 'root' (its joints form a cycle)");
}

TEST(UrdfLimits, AChainAtTheLinkLimitLoadsWithoutDeepRecursion) {
  auto m = loadUrdfString(chain(1000), "r.urdf", ".");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->links.size(), 1000u);
  EXPECT_EQ(m->links.back().name, "l999");
  EXPECT_EQ(m->joints.back().child_link, 999);
}

TEST(UrdfLimits, TenThousandLinksAreRefusedBeforeParsing) {
  EXPECT_EQ(errorOf(chain(10000)), "r.urdf:1002: more than 1000 links (the limit of a URDF)");
}

TEST(UrdfLimits, DeeplyNestedElementsAreRefusedBeforeTinyXml) {
  std::string xml = "<robot name=\"r\">\n";
  for (int i = 0; i < 200000; ++i) xml += "<a>";
  EXPECT_EQ(errorOf(xml), "r.urdf:2: elements nested more than 64 deep");
}

TEST(UrdfLimits, NestingCountsOnlyOpenElements) {
  // self-closing tags, comments, CDATA, '>' inside attribute values and declarations do not nest
  std::string xml = "<?xml version=\"1.0\"?>\n<!-- <a><a> -->\n<robot name=\"r>\">\n";
  for (int i = 0; i < 100; ++i) xml += "<material name=\"m" + std::to_string(i) + "\"/>";
  xml += "<link name=\"x\"/>";
  xml += "<![CDATA[<a><a><a>]]>\n</robot>\n";
  UrdfOptions opt;
  opt.max_xml_depth = 2;
  EXPECT_EQ(errorOf(xml, ".", opt), "");
}

TEST(UrdfLimits, ADoctypeIsRefusedByName) {
  EXPECT_EQ(errorOf("<?xml version=\"1.0\"?>\n<!DOCTYPE robot [<!ENTITY a \"aaaa\">]>\n" + chain(2)),
            "r.urdf:2: <!DOCTYPE> is not supported in a URDF (no DTDs or entities)");
}

TEST(UrdfLimits, BrokenUtf8IsRefusedBeforeTinyXmlReadsPastTheText) {
  // TinyXML stepped 3 bytes over the last \xe1, past the end (found by fuzz_urdf under ASan)
  EXPECT_EQ(errorOf("<robot name=\"r\">\n<link name=\"a\"/>\n<origin rpy=\"3\xe1\xe1"), "r.urdf:3: not UTF-8 text (a broken byte sequence)");
  EXPECT_EQ(errorOf("<robot name=\"r\xc3\xa9\">\n<link name=\"\xe2\x82\xac\"/>\n</robot>\n"), "");  // whole sequences are fine
}

TEST(UrdfLimits, AFileOverTheSizeLimitIsRefused) {
  UrdfOptions opt;
  opt.max_file_bytes = 100;
  EXPECT_EQ(errorOf(chain(3), ".", opt).rfind("r.urdf: file of ", 0), 0u);
  EXPECT_NE(errorOf(chain(3), ".", opt).find("bytes is over the limit of 100 bytes"), std::string::npos);
}

// Each link body (of link "a", line 2) against the message after "r.urdf:2: <link name="a">: ".
void expectLinkErrors(const std::vector<std::pair<std::string, std::string>>& cases) {
  for (const auto& [body, message] : cases)
    EXPECT_EQ(errorOf(robot(link("a", body), "")), "r.urdf:2: <link name=\"a\">: " + message) << body;
}

TEST(UrdfLimits, NonFiniteNumbersAreRefusedWithTheirElement) {
  expectLinkErrors({
      {"<inertial><mass value=\"1\"/><inertia ixx=\"nan\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial>",
       "<inertia> ixx: 'nan' is not a finite number"},
      {"<collision><geometry><box size=\"1 nan 1\"/></geometry></collision>", "<box> size: 'nan' is not a finite number"},
      {"<visual><geometry><mesh filename=\"m.stl\" scale=\"1 1 inf\"/></geometry></visual>",
       "<mesh> scale: 'inf' is not a finite number"},
      {"<inertial><mass value=\"nan\"/></inertial>", "<mass> value: 'nan' is not a finite number"},
  });
  EXPECT_EQ(errorOf(robot(link("a") + link("b"),
                          "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n"
                          "<axis xyz=\"0 0 1\"/><limit lower=\"-inf\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n")),
            "r.urdf:5: <joint name=\"j\">: <limit> lower: '-inf' is not a finite number");
}

TEST(UrdfLimits, AbsurdMassesAndSizesAreRefused) {
  expectLinkErrors({
      {"<inertial><mass value=\"1e308\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>",
       "bad inertia: mass 1e+308 kg is over 10000 kg (not a link of an arm)"},
      {"<collision><geometry><box size=\"1 1000 1\"/></geometry></collision>", "box size of 1000 m is over 100 m"},
      {"<collision><geometry><sphere radius=\"1e300\"/></geometry></collision>", "sphere radius of 1e+300 m is over 100 m"},
      {"<visual><geometry><mesh filename=\"m.stl\" scale=\"1e300 1 1\"/></geometry></visual>",
       "mesh 'm.stl': scale must be in (0, 1000]"},
  });
}

std::string meshLink(const std::string& file) {
  return robot(link("a", "<collision><geometry><mesh filename=\"" + file + "\"/></geometry></collision>"), "");
}

TEST(UrdfLimits, AMeshFaceOnAMissingVertexIsRefusedBeforeAssimpPostProcessing) {
  const std::string dir = test::tempDir();
  test::writeFile(dir + "/bad.ply",
                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                  "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  EXPECT_EQ(errorOf(meshLink("bad.ply"), dir),
            "r.urdf:2: <link name=\"a\">: mesh 'bad.ply': " + dir + "/bad.ply: face 0 uses vertex 7 of 3");
}

TEST(UrdfLimits, AMeshFaceOfNoVerticesIsRefusedNotAnAbortInAssimp) {
  const std::string dir = test::tempDir();
  // assimp's PLY reader made a face of no vertices of "0 1 0" and marked the mesh as polygons;
  // its triangulation then aborted the process (found by fuzz_urdf in CI; tests/fuzz/regressions/urdf/)
  test::writeFile(dir + "/empty.ply",
                  "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                  "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(errorOf(meshLink("empty.ply"), dir), "r.urdf:2: <link name=\"a\">: mesh 'empty.ply': " + dir +
                                                      "/empty.ply: malformed mesh: Validation failed: aiMesh::mFaces[0].mNumIndices is 0");
}

TEST(UrdfLimits, AnOffFaceOnAMissingVertexIsRefusedNotClamped) {
  const std::string dir = test::tempDir();
  test::writeFile(dir + "/bad.off", "OFF\n# a comment\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n");
  EXPECT_EQ(errorOf(meshLink("bad.off"), dir), "r.urdf:2: <link name=\"a\">: mesh 'bad.off': " + dir + "/bad.off: face 0 uses vertex 9 of 3");
  test::writeFile(dir + "/good.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(errorOf(meshLink("good.off"), dir), "");
}

TEST(UrdfLimits, APlyHeaderWithoutItsEndIsRefusedBeforeAssimp) {
  const std::string dir = test::tempDir();
  // assimp's reader never returned from this one (found by fuzz_urdf)
  test::writeFile(dir + "/cut.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_e\n0 0 0\n");
  EXPECT_EQ(errorOf(meshLink("cut.ply"), dir),
            "r.urdf:2: <link name=\"a\">: mesh 'cut.ply': " + dir + "/cut.ply: PLY header without 'end_header' (in its first 64 KiB)");
  // nor from a property line of stray bytes (found by fuzz_urdf; tests/fuzz/regressions/urdf/)
  test::writeFile(dir + "/stray.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty \xb7\xb7" "ex_indices\n"
                                      "end_header\n0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_EQ(errorOf(meshLink("stray.ply"), dir), "r.urdf:2: <link name=\"a\">: mesh 'stray.ply': " + dir +
                                                     "/stray.ply:5: PLY header line not understood: a byte that is not printable ASCII");
  test::writeFile(dir + "/kw.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                  "element face 1\nproperty list uchar int vertex_indices\nvertices 3\nend_header\n");
  EXPECT_NE(errorOf(meshLink("kw.ply"), dir).find("kw.ply:9: PLY header line not understood: 'vertices' is not a PLY header keyword"),
            std::string::npos);
  test::writeFile(dir + "/no.ply", "solid x\n");
  EXPECT_NE(errorOf(meshLink("no.ply"), dir).find("no.ply: not a PLY file"), std::string::npos);
}

// A file assimp's reader does not return from, where no check of ours looks first: a PLY header
// without its end behind an extension assimp does not know (it reads the file as PLY from its
// first bytes). The import runs in a worker process, stopped at its deadline (5 s for a small file).
TEST(UrdfLimits, AMeshFileAssimpDoesNotReturnFromIsStoppedAtItsDeadline) {
  const std::string dir = test::tempDir();
  test::writeFile(dir + "/cut.dat", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_e\n0 0 0\n");
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(errorOf(meshLink("cut.dat"), dir),
            "r.urdf:2: <link name=\"a\">: mesh 'cut.dat': " + dir + "/cut.dat: mesh import: did not finish within 5.0 s (stopped)");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
  // and the next file imports as before (a new worker)
  test::writeFile(dir + "/ok.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  auto m = loadMeshFile(dir + "/ok.obj");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m.value().triangles.size(), 1u);
  // the worker's errors name the file as it was given, relative or not
  test::writeFile(dir + "/nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  const std::string rel = std::filesystem::relative(dir + "/nan.obj").string();
  ASSERT_NE(rel.front(), '/');
  auto bad = loadMeshFile(rel);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, rel + ": vertex 2 is not finite");
}

TEST(UrdfLimits, NonFiniteMeshVerticesAndHugeScaledMeshesAreRefused) {
  const std::string dir = test::tempDir();
  test::writeFile(dir + "/nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  const std::string e = errorOf(meshLink("nan.obj"), dir);
  EXPECT_NE(e.find("nan.obj: vertex 2 is not finite"), std::string::npos) << e;
  test::writeFile(dir + "/big.obj", "v 0 0 0\nv 1000 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(errorOf(meshLink("big.obj"), dir), "r.urdf:2: <link name=\"a\">: mesh 'big.obj' (scaled) of 1000 m is over 100 m");
}

}  // namespace
}  // namespace feedsim
