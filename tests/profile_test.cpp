// Tests for feedsim/profile.hpp: exact round trips, partial files, malformed lines, missing files.
#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "test_util.hpp"

#include "feedsim/profile.hpp"

namespace {

using Eigen::Vector3d;
using feedsim::loadProfile;
using feedsim::saveProfile;
using feedsim::UserProfile;
using feedsim::test::readFile;
using feedsim::test::tempDir;
using feedsim::test::writeFile;

Eigen::Isometry3d pose(const Vector3d& xyz, double roll, double pitch, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = xyz;
  T.linear() = (Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

// The error of loading `text` from a file named p.profile ("" if it loaded).
std::string errorOf(const std::string& text, std::string* path_out = nullptr) {
  const std::string path = writeFile(tempDir() + "/p.profile", text);
  if (path_out) *path_out = path;
  const auto r = loadProfile(path);
  return r ? "" : r.error().message.substr(path.size());
}

TEST(Profile, MissingFileIsAnEmptyProfile) {
  const auto r = loadProfile(tempDir() + "/nobody.profile");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FALSE(r->mouth || r->plate_centre || r->plate_radius);
}

TEST(Profile, UnreadablePathIsAnError) {
  const std::string dir = tempDir();
  const auto r = loadProfile(dir);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, dir + ": cannot read profile");
}

TEST(Profile, RoundTripIsExact) {
  const std::string path = tempDir() + "/me.profile";
  UserProfile p;
  p.mouth = pose(Vector3d(0.1 + 0.2, -12345.678901234567, 1e-7), 0.1, -0.7, 2.9);
  p.plate_centre = Vector3d(1.0 / 3.0, -0.0, 5e-300);
  p.plate_radius = 0.105;
  ASSERT_TRUE(feedsim::test::ok(saveProfile(path, p)));
  const auto back = loadProfile(path);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_TRUE(*back == p) << readFile(path);
  ASSERT_TRUE(back->mouth);
  for (int i = 0; i < 16; ++i)
    EXPECT_EQ(back->mouth->matrix().data()[i], p.mouth->matrix().data()[i]) << i;
  // Saving what was loaded writes the same bytes.
  const std::string again = tempDir() + "/again.profile";
  ASSERT_TRUE(feedsim::test::ok(saveProfile(again, *back)));
  EXPECT_EQ(readFile(again), readFile(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Profile, RoundTripOfPartialProfiles) {
  const std::string dir = tempDir();
  UserProfile only_radius;
  only_radius.plate_radius = 0.08;
  UserProfile only_mouth;
  only_mouth.mouth = pose(Vector3d(0.2, 0.6, 1.1), 0.0, 0.0, 0.0);
  for (const UserProfile& p : {UserProfile{}, only_radius, only_mouth}) {
    ASSERT_TRUE(feedsim::test::ok(saveProfile(dir + "/p.profile", p)));
    const auto back = loadProfile(dir + "/p.profile");
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_TRUE(*back == p) << readFile(dir + "/p.profile");
  }
}

TEST(Profile, ReadsHandWrittenFiles) {
  std::string path;
  ASSERT_EQ(errorOf("# my profile\n\n  plate.radius = 0.1   # measured\r\nmouth.xyz=0.3 0.4\t0.9\n"
                    "mouth.rpy = 0 0 1.5707963267948966\n",
                    &path),
            "");
  const auto p = loadProfile(path);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->plate_radius, 0.1);
  EXPECT_FALSE(p->plate_centre);
  ASSERT_TRUE(p->mouth);
  EXPECT_EQ(p->mouth->translation(), Vector3d(0.3, 0.4, 0.9));
  EXPECT_TRUE(p->mouth->linear().isApprox(pose(Vector3d::Zero(), 0, 0, std::numbers::pi / 2).linear(), 1e-15));
  // Position only: identity orientation.
  ASSERT_EQ(errorOf("mouth.xyz = 1 2 3\n", &path), "");
  EXPECT_TRUE(loadProfile(path)->mouth->linear().isIdentity(0.0));
  // Orientation as a row-major matrix: a quarter turn about z.
  ASSERT_EQ(errorOf("mouth.xyz = 1 2 3\nmouth.rotation = 0 -1 0  1 0 0  0 0 1\n", &path), "");
  EXPECT_EQ(loadProfile(path)->mouth->rotation() * Vector3d::UnitX(), Vector3d::UnitY());
  ASSERT_EQ(errorOf("plate.centre = 0.5 -0.25 0.75\n", &path), "");
  EXPECT_EQ(loadProfile(path)->plate_centre, Vector3d(0.5, -0.25, 0.75));
}

TEST(Profile, MalformedLinesNameFileAndLine) {
  EXPECT_EQ(errorOf("# c\nplate.radius 0.1\n"), ":2: expected KEY = VALUE");
  EXPECT_EQ(errorOf("= 0.1\n"), ":1: expected KEY = VALUE");
  EXPECT_EQ(errorOf("plate.radus = 0.1\n"),
            ":1: unknown key 'plate.radus' (expected mouth.xyz, mouth.rpy, mouth.rotation, plate.centre or plate.radius)");
  EXPECT_EQ(errorOf("plate.radius = 0.1 0.2\n"), ":1: plate.radius needs 1 number (got 2)");
  EXPECT_EQ(errorOf("plate.radius =\n"), ":1: plate.radius needs 1 number (got 0)");
  EXPECT_EQ(errorOf("\nmouth.xyz = 1 2\n"), ":2: mouth.xyz needs 3 numbers (got 2)");
  EXPECT_EQ(errorOf("mouth.rotation = 1 0 0 0 1 0 0 0\n"), ":1: mouth.rotation needs 9 numbers (got 8)");
  EXPECT_EQ(errorOf("plate.centre = 1 two 3\n"), ":1: bad number 'two' in plate.centre");
  EXPECT_EQ(errorOf("plate.centre = 1 nan 3\n"), ":1: bad number 'nan' in plate.centre");
  EXPECT_EQ(errorOf("plate.centre = 1 2 3m\n"), ":1: bad number '3m' in plate.centre");
  EXPECT_EQ(errorOf("plate.radius = 0\n"), ":1: plate.radius must be > 0 (got 0)");
  EXPECT_EQ(errorOf("plate.radius = -0.1\n"), ":1: plate.radius must be > 0 (got -0.1)");
  EXPECT_EQ(errorOf("plate.radius = 0.1\n\nplate.radius = 0.2\n"), ":3: duplicate key 'plate.radius' (first on line 1)");
  EXPECT_EQ(errorOf("mouth.xyz = 0 0 1\nmouth.rotation = 1 0 0 0 1 0 0 0 2\n"),
            ":2: mouth.rotation is not a rotation matrix (orthonormal rows, determinant +1)");
  EXPECT_EQ(errorOf("mouth.xyz = 0 0 1\nmouth.rotation = -1 0 0 0 1 0 0 0 1\n"),
            ":2: mouth.rotation is not a rotation matrix (orthonormal rows, determinant +1)");
  EXPECT_EQ(errorOf("mouth.xyz = 0 0 1\nmouth.rotation = 1 0 0 0 1 0 0 0 1\nmouth.rpy = 0 0 0\n"),
            ":3: mouth.rpy and mouth.rotation both given: use one");
  EXPECT_EQ(errorOf("plate.radius = 0.1\nmouth.rpy = 0 0 0\n"), ":2: mouth.rpy given without mouth.xyz");
  EXPECT_EQ(errorOf("mouth.rotation = 1 0 0 0 1 0 0 0 1\n"), ":1: mouth.rotation given without mouth.xyz");
}

TEST(Profile, SaveRefusesWhatLoadWouldRefuse) {
  const std::string path = tempDir() + "/bad.profile";
  UserProfile p;
  p.plate_radius = -1.0;
  const auto e = saveProfile(path, p);
  ASSERT_FALSE(feedsim::test::ok(e));
  EXPECT_EQ(e.error().message, path + ": cannot save profile: plate.radius must be > 0 (got -1)");
  p.plate_radius.reset();
  p.plate_centre = Vector3d(0, std::nan(""), 0);
  EXPECT_EQ(saveProfile(path, p).error().message, path + ": cannot save profile: plate.centre is not finite");
  p.plate_centre.reset();
  p.mouth = Eigen::Isometry3d::Identity();
  p.mouth->linear() *= 2.0;
  EXPECT_EQ(saveProfile(path, p).error().message, path + ": cannot save profile: the mouth rotation is not a rotation matrix");
  p.mouth = Eigen::Isometry3d::Identity();
  p.mouth->translation().x() = INFINITY;
  EXPECT_EQ(saveProfile(path, p).error().message, path + ": cannot save profile: mouth.xyz is not finite");
  EXPECT_FALSE(std::filesystem::exists(path));
  const std::string nowhere = tempDir() + "/no/such/dir/p.profile";
  EXPECT_EQ(saveProfile(nowhere, UserProfile{}).error().message, nowhere + ": cannot write profile");
}

TEST(Profile, EqualityComparesEveryField) {
  UserProfile a, b;
  EXPECT_TRUE(a == b);
  a.mouth = Eigen::Isometry3d::Identity();
  EXPECT_FALSE(a == b);
  b.mouth = Eigen::Isometry3d::Identity();
  EXPECT_TRUE(a == b);
  b.mouth->translation().z() = 1e-300;
  EXPECT_FALSE(a == b);
  b.mouth = a.mouth;
  b.plate_radius = 0.1;
  EXPECT_FALSE(a == b);
}

}  // namespace
