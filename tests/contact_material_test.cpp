// The contact material rules (engine/src/physics/contact_material.cpp): the food's, no spinning
// resistance against a robot link, everything else as Bullet combined it; and a compliant
// contact's spring and damper shared among its manifold's points.
#include <gtest/gtest.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "physics/contact_material.hpp"

namespace feedsim {
namespace {

struct ContactMaterial : ::testing::Test {
  btSphereShape sphere{0.003};
  btBoxShape box{btVector3(0.1, 0.1, 0.01)};
  btRigidBody food{btRigidBody::btRigidBodyConstructionInfo(2e-4, nullptr, &sphere)};
  btCollisionObject plate;
  btMultiBody arm{1, 1.0, btVector3(1, 1, 1), true, false};
  btMultiBodyLinkCollider link{&arm, 0};

  btManifoldPoint touch(btCollisionObject* other, bool food_first) {
    btManifoldPoint cp;
    cp.m_combinedFriction = 0.45;
    cp.m_combinedRollingFriction = 4e-6;
    cp.m_combinedSpinningFriction = 4e-6;
    const btTransform I = btTransform::getIdentity();
    btCollisionObjectWrapper f(nullptr, &sphere, &food, I, -1, -1), o(nullptr, &box, other, I, -1, 3);
    EXPECT_TRUE(food_first ? physics::contactMaterial(cp, &f, -1, -1, &o, -1, 3)
                           : physics::contactMaterial(cp, &o, -1, 3, &f, -1, -1));
    return cp;
  }
};

TEST_F(ContactMaterial, FoodOnALinkLosesOnlyItsSpinningResistance) {
  for (bool food_first : {true, false}) {
    const btManifoldPoint cp = touch(&link, food_first);
    EXPECT_EQ(cp.m_combinedSpinningFriction, 0.0);
    EXPECT_EQ(cp.m_combinedRollingFriction, 4e-6);
    EXPECT_EQ(cp.m_combinedFriction, 0.45);
  }
}

TEST_F(ContactMaterial, FoodOnThePlateOrOnFoodKeepsIt) {
  plate.setCollisionShape(&box);
  for (bool food_first : {true, false}) {
    EXPECT_EQ(touch(&plate, food_first).m_combinedSpinningFriction, 4e-6);
    EXPECT_EQ(touch(&food, food_first).m_combinedSpinningFriction, 4e-6);
  }
}

// A soft utensil's spring is its manifold's, however many points that manifold holds: two points
// as deep as one share its stiffness (before, each had all of it and the force doubled
// when a shorter step let the manifold gather more points: docs/report.md § Invariance).
TEST_F(ContactMaterial, ACompliantContactsSpringIsSharedAmongItsPoints) {
  plate.setCollisionShape(&box);
  physics::SoftContact soft{.stiffness = 5000.0, .damping = 100.0, .surfaces = {&plate}};
  link.setUserPointer(&soft);
  btPersistentManifold m(&link, &plate, 0, 0.002, 0.0);
  auto add = [&](double depth) {
    btManifoldPoint p(btVector3(0, 0, 0), btVector3(0, 0, 0), btVector3(0, 0, 1), -depth);
    m.addManifoldPoint(p);
  };
  auto sums = [&] {
    double k = 0.0, c = 0.0;
    for (int i = 0; i < m.getNumContacts(); ++i) {
      EXPECT_TRUE(m.getContactPoint(i).m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING);
      k += m.getContactPoint(i).m_combinedContactStiffness1;
      c += m.getContactPoint(i).m_combinedContactDamping1;
    }
    return std::pair{k, c};
  };
  add(0.0005);
  physics::shareCompliance(m);
  EXPECT_DOUBLE_EQ(m.getContactPoint(0).m_combinedContactStiffness1, 5000.0);
  add(0.0005);
  physics::shareCompliance(m);
  EXPECT_DOUBLE_EQ(m.getContactPoint(0).m_combinedContactStiffness1, 2500.0) << "two as deep: half each";
  EXPECT_DOUBLE_EQ(sums().first, 5000.0);
  EXPECT_DOUBLE_EQ(sums().second, 100.0);
  add(0.0);  // a point just touching takes no share yet: the force does not jump when it appears
  add(0.001);
  physics::shareCompliance(m);
  EXPECT_DOUBLE_EQ(m.getContactPoint(2).m_combinedContactStiffness1, 0.0);
  EXPECT_DOUBLE_EQ(m.getContactPoint(3).m_combinedContactStiffness1, 2500.0) << "by depth: 1 of 2 mm";
  EXPECT_DOUBLE_EQ(sums().first, 5000.0);
  m.clearManifold();
  add(-0.001);  // none below the surface: an equal share each
  add(-0.0005);
  physics::shareCompliance(m);
  EXPECT_DOUBLE_EQ(m.getContactPoint(0).m_combinedContactStiffness1, 2500.0);

  plate.setContactStiffnessAndDamping(5000.0, 20.0);  // a compliant surface too: in series
  const auto c = physics::pairCompliance(&plate, &link);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->stiffness, 2500.0, 1e-6);
  EXPECT_NEAR(c->damping, 100.0 + 20.0 + 0.1, 1e-9) << "Bullet's rigid side adds its default 0.1";

  btPersistentManifold rigid(&food, &link, 0, 0.002, 0.0);  // food on the spoon: rigid, left alone
  btManifoldPoint p(btVector3(0, 0, 0), btVector3(0, 0, 0), btVector3(0, 0, 1), -0.001);
  rigid.addManifoldPoint(p);
  EXPECT_FALSE(physics::pairCompliance(&food, &link));
  physics::shareCompliance(rigid);
  EXPECT_FALSE(rigid.getContactPoint(0).m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING);
  link.setUserPointer(nullptr);
}

}  // namespace
}  // namespace feedsim
