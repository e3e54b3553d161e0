// Geometry -> Bullet shapes (engine/src/physics/shapes.cpp): a box or cylinder thinner than twice
// the collision margin keeps both faces where the geometry puts them, and the closed-form
// sphere-box contact the world uses agrees with GJK on it.
#include <cmath>

#include <BulletCollision/CollisionDispatch/btSphereBoxCollisionAlgorithm.h>
#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include "physics/shapes.hpp"

namespace feedsim::physics {
namespace {

// The nearest contact distance (m) between a sphere of radius r at p and `shape` at the origin,
// with GJK or with the closed-form sphere-box algorithm; +inf if none within 1 cm.
double distance(btCollisionShape* shape, double r, const btVector3& p, bool closed_form) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btSphereBoxCollisionAlgorithm::CreateFunc sphere_box;
  if (closed_form) dispatcher.registerClosestPointsCreateFunc(SPHERE_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE, &sphere_box);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  btSphereShape sphere(r);
  sphere.setMargin(r);
  btCollisionObject a, b;
  a.setCollisionShape(&sphere);
  b.setCollisionShape(shape);
  btTransform T = btTransform::getIdentity();
  T.setOrigin(p);
  a.setWorldTransform(T);
  struct Nearest : btCollisionWorld::ContactResultCallback {
    double d = HUGE_VAL;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int, const btCollisionObjectWrapper*, int,
                             int) override {
      d = std::min(d, static_cast<double>(cp.getDistance()));
      return 0;
    }
  } nearest;
  nearest.m_closestDistanceThreshold = 0.01;
  world.contactPairTest(&a, &b, nearest);
  return nearest.d;
}

// The shape of a box of full extents `size` (m) at the default 1 mm collision margin.
btCollisionShape* boxShape(const Eigen::Vector3d& size, ShapeStore& store) {
  Geometry g;
  g.type = ShapeType::Box;
  g.size = size;
  int hull_vertices = 0;
  return makeConvexShape(g, RobotModel{}, 0.001, 32, store, hull_vertices);
}

TEST(Shapes, AThinBoxKeepsBothFacesWhereItsGeometryPutsThem) {
  // The spoon's bowl plates: 1.5 mm thick against the 1 mm margin. With the margin inside out,
  // GJK found the -z face 0.25 mm further out than the +z face. (Spheres 0.05 mm into a face: the
  // closed form reports only contacts within the manifold's breaking distance.)
  ShapeStore store;
  btCollisionShape* box = boxShape({0.0106, 0.0133, 0.0015}, store);
  ASSERT_NE(box, nullptr);
  EXPECT_DOUBLE_EQ(box->getMargin(), 0.00075);
  const double r = 0.003;
  for (bool closed_form : {false, true}) {
    const char* how = closed_form ? "closed form" : "GJK";
    EXPECT_NEAR(distance(box, r, {0, 0, 0.0037}, closed_form), -0.00005, 1e-6) << how;
    EXPECT_NEAR(distance(box, r, {0, 0, -0.0037}, closed_form), -0.00005, 1e-6) << how;
    // A side: the box's full extents hold (the margin is inside them).
    EXPECT_NEAR(distance(box, r, {0.0053 + 0.0029, 0, 0}, closed_form), -0.0001, 1e-6) << how;
  }
}

TEST(Shapes, AThickBoxAndACylinderKeepTheGivenMargin) {
  ShapeStore store;
  EXPECT_DOUBLE_EQ(boxShape({0.012, 0.003, 0.1}, store)->getMargin(), 0.001);
  Geometry g;
  g.type = ShapeType::Cylinder;
  g.radius = 0.01;
  g.length = 0.0012;  // a disc thinner than twice the margin: its margin inside
  int hull_vertices = 0;
  EXPECT_DOUBLE_EQ(makeConvexShape(g, RobotModel{}, 0.001, 32, store, hull_vertices)->getMargin(), 0.0006);
  EXPECT_DOUBLE_EQ(marginInside(btVector3(0.01, 0.02, 0.03), 0.001), 0.001);
}

}  // namespace
}  // namespace feedsim::physics
