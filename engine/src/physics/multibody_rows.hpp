// Multibody contact rows from a per-setup cache (private to engine/src/physics; docs/performance.md
// §4). Bullet sets up each row of a contact with a btMultiBody link (normal, two friction, two
// rolling: five a point) by walking the articulation twice: the row's Jacobian
// (fillConstraintJacobianMultiDof) and its response M⁻¹Jᵀ (calcAccelerationDeltasMultiDof), about
// 6,000 instructions each row, 20 % of a scoop. Both are linear in the row: a row's Jacobian is
// the link's dof twists dotted with its direction, and its response is a fixed matrix times the
// Jacobian. ChainResponse takes the twists of each touched link and the matrix once a setup
// (6 and dofs walks), and then a row costs a few dozen multiply-adds; CachedRowSolver sets up the
// rows as Bullet 3.24's btMultiBodyConstraintSolver does, with those numbers, and iterates over
// them as it does, without the six base entries of a fixed-base arm (zeros there).
#pragma once

#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

namespace feedsim::physics {

// The linear response of multibodies over one solver setup (their configuration fixed).
class ChainResponse {
 public:
  // True when rows of `mb` can come from the cache: every joint revolute, prismatic or fixed,
  // no kinematic link (Bullet's walk skips those).
  static bool supports(const btMultiBody& mb);
  // Forgets everything: the next setup (the bodies moved).
  void reset() { ++epoch_; }
  // A row's Jacobian, laid out as Bullet's (6 base entries, then one per dof): angular part `ang`
  // and linear part `lin` (world) at the world point `p` on `link` (-1: the base).
  void jacobian(const btMultiBody& mb, int link, const btVector3& p, const btVector3& ang, const btVector3& lin,
                btScalar* jac, btMultiBodyJacobianData& scratch);
  // The response to a unit impulse along `jac` (6 + dofs entries, as calcAccelerationDeltasMultiDof).
  void deltas(const btMultiBody& mb, const btScalar* jac, btScalar* out, btMultiBodyJacobianData& scratch);
  // calcAccelerationDeltasMultiDof's own result (6 + dofs entries, bit for bit: the same call)
  // for a unit impulse on generalized coordinate k (the base's six first; a fixed base's never
  // respond: k >= 6 there) and for no impulse at all (its zeros keep their signs).
  const btScalar* unitResponse(const btMultiBody& mb, int k, btMultiBodyJacobianData& scratch);
  const btScalar* zeroResponse(const btMultiBody& mb, btMultiBodyJacobianData& scratch);

 private:
  struct LinkTwists {
    const btMultiBody* mb = nullptr;
    int link = -2;
    unsigned epoch = 0;
    btVector3 origin{0, 0, 0};           // m: where v is taken (the link frame's origin), world
    std::vector<btVector3> w, v;         // per dof: angular (rad/s) and linear velocity at origin (m/s) of a unit rate
  };
  struct Inverse {
    const btMultiBody* mb = nullptr;
    unsigned epoch = 0;
    int size = 0;                        // 6 + dofs
    int first = 6;                       // first column that responds (0 with a moving base)
    std::vector<btScalar> cols;          // column k: the response to a unit generalized force k
    unsigned zero_epoch = 0;
    std::vector<btScalar> zero;          // the response to no force (zeroResponse)
  };
  LinkTwists& twists(const btMultiBody& mb, int link, btMultiBodyJacobianData& scratch);
  Inverse& inverse(const btMultiBody& mb, btMultiBodyJacobianData& scratch);

  unsigned epoch_ = 1;
  std::vector<LinkTwists> links_;
  std::vector<Inverse> bodies_;
  std::vector<btScalar> probe_;
};

// Bullet's joint motor; CachedRowSolver sets up its row with the chain's walks from a
// ChainResponse, bit for bit Bullet's row (it reads the motor's targets).
class JointMotor : public btMultiBodyJointMotor {
 public:
  using btMultiBodyJointMotor::btMultiBodyJointMotor;

 private:
  friend class CachedRowSolver;
};

// Bullet's multibody solver with the contacts of one multibody against a rigid or static body
// set up from a ChainResponse (the same rows, up to rounding); other contacts as Bullet does.
// A JointMotor's row is Bullet's own, its two walks along the chain taken from the ChainResponse.
class CachedRowSolver : public btMultiBodyConstraintSolver {
 public:
  // Off: every row as Bullet sets it up (for comparisons).
  void setCached(bool on) { cached_ = on; }
  // Off: Bullet's own iteration over the multibody rows (for comparisons; the results are the same bit for bit).
  void setOwnIterations(bool on) { own_iterations_ = on; }
  // Off: JointMotor rows as Bullet sets them up (for comparisons; the rows are the same bit for bit).
  void setOwnMotorRows(bool on) { own_motor_rows_ = on; }
  // On: a friction cone's direction by Bullet's atan2 and sincos (bit for bit Bullet's iteration);
  // off (the default): by the sums over their length, the same to rounding.
  void setExactCone(bool on) { exact_cone_ = on; }

 protected:
  void convertContacts(btPersistentManifold** manifolds, int num_manifolds, const btContactSolverInfo& info) override;
  // Bullet 3.24's iteration over the multibody rows, each row's dot product and impulse over the
  // dof entries alone where the base is fixed (its six entries meet zero velocity changes and
  // zero responses there): bit for bit Bullet's with setExactCone (the rigid rows stay Bullet's own).
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info, btIDebugDraw* debug_draw) override;
  // convertMultiBodyContact's rows, from the cache (exactly one body a supported multibody link).
  void convertCachedContact(btPersistentManifold* manifold, const btContactSolverInfo& info);
  // Bullet's split-impulse iterations over the rigid contacts, with the push rows of the arm's
  // contacts (below) in the same iterations.
  void solveGroupCacheFriendlySplitImpulseIterations(btCollisionObject** bodies, int num_bodies,
                                                     btPersistentManifold** manifolds, int num_manifolds,
                                                     btTypedConstraint** constraints, int num_constraints,
                                                     const btContactSolverInfo& info, btIDebugDraw* debug_draw) override;

 private:
  void initRow(btMultiBodySolverConstraint& c, const btPersistentManifold& m, int body_a, int body_b, int friction_index,
               btManifoldPoint& cp) const;
  void setupContactRow(btMultiBodySolverConstraint& c, const btVector3& normal, btManifoldPoint& cp,
                       const btContactSolverInfo& info, btScalar& relaxation, bool is_friction);
  void setupTorsionalRow(btMultiBodySolverConstraint& c, const btVector3& axis, btManifoldPoint& cp,
                         btScalar friction, const btContactSolverInfo& info, btScalar& relaxation);
  // Split impulse for the arm's contacts with rigid bodies (Bullet gives multibody rows none):
  // where a contact of the arm with a moving rigid body is deeper than Bullet's split-impulse
  // threshold (info.m_splitImpulse on), its depth is corrected as Bullet corrects a rigid pair's,
  // by a push on the rigid body's position alone, without velocity, in the split-impulse
  // iterations; the arm is not pushed (its joints follow their motors). The velocity row keeps
  // only its velocity error.
  struct PushRow {
    int body;                        // the rigid side's solver body
    btVector3 normal, rxn, angular;  // its side of the row: n, r×n, I⁻¹(r×n)
    btScalar rhs, cfm, jac, applied; // push impulse: target, softness, 1 / (its effective inverse mass + cfm), so far
  };
  btScalar resolvePushRow(PushRow& p);

  // One row's impulse update (Bullet's resolveSingleConstraintRowGeneric); returns its residual.
  btScalar resolveRow(const btMultiBodySolverConstraint& c);
  // Two friction rows of one point within their cone (Bullet's resolveConeFrictionConstraintRows).
  btScalar resolveConeRows(const btMultiBodySolverConstraint& a, const btMultiBodySolverConstraint& b);
  struct Side;
  btScalar sideDeltaVelocity(const Side& s) const;
  void applySideImpulse(const Side& s, btScalar impulse);
  // A row's impulse change before its limits: (rhs − cfm·applied) − J·Δv / (J M⁻¹ Jᵀ), in Bullet's order.
  btScalar unclampedImpulse(const btMultiBodySolverConstraint& c) const;
  // An impulse change along a row applied to both sides' velocity changes (the solver's and the multibody's).
  void applyRowImpulse(const btMultiBodySolverConstraint& c, btScalar impulse);
  // The multibody side of a row: its delta-velocity slot, Jacobian and response.
  // A multibody side's places in the solver's data, as Bullet's fillMultiBodyConstraint makes them:
  // the body's delta-velocity block (one a solve) and a new Jacobian and response (6 + dofs each).
  void allocateMultiBodySide(btMultiBody& mb, int& delta_index, int& jac_index);
  void fillMultiBodySide(btMultiBody& mb, int link, const btVector3& p, const btVector3& ang, const btVector3& lin,
                         int& delta_index, int& jac_index);

  // btMultiBodyJointMotor::createConstraintRows (Bullet 3.24) for `motor`, with
  // fillMultiBodyConstraint's two calcAccelerationDeltasMultiDof walks from the cache; false
  // (nothing done) for a motor whose rows this cannot set up.
  bool createMotorRows(JointMotor& motor, const btContactSolverInfo& info);
  // The multibody constraints' rows and their warm start: the end of Bullet 3.24's convertContacts.
  void convertMultiBodyConstraints(const btContactSolverInfo& info);

  bool cached_ = true;
  bool own_iterations_ = true;
  bool own_motor_rows_ = true;
  bool exact_cone_ = false;
  ChainResponse response_;
  std::vector<PushRow> push_rows_;  // this solve's (convertContacts clears them)
};

}  // namespace feedsim::physics
