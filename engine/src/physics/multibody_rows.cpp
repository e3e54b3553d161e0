#include "physics/multibody_rows.hpp"

#include <cmath>

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace feedsim::physics {

bool ChainResponse::supports(const btMultiBody& mb) {
  for (int i = 0; i < mb.getNumLinks(); ++i) {
    const auto type = mb.getLink(i).m_jointType;
    if (type != btMultibodyLink::eRevolute && type != btMultibodyLink::ePrismatic && type != btMultibodyLink::eFixed)
      return false;
    if (mb.isLinkKinematic(i)) return false;
  }
  return true;
}

ChainResponse::LinkTwists& ChainResponse::twists(const btMultiBody& mb, int link, btMultiBodyJacobianData& s) {
  LinkTwists* t = nullptr;
  for (LinkTwists& x : links_)
    if (x.mb == &mb && x.link == link) t = &x;
  if (!t) {
    t = &links_.emplace_back();
    t->mb = &mb;
    t->link = link;
  }
  if (t->epoch == epoch_) return *t;
  t->epoch = epoch_;
  const int n = mb.getNumDofs();
  t->w.assign(n, btVector3(0, 0, 0));
  t->v.assign(n, btVector3(0, 0, 0));
  t->origin = mb.getLink(link).m_cachedWorldTransform.getOrigin();
  // A unit angular direction gives each dof's angular velocity; a unit linear one at the origin,
  // each dof's velocity of the point there (Bullet's own walk, six times instead of once a row).
  probe_.resize(6 + n);
  const btVector3 zero(0, 0, 0);
  for (int k = 0; k < 3; ++k) {
    btVector3 e(0, 0, 0);
    e[k] = 1;
    mb.fillConstraintJacobianMultiDof(link, t->origin, e, zero, probe_.data(), s.scratch_r, s.scratch_v, s.scratch_m);
    for (int i = 0; i < n; ++i) t->w[i][k] = probe_[6 + i];
    mb.fillConstraintJacobianMultiDof(link, t->origin, zero, e, probe_.data(), s.scratch_r, s.scratch_v, s.scratch_m);
    for (int i = 0; i < n; ++i) t->v[i][k] = probe_[6 + i];
  }
  return *t;
}

ChainResponse::Inverse& ChainResponse::inverse(const btMultiBody& mb, btMultiBodyJacobianData& s) {
  Inverse* m = nullptr;
  for (Inverse& x : bodies_)
    if (x.mb == &mb) m = &x;
  if (!m) {
    m = &bodies_.emplace_back();
    m->mb = &mb;
  }
  if (m->epoch == epoch_) return *m;
  m->epoch = epoch_;
  m->size = 6 + mb.getNumDofs();
  m->first = mb.isBaseStaticOrKinematic() ? 6 : 0;  // a fixed base ignores the base's entries
  m->cols.assign(static_cast<size_t>(m->size) * m->size, 0.0);
  probe_.assign(m->size, 0.0);
  for (int k = m->first; k < m->size; ++k) {
    probe_[k] = 1;
    mb.calcAccelerationDeltasMultiDof(probe_.data(), &m->cols[static_cast<size_t>(k) * m->size], s.scratch_r, s.scratch_v);
    probe_[k] = 0;
  }
  return *m;
}

void ChainResponse::jacobian(const btMultiBody& mb, int link, const btVector3& p, const btVector3& ang,
                             const btVector3& lin, btScalar* jac, btMultiBodyJacobianData& s) {
  const btVector3 base = (p - mb.getBasePos()).cross(lin) + ang;
  for (int k = 0; k < 3; ++k) {
    jac[k] = base[k];
    jac[3 + k] = lin[k];
  }
  const int n = mb.getNumDofs();
  if (link < 0) {
    for (int i = 0; i < n; ++i) jac[6 + i] = 0;
    return;
  }
  const LinkTwists& t = twists(mb, link, s);
  const btVector3 a = (p - t.origin).cross(lin) + ang;  // v(p) = v(origin) + w x (p - origin)
  for (int i = 0; i < n; ++i) jac[6 + i] = lin.dot(t.v[i]) + a.dot(t.w[i]);
}

const btScalar* ChainResponse::unitResponse(const btMultiBody& mb, int k, btMultiBodyJacobianData& s) {
  const Inverse& m = inverse(mb, s);
  return k >= m.first && k < m.size ? &m.cols[static_cast<size_t>(k) * m.size] : nullptr;
}

const btScalar* ChainResponse::zeroResponse(const btMultiBody& mb, btMultiBodyJacobianData& s) {
  Inverse& m = inverse(mb, s);
  if (m.zero_epoch != epoch_) {
    m.zero_epoch = epoch_;
    m.zero.assign(m.size, 0.0);
    probe_.assign(m.size, 0.0);
    mb.calcAccelerationDeltasMultiDof(probe_.data(), m.zero.data(), s.scratch_r, s.scratch_v);
  }
  return m.zero.data();
}

void ChainResponse::deltas(const btMultiBody& mb, const btScalar* jac, btScalar* out, btMultiBodyJacobianData& s) {
  const Inverse& m = inverse(mb, s);
  for (int j = 0; j < m.size; ++j) out[j] = 0;
  // A fixed base neither takes a force nor moves: its rows and columns are zero.
  for (int k = m.first; k < m.size; ++k) {
    const btScalar f = jac[k];
    if (f == 0) continue;
    const btScalar* col = &m.cols[static_cast<size_t>(k) * m.size];
    for (int j = m.first; j < m.size; ++j) out[j] += f * col[j];
  }
}

void CachedRowSolver::convertContacts(btPersistentManifold** manifolds, int num_manifolds,
                                      const btContactSolverInfo& info) {
  if (!cached_) {
    btMultiBodyConstraintSolver::convertContacts(manifolds, num_manifolds, info);
    return;
  }
  response_.reset();
  push_rows_.clear();
  for (int i = 0; i < num_manifolds; ++i) {
    btPersistentManifold* m = manifolds[i];
    const auto* a = btMultiBodyLinkCollider::upcast(m->getBody0());
    const auto* b = btMultiBodyLinkCollider::upcast(m->getBody1());
    if (!a && !b)
      convertContact(m, info);
    else if ((a && b) || !ChainResponse::supports(*(a ? a : b)->m_multiBody))
      convertMultiBodyContact(m, info);
    else
      convertCachedContact(m, info);
  }
  convertMultiBodyConstraints(info);
}

void CachedRowSolver::initRow(btMultiBodySolverConstraint& c, const btPersistentManifold& m, int body_a, int body_b,
                              int friction_index, btManifoldPoint& cp) const {
  const auto* a = btMultiBodyLinkCollider::upcast(m.getBody0());
  const auto* b = btMultiBodyLinkCollider::upcast(m.getBody1());
  c.m_orgConstraint = nullptr;
  c.m_orgDofIndex = -1;
  c.m_frictionIndex = friction_index;
  c.m_solverBodyIdA = body_a;
  c.m_solverBodyIdB = body_b;
  c.m_multiBodyA = a ? a->m_multiBody : nullptr;
  if (a) c.m_linkA = a->m_link;
  c.m_multiBodyB = b ? b->m_multiBody : nullptr;
  if (b) c.m_linkB = b->m_link;
  c.m_originalContactPoint = &cp;
}

void CachedRowSolver::convertCachedContact(btPersistentManifold* manifold, const btContactSolverInfo& info) {
  auto* obj0 = const_cast<btCollisionObject*>(manifold->getBody0());
  auto* obj1 = const_cast<btCollisionObject*>(manifold->getBody1());
  const bool mb0 = btMultiBodyLinkCollider::upcast(obj0) != nullptr;
  const bool mb1 = btMultiBodyLinkCollider::upcast(obj1) != nullptr;
  const int body_a = mb0 ? -1 : getOrInitSolverBody(*obj0, info.m_timeStep);
  const int body_b = mb1 ? -1 : getOrInitSolverBody(*obj1, info.m_timeStep);
  const bool two_directions = info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS;
  const bool cone = two_directions && !(info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION);
  int rolling_points = 4;  // Bullet's: rolling and spinning resistance on a manifold's first four points

  for (int j = 0; j < manifold->getNumContacts(); ++j) {
    btManifoldPoint& cp = manifold->getContactPoint(j);
    if (cp.getDistance() > manifold->getContactProcessingThreshold()) {
      cp.m_appliedImpulse = 0;
      cp.m_prevRHS = 0;
      continue;
    }
    btScalar relaxation;
    const int normal_index = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& normal = m_multiBodyNormalContactConstraints.expandNonInitializing();
    initRow(normal, *manifold, body_a, body_b, 0, cp);
    setupContactRow(normal, cp.m_normalWorldOnB, cp, info, relaxation, false);
    normal.m_frictionIndex = m_multiBodyFrictionContactConstraints.size();

    btPlaneSpace1(cp.m_normalWorldOnB, cp.m_lateralFrictionDir1, cp.m_lateralFrictionDir2);
    cp.m_lateralFrictionDir1.normalize();
    cp.m_lateralFrictionDir2.normalize();

    if (rolling_points > 0) {
      if (cp.m_combinedSpinningFriction > 0) {
        btMultiBodySolverConstraint& c = m_multiBodySpinningFrictionContactConstraints.expandNonInitializing();
        initRow(c, *manifold, body_a, body_b, normal_index, cp);
        setupTorsionalRow(c, cp.m_normalWorldOnB, cp, cp.m_combinedSpinningFriction, info, relaxation);
      }
      if (cp.m_combinedRollingFriction > 0) {
        applyAnisotropicFriction(obj0, cp.m_lateralFrictionDir1, btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
        applyAnisotropicFriction(obj1, cp.m_lateralFrictionDir1, btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
        applyAnisotropicFriction(obj0, cp.m_lateralFrictionDir2, btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
        applyAnisotropicFriction(obj1, cp.m_lateralFrictionDir2, btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
        for (const btVector3* axis : {&cp.m_lateralFrictionDir1, &cp.m_lateralFrictionDir2}) {
          btMultiBodySolverConstraint& c = cone ? m_multiBodyTorsionalFrictionContactConstraints.expandNonInitializing()
                                                : m_multiBodyFrictionContactConstraints.expandNonInitializing();
          initRow(c, *manifold, body_a, body_b, normal_index, cp);
          setupTorsionalRow(c, *axis, cp, cp.m_combinedRollingFriction, info, relaxation);
        }
      }
      --rolling_points;
    }

    const bool cached_directions = (info.m_solverMode & SOLVER_ENABLE_FRICTION_DIRECTION_CACHING) &&
                                   (cp.m_contactPointFlags & BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED);
    const int directions = two_directions ? 2 : 1;
    for (int d = 0; d < directions; ++d) {
      btVector3& axis = d == 0 ? cp.m_lateralFrictionDir1 : cp.m_lateralFrictionDir2;
      if (!cached_directions) {
        applyAnisotropicFriction(obj0, axis, btCollisionObject::CF_ANISOTROPIC_FRICTION);
        applyAnisotropicFriction(obj1, axis, btCollisionObject::CF_ANISOTROPIC_FRICTION);
      }
      btMultiBodySolverConstraint& c = m_multiBodyFrictionContactConstraints.expandNonInitializing();
      initRow(c, *manifold, body_a, body_b, normal_index, cp);
      setupContactRow(c, axis, cp, info, relaxation, true);
    }
    if (!cached_directions) {
      if (two_directions && (info.m_solverMode & SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION))
        cp.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
    } else {
      btMultiBodySolverConstraint& n = m_multiBodyNormalContactConstraints[normal_index];
      n.m_appliedImpulse = 0;
      n.m_appliedPushImpulse = 0;
    }
  }
}

void CachedRowSolver::allocateMultiBodySide(btMultiBody& mb, int& delta_index, int& jac_index) {
  const int ndof = mb.getNumDofs() + 6;
  delta_index = mb.getCompanionId();
  if (delta_index < 0) {
    delta_index = m_data.m_deltaVelocities.size();
    mb.setCompanionId(delta_index);
    m_data.m_deltaVelocities.resize(m_data.m_deltaVelocities.size() + ndof);
  }
  jac_index = m_data.m_jacobians.size();
  m_data.m_jacobians.resize(m_data.m_jacobians.size() + ndof);
  m_data.m_deltaVelocitiesUnitImpulse.resize(m_data.m_deltaVelocitiesUnitImpulse.size() + ndof);
}

void CachedRowSolver::fillMultiBodySide(btMultiBody& mb, int link, const btVector3& p, const btVector3& ang,
                                        const btVector3& lin, int& delta_index, int& jac_index) {
  allocateMultiBodySide(mb, delta_index, jac_index);
  btScalar* jac = &m_data.m_jacobians[jac_index];
  response_.jacobian(mb, link, p, ang, lin, jac, m_data);
  response_.deltas(mb, jac, &m_data.m_deltaVelocitiesUnitImpulse[jac_index], m_data);
}

namespace {

// J·v over a multibody's entries (6 + dofs).
btScalar rowVelocity(const btMultiBody& mb, const btScalar* jac) {
  btScalar v = 0;
  const int n = mb.getNumDofs() + 6;
  for (int i = 0; i < n; ++i) v += mb.getVelocityVector()[i] * jac[i];
  return v;
}

// J·M⁻¹Jᵀ over a multibody's entries.
btScalar rowMass(const btMultiBody& mb, const btScalar* jac, const btScalar* delta) {
  btScalar d = 0;
  const int n = mb.getNumDofs() + 6;
  for (int i = 0; i < n; ++i) d += jac[i] * delta[i];
  return d;
}

// The velocity of a rigid body's point at `rel_pos` (m, from its origin) after a step `dt` (s) of
// its applied force and torque alone.
btVector3 predictedVelocity(const btRigidBody& rb, const btVector3& rel_pos, btScalar dt) {
  return rb.getVelocityInLocalPoint(rel_pos) + (rb.getTotalTorque() * rb.getInvInertiaTensorWorld() * dt).cross(rel_pos) +
         rb.getTotalForce() * rb.getInvMass() * dt;
}

}  // namespace

void CachedRowSolver::setupContactRow(btMultiBodySolverConstraint& c, const btVector3& normal, btManifoldPoint& cp,
                                      const btContactSolverInfo& info, btScalar& relaxation, bool is_friction) {
  btMultiBody* mb_a = c.m_multiBodyA;
  btMultiBody* mb_b = c.m_multiBodyB;
  const btVector3& pos1 = cp.getPositionWorldOnA();
  const btVector3& pos2 = cp.getPositionWorldOnB();
  btSolverBody* body_a = mb_a ? nullptr : &m_tmpSolverBodyPool[c.m_solverBodyIdA];
  btSolverBody* body_b = mb_b ? nullptr : &m_tmpSolverBodyPool[c.m_solverBodyIdB];
  btRigidBody* rb0 = mb_a ? nullptr : body_a->m_originalBody;
  btRigidBody* rb1 = mb_b ? nullptr : body_b->m_originalBody;
  btVector3 rel_pos1(0, 0, 0), rel_pos2(0, 0, 0);
  if (body_a) rel_pos1 = pos1 - body_a->getWorldTransform().getOrigin();
  if (body_b) rel_pos2 = pos2 - body_b->getWorldTransform().getOrigin();
  relaxation = info.m_sor;
  const btScalar inv_dt = btScalar(1) / info.m_timeStep;

  // cfm = 1 / (dt kp + kd), erp = dt kp / (dt kp + kd)
  btScalar cfm = is_friction ? info.m_frictionCFM : info.m_globalCfm;
  btScalar erp = is_friction ? info.m_frictionERP : info.m_erp2;
  if (!is_friction) {
    if (cp.m_contactPointFlags & (BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP)) {
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) cfm = cp.m_contactCFM;
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_ERP) erp = cp.m_contactERP;
    } else if (cp.m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING) {
      btScalar denom = info.m_timeStep * cp.m_combinedContactStiffness1 + cp.m_combinedContactDamping1;
      if (denom < SIMD_EPSILON) denom = SIMD_EPSILON;
      cfm = btScalar(1) / denom;
      erp = (info.m_timeStep * cp.m_combinedContactStiffness1) / denom;
    }
  }
  cfm *= inv_dt;

  const btVector3 zero(0, 0, 0);
  if (mb_a) {
    rel_pos1 = pos1 - (c.m_linkA < 0 ? mb_a->getBasePos() : mb_a->getLink(c.m_linkA).m_cachedWorldTransform.getOrigin());
    fillMultiBodySide(*mb_a, c.m_linkA, pos1, zero, normal, c.m_deltaVelAindex, c.m_jacAindex);
    c.m_relpos1CrossNormal = rel_pos1.cross(normal);
    c.m_contactNormal1 = normal;
  } else {
    const btVector3 torque_axis0 = rel_pos1.cross(normal);
    c.m_relpos1CrossNormal = torque_axis0;
    c.m_contactNormal1 = normal;
    c.m_angularComponentA =
        rb0 ? rb0->getInvInertiaTensorWorld() * torque_axis0 * rb0->getAngularFactor() : btVector3(0, 0, 0);
  }
  if (mb_b) {
    rel_pos2 = pos2 - (c.m_linkB < 0 ? mb_b->getBasePos() : mb_b->getLink(c.m_linkB).m_cachedWorldTransform.getOrigin());
    fillMultiBodySide(*mb_b, c.m_linkB, pos2, zero, -normal, c.m_deltaVelBindex, c.m_jacBindex);
    c.m_relpos2CrossNormal = -rel_pos2.cross(normal);
    c.m_contactNormal2 = -normal;
  } else {
    const btVector3 torque_axis1 = rel_pos2.cross(normal);
    c.m_relpos2CrossNormal = -torque_axis1;
    c.m_contactNormal2 = -normal;
    c.m_angularComponentB =
        rb1 ? rb1->getInvInertiaTensorWorld() * -torque_axis1 * rb1->getAngularFactor() : btVector3(0, 0, 0);
  }

  btScalar denom0 = 0, denom1 = 0;
  if (mb_a)
    denom0 = rowMass(*mb_a, &m_data.m_jacobians[c.m_jacAindex], &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex]);
  else if (rb0)
    denom0 = rb0->getInvMass() + normal.dot(c.m_angularComponentA.cross(rel_pos1));
  if (mb_b)
    denom1 = rowMass(*mb_b, &m_data.m_jacobians[c.m_jacBindex], &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacBindex]);
  else if (rb1)
    denom1 = rb1->getInvMass() + normal.dot((-c.m_angularComponentB).cross(rel_pos2));
  const btScalar d = denom0 + denom1 + cfm;
  c.m_jacDiagABInv = d > SIMD_EPSILON ? relaxation / d : 0;  // 0: a singular, redundant row off

  btScalar distance = 0;
  if (!is_friction)
    distance = cp.getDistance() + info.m_linearSlop;
  else if (cp.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR)
    distance = (cp.getPositionWorldOnA() - cp.getPositionWorldOnB()).dot(normal);

  btScalar rel_vel = 0;
  if (mb_a)
    rel_vel += rowVelocity(*mb_a, &m_data.m_jacobians[c.m_jacAindex]);
  else if (rb0)
    rel_vel += predictedVelocity(*rb0, rel_pos1, info.m_timeStep).dot(c.m_contactNormal1);
  if (mb_b)
    rel_vel += rowVelocity(*mb_b, &m_data.m_jacobians[c.m_jacBindex]);
  else if (rb1)
    rel_vel += predictedVelocity(*rb1, rel_pos2, info.m_timeStep).dot(c.m_contactNormal2);
  c.m_friction = cp.m_combinedFriction;
  btScalar restitution = 0;
  if (!is_friction) {
    restitution = restitutionCurve(rel_vel, cp.m_combinedRestitution, info.m_restitutionVelocityThreshold);
    if (restitution <= 0) restitution = 0;
  }

  btScalar positional_error = 0;
  btScalar velocity_error = restitution - rel_vel;
  if (is_friction) {
    positional_error = -distance * erp / info.m_timeStep;
  } else if (distance > 0) {
    velocity_error -= distance / info.m_timeStep;  // speculative: may close the gap this step
  } else {
    positional_error = -distance * erp / info.m_timeStep;
  }
  // Split impulse (as Bullet's rigid contacts): a moving rigid side deeper than the threshold is
  // pushed out by position alone.
  btSolverBody* pushed = !is_friction && info.m_splitImpulse && distance <= info.m_splitImpulsePenetrationThreshold
                             ? (mb_a && rb1 ? body_b : mb_b && rb0 ? body_a : nullptr)
                             : nullptr;
  if (pushed) {
    const bool b_side = pushed == body_b;
    const btScalar denom = b_side ? denom1 : denom0;
    const btScalar jac = denom + cfm > SIMD_EPSILON ? relaxation / (denom + cfm) : 0;
    push_rows_.push_back({b_side ? c.m_solverBodyIdB : c.m_solverBodyIdA, b_side ? c.m_contactNormal2 : c.m_contactNormal1,
                          b_side ? c.m_relpos2CrossNormal : c.m_relpos1CrossNormal,
                          b_side ? c.m_angularComponentB : c.m_angularComponentA, positional_error * jac, cfm * jac, jac, 0});
    c.m_rhs = velocity_error * c.m_jacDiagABInv;
  } else {
    c.m_rhs = positional_error * c.m_jacDiagABInv + velocity_error * c.m_jacDiagABInv;
  }
  c.m_rhsPenetration = 0;
  c.m_lowerLimit = is_friction ? -c.m_friction : 0;
  c.m_upperLimit = is_friction ? c.m_friction : 1e10f;
  c.m_cfm = cfm * c.m_jacDiagABInv;

  c.m_appliedImpulse = 0;
  c.m_appliedPushImpulse = 0;
  if (!(info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING)) return;
  if (btFabs(cp.m_prevRHS) > 1e-5 && cp.m_prevRHS < 2 * c.m_rhs && c.m_rhs < 2 * cp.m_prevRHS) {
    c.m_appliedImpulse =
        is_friction ? 0 : cp.m_appliedImpulse / cp.m_prevRHS * c.m_rhs * info.m_articulatedWarmstartingFactor;
    if (c.m_appliedImpulse < 0) c.m_appliedImpulse = 0;
  }
  if (!c.m_appliedImpulse) return;
  const btScalar impulse = c.m_appliedImpulse;
  if (mb_a) {
    btScalar* dv = &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex];
    mb_a->applyDeltaVeeMultiDof2(dv, impulse);
    applyDeltaVee(dv, impulse, c.m_deltaVelAindex, mb_a->getNumDofs() + 6);
  } else if (rb0) {
    body_a->internalApplyImpulse(c.m_contactNormal1 * body_a->internalGetInvMass() * rb0->getLinearFactor(),
                                 c.m_angularComponentA, impulse);
  }
  if (mb_b) {
    btScalar* dv = &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacBindex];
    mb_b->applyDeltaVeeMultiDof2(dv, impulse);
    applyDeltaVee(dv, impulse, c.m_deltaVelBindex, mb_b->getNumDofs() + 6);
  } else if (rb1) {
    body_b->internalApplyImpulse(-c.m_contactNormal2 * body_b->internalGetInvMass() * rb1->getLinearFactor(),
                                 -c.m_angularComponentB, -impulse);
  }
}

void CachedRowSolver::setupTorsionalRow(btMultiBodySolverConstraint& c, const btVector3& axis, btManifoldPoint& cp,
                                        btScalar friction, const btContactSolverInfo& info, btScalar& relaxation) {
  btMultiBody* mb_a = c.m_multiBodyA;
  btMultiBody* mb_b = c.m_multiBodyB;
  btSolverBody* body_a = mb_a ? nullptr : &m_tmpSolverBodyPool[c.m_solverBodyIdA];
  btSolverBody* body_b = mb_b ? nullptr : &m_tmpSolverBodyPool[c.m_solverBodyIdB];
  btRigidBody* rb0 = mb_a ? nullptr : body_a->m_originalBody;
  btRigidBody* rb1 = mb_b ? nullptr : body_b->m_originalBody;
  relaxation = info.m_sor;

  const btVector3 zero(0, 0, 0);
  c.m_relpos1CrossNormal = axis;
  c.m_contactNormal1 = zero;
  if (mb_a)
    fillMultiBodySide(*mb_a, c.m_linkA, cp.getPositionWorldOnA(), axis, zero, c.m_deltaVelAindex, c.m_jacAindex);
  else
    c.m_angularComponentA = rb0 ? rb0->getInvInertiaTensorWorld() * axis * rb0->getAngularFactor() : zero;
  c.m_relpos2CrossNormal = -axis;
  c.m_contactNormal2 = zero;
  if (mb_b)
    fillMultiBodySide(*mb_b, c.m_linkB, cp.getPositionWorldOnB(), -axis, zero, c.m_deltaVelBindex, c.m_jacBindex);
  else
    c.m_angularComponentB = rb1 ? rb1->getInvInertiaTensorWorld() * -axis * rb1->getAngularFactor() : zero;

  btScalar denom0 = 0, denom1 = 0;
  if (mb_a)
    denom0 = rowMass(*mb_a, &m_data.m_jacobians[c.m_jacAindex], &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex]);
  else if (rb0)
    denom0 = (rb0->getInvInertiaTensorWorld() * c.m_relpos1CrossNormal).dot(c.m_relpos1CrossNormal);
  if (mb_b)
    denom1 = rowMass(*mb_b, &m_data.m_jacobians[c.m_jacBindex], &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacBindex]);
  else if (rb1)
    denom1 = (rb1->getInvInertiaTensorWorld() * c.m_relpos2CrossNormal).dot(c.m_relpos2CrossNormal);
  const btScalar d = denom0 + denom1 + info.m_globalCfm;
  c.m_jacDiagABInv = d > SIMD_EPSILON ? relaxation / d : 0;

  btScalar rel_vel = 0;
  if (mb_a) {
    rel_vel += rowVelocity(*mb_a, &m_data.m_jacobians[c.m_jacAindex]);
  } else if (rb0) {
    const btSolverBody& s = m_tmpSolverBodyPool[c.m_solverBodyIdA];
    rel_vel += c.m_contactNormal1.dot(s.m_linearVelocity + s.m_externalForceImpulse) +
               c.m_relpos1CrossNormal.dot(s.m_angularVelocity);
  }
  if (mb_b) {
    rel_vel += rowVelocity(*mb_b, &m_data.m_jacobians[c.m_jacBindex]);
  } else if (rb1) {
    const btSolverBody& s = m_tmpSolverBodyPool[c.m_solverBodyIdB];
    rel_vel += c.m_contactNormal2.dot(s.m_linearVelocity + s.m_externalForceImpulse) +
               c.m_relpos2CrossNormal.dot(s.m_angularVelocity);
  }
  c.m_friction = friction;
  c.m_appliedImpulse = 0;
  c.m_appliedPushImpulse = 0;
  c.m_rhs = (0 - rel_vel) * c.m_jacDiagABInv;
  c.m_rhsPenetration = 0;
  c.m_lowerLimit = -c.m_friction;
  c.m_upperLimit = c.m_friction;
  c.m_cfm = info.m_globalCfm * c.m_jacDiagABInv;
}

// The iteration: Bullet 3.24's btMultiBodyConstraintSolver::solveSingleIteration and its two row
// functions, operation for operation, except that a fixed base's six entries are skipped. They
// are exact zeros in every response (calcAccelerationDeltasMultiDof leaves a fixed base's
// acceleration zero), so the delta velocities there stay +0 and their products add +0 to sums
// that start at +0: skipping them changes no bit.

namespace {

// The first entry of a multibody's rows that can meet a non-zero velocity change.
int firstMovingEntry(const btMultiBody& mb) { return mb.hasFixedBase() ? 6 : 0; }

void markMoved(const btMultiBodySolverConstraint& c) {
  if (c.m_multiBodyA) c.m_multiBodyA->setPosUpdated(false);
  if (c.m_multiBodyB) c.m_multiBodyB->setPosUpdated(false);
}

}  // namespace

// One side of a row: its multibody's entries or its rigid body's (Bullet's solver body), as
// Bullet reads and updates each.
struct CachedRowSolver::Side {
  btMultiBody* mb;
  int jac_index, delta_index, body_id;
  const btVector3 &normal, &relpos_cross_normal, &angular_component;

  static Side a(const btMultiBodySolverConstraint& c) {
    return {c.m_multiBodyA, c.m_jacAindex, c.m_deltaVelAindex, c.m_solverBodyIdA, c.m_contactNormal1,
            c.m_relpos1CrossNormal, c.m_angularComponentA};
  }
  static Side b(const btMultiBodySolverConstraint& c) {
    return {c.m_multiBodyB, c.m_jacBindex, c.m_deltaVelBindex, c.m_solverBodyIdB, c.m_contactNormal2,
            c.m_relpos2CrossNormal, c.m_angularComponentB};
  }
};

namespace {

// a·b over n entries, summed in order (as Bullet's loops); the arm's six at compile time.
inline btScalar dotInOrder(const btScalar* a, const btScalar* b, int n) {
  btScalar v = 0;
  if (n == 6) {
    for (int i = 0; i < 6; ++i) v += a[i] * b[i];
  } else {
    for (int i = 0; i < n; ++i) v += a[i] * b[i];
  }
  return v;
}

// x += unit·impulse and y += unit·impulse over n entries (two arrays that do not overlap).
inline void addScaled(btScalar* __restrict x, btScalar* __restrict y, const btScalar* __restrict unit, btScalar impulse,
                      int n) {
  if (n == 6) {
    for (int i = 0; i < 6; ++i) {
      const btScalar d = unit[i] * impulse;
      x[i] += d;
      y[i] += d;
    }
  } else {
    for (int i = 0; i < n; ++i) {
      const btScalar d = unit[i] * impulse;
      x[i] += d;
      y[i] += d;
    }
  }
}

}  // namespace

inline btScalar CachedRowSolver::sideDeltaVelocity(const Side& s) const {
  if (s.mb) {
    const int first = firstMovingEntry(*s.mb);
    return dotInOrder(&m_data.m_jacobians[s.jac_index + first], &m_data.m_deltaVelocities[s.delta_index + first],
                      s.mb->getNumDofs() + 6 - first);
  }
  btScalar v = 0;
  if (s.body_id >= 0) {
    const btSolverBody& body = m_tmpSolverBodyPool[s.body_id];
    v += s.normal.dot(body.m_deltaLinearVelocity) + s.relpos_cross_normal.dot(body.m_deltaAngularVelocity);
  }
  return v;
}

inline void CachedRowSolver::applySideImpulse(const Side& s, btScalar impulse) {
  if (s.mb) {
    // The solver's velocity changes and the multibody's own (applyDeltaVeeMultiDof2: Bullet's
    // header defines DIRECTLY_UPDATE_VELOCITY_DURING_SOLVER_ITERATIONS, so every row updates it at
    // once; Bullet gives only a const accessor to the body's own, non-const buffer).
    const int first = firstMovingEntry(*s.mb);
    btScalar* own = const_cast<btScalar*>(s.mb->getDeltaVelocityVector());
    addScaled(&m_data.m_deltaVelocities[s.delta_index + first], own + first,
              &m_data.m_deltaVelocitiesUnitImpulse[s.jac_index + first], impulse, s.mb->getNumDofs() + 6 - first);
  } else if (s.body_id >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[s.body_id];
    body.internalApplyImpulse(s.normal * body.internalGetInvMass(), s.angular_component, impulse);
  }
}

inline btScalar CachedRowSolver::unclampedImpulse(const btMultiBodySolverConstraint& c) const {
  const btScalar a = sideDeltaVelocity(Side::a(c));
  const btScalar b = sideDeltaVelocity(Side::b(c));
  // Bullet subtracts the two sides' terms one after the other.
  btScalar impulse = c.m_rhs - btScalar(c.m_appliedImpulse) * c.m_cfm;
  impulse -= a * c.m_jacDiagABInv;
  impulse -= b * c.m_jacDiagABInv;
  return impulse;
}

inline void CachedRowSolver::applyRowImpulse(const btMultiBodySolverConstraint& c, btScalar impulse) {
  applySideImpulse(Side::a(c), impulse);
  applySideImpulse(Side::b(c), impulse);
}

btScalar CachedRowSolver::resolveRow(const btMultiBodySolverConstraint& c) {
  btScalar impulse = unclampedImpulse(c);
  const btScalar sum = btScalar(c.m_appliedImpulse) + impulse;
  if (sum < c.m_lowerLimit) {
    impulse = c.m_lowerLimit - c.m_appliedImpulse;
    c.m_appliedImpulse = c.m_lowerLimit;
  } else if (sum > c.m_upperLimit) {
    impulse = c.m_upperLimit - c.m_appliedImpulse;
    c.m_appliedImpulse = c.m_upperLimit;
  } else {
    c.m_appliedImpulse = sum;
  }
  applyRowImpulse(c, impulse);
  return impulse / c.m_jacDiagABInv;
}

btScalar CachedRowSolver::resolveConeRows(const btMultiBodySolverConstraint& a, const btMultiBodySolverConstraint& b) {
  btScalar impulse_b = unclampedImpulse(b);
  const btScalar sum_b = btScalar(b.m_appliedImpulse) + impulse_b;
  btScalar impulse_a = unclampedImpulse(a);
  const btScalar sum_a = btScalar(a.m_appliedImpulse) + impulse_a;
  // Within the friction cone: each row clipped to its share of the limit along the sum's angle.
  auto clip = [](const btMultiBodySolverConstraint& c, btScalar sum, btScalar limit, btScalar& impulse) {
    if (sum < -limit) {
      impulse = -limit - c.m_appliedImpulse;
      c.m_appliedImpulse = -limit;
    } else if (sum > limit) {
      impulse = limit - c.m_appliedImpulse;
      c.m_appliedImpulse = limit;
    } else {
      c.m_appliedImpulse = sum;
    }
  };
  const btScalar sum2 = sum_a * sum_a + sum_b * sum_b;
  if (sum2 >= a.m_lowerLimit * b.m_lowerLimit) {
    btScalar sin_angle, cos_angle;  // of the sum's angle atan2(sum_a, sum_b)
    if (exact_cone_) {
      ::sincos(std::atan2(sum_a, sum_b), &sin_angle, &cos_angle);  // as Bullet's build computes the two (one call)
    } else if (sum2 > 0) {  // the same to rounding, without the three transcendental calls
      const btScalar norm = std::sqrt(sum2);
      sin_angle = sum_a / norm;
      cos_angle = sum_b / norm;
    } else {  // atan2(0, 0) = 0
      sin_angle = 0;
      cos_angle = 1;
    }
    clip(a, sum_a, std::fabs(a.m_lowerLimit * sin_angle), impulse_a);
    clip(b, sum_b, std::fabs(b.m_lowerLimit * cos_angle), impulse_b);
  } else {
    a.m_appliedImpulse = sum_a;
    b.m_appliedImpulse = sum_b;
  }
  applyRowImpulse(a, impulse_a);
  applyRowImpulse(b, impulse_b);
  return impulse_a / a.m_jacDiagABInv + impulse_b / b.m_jacDiagABInv;
}

btScalar CachedRowSolver::resolvePushRow(PushRow& p) {
  btSolverBody& b = m_tmpSolverBodyPool[p.body];
  btScalar impulse = p.rhs - p.applied * p.cfm;
  impulse -= (p.normal.dot(b.internalGetPushVelocity()) + p.rxn.dot(b.internalGetTurnVelocity())) * p.jac;
  const btScalar sum = p.applied + impulse;
  if (sum < 0) {
    impulse = -p.applied;
    p.applied = 0;
  } else {
    p.applied = sum;
  }
  b.internalApplyPushImpulse(p.normal * b.internalGetInvMass(), p.angular, impulse);
  return p.jac > 0 ? impulse / p.jac : 0;
}

void CachedRowSolver::solveGroupCacheFriendlySplitImpulseIterations(btCollisionObject** bodies, int num_bodies,
                                                                    btPersistentManifold** manifolds, int num_manifolds,
                                                                    btTypedConstraint** constraints, int num_constraints,
                                                                    const btContactSolverInfo& info, btIDebugDraw* debug_draw) {
  if (push_rows_.empty() || !info.m_splitImpulse) {
    btMultiBodyConstraintSolver::solveGroupCacheFriendlySplitImpulseIterations(
        bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_draw);
    return;
  }
  // Bullet 3.24's loop (in its contacts' order), then the arm's push rows, each iteration.
  for (int iteration = 0; iteration < info.m_numIterations; ++iteration) {
    btScalar residual = 0;
    for (int j = 0; j < m_tmpSolverContactConstraintPool.size(); ++j) {
      const btSolverConstraint& c = m_tmpSolverContactConstraintPool[m_orderTmpConstraintPool[j]];
      const btScalar r = resolveSplitPenetrationImpulse(m_tmpSolverBodyPool[c.m_solverBodyIdA], m_tmpSolverBodyPool[c.m_solverBodyIdB], c);
      residual = btMax(residual, r * r);
    }
    for (PushRow& p : push_rows_) {
      const btScalar r = resolvePushRow(p);
      residual = btMax(residual, r * r);
    }
    if (residual <= info.m_leastSquaresResidualThreshold || iteration >= info.m_numIterations - 1) break;
  }
}

btScalar CachedRowSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                               btPersistentManifold** manifolds, int num_manifolds,
                                               btTypedConstraint** constraints, int num_constraints,
                                               const btContactSolverInfo& info, btIDebugDraw* debug_draw) {
  if (!own_iterations_)
    return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, num_bodies, manifolds, num_manifolds,
                                                             constraints, num_constraints, info, debug_draw);
  // The rigid bodies' rows: Bullet's own.
  btScalar residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_draw);

  // The multibody constraints (the joints' motors and limits), in alternating order.
  btScalar non_contact = 0;
  const int num_non_contact = m_multiBodyNonContactConstraints.size();
  for (int k = 0; k < info.m_numNonContactInnerIterations; ++k) {
    non_contact = 0;
    for (int j = 0; j < num_non_contact; ++j) {
      btMultiBodySolverConstraint& c = m_multiBodyNonContactConstraints[iteration & 1 ? j : num_non_contact - 1 - j];
      const btScalar r = resolveRow(c);
      non_contact = btMax(non_contact, r * r);
      markMoved(c);
    }
  }
  residual = btMax(residual, non_contact);

  const bool solving = iteration < info.m_numIterations;
  for (int j = 0; j < m_multiBodyNormalContactConstraints.size(); ++j) {
    btMultiBodySolverConstraint& c = m_multiBodyNormalContactConstraints[j];
    const btScalar r = solving ? resolveRow(c) : btScalar(0);
    residual = btMax(residual, r * r);
    markMoved(c);
  }
  if (!solving) return residual;

  auto normal_impulse = [&](const btMultiBodySolverConstraint& c) {
    return m_multiBodyNormalContactConstraints[c.m_frictionIndex].m_appliedImpulse;
  };
  auto limit = [](btMultiBodySolverConstraint& c, btScalar total) {
    c.m_lowerLimit = -(c.m_friction * total);
    c.m_upperLimit = c.m_friction * total;
  };
  // Rows each on its own, within their normal's impulse times their friction, while it pushes.
  auto solve_each = [&](btMultiBodyConstraintArray& rows) {
    for (int j = 0; j < rows.size(); ++j) {
      btMultiBodySolverConstraint& c = rows[j];
      const btScalar total = normal_impulse(c);
      if (!(total > btScalar(0))) continue;
      limit(c, total);
      const btScalar r = resolveRow(c);
      residual = btMax(residual, r * r);
      markMoved(c);
    }
  };
  if ((info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) && !(info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION)) {
    solve_each(m_multiBodySpinningFrictionContactConstraints);
    // Rolling (two rows a point) and sliding (two rows a point) friction, each pair in its cone.
    for (btMultiBodyConstraintArray* rows : {&m_multiBodyTorsionalFrictionContactConstraints, &m_multiBodyFrictionContactConstraints}) {
      const bool rolling = rows == &m_multiBodyTorsionalFrictionContactConstraints;
      for (int j = 0; j + 1 < rows->size(); j += 2) {
        btMultiBodySolverConstraint& a = (*rows)[j];
        btMultiBodySolverConstraint& b = (*rows)[j + 1];
        const btScalar total = normal_impulse(a);
        if ((rolling && !(total > btScalar(0))) || a.m_frictionIndex != b.m_frictionIndex) continue;
        limit(a, total);
        limit(b, total);
        const btScalar r = resolveConeRows(a, b);
        residual = btMax(residual, r * r);
        markMoved(b);
        markMoved(a);
      }
    }
  } else {
    solve_each(m_multiBodyFrictionContactConstraints);
  }
  return residual;
}

void CachedRowSolver::convertMultiBodyConstraints(const btContactSolverInfo& info) {
  for (int i = 0; i < m_tmpNumMultiBodyConstraints; i++) {
    btMultiBodyConstraint* c = m_tmpMultiBodyConstraints[i];
    m_data.m_solverBodyPool = &m_tmpSolverBodyPool;
    m_data.m_fixedBodyId = m_fixedBodyId;
    auto* motor = own_motor_rows_ ? dynamic_cast<JointMotor*>(c) : nullptr;
    if (!motor || !createMotorRows(*motor, info)) c->createConstraintRows(m_multiBodyNonContactConstraints, m_data, info);
  }
  // Warm start of the non-contact rows, as Bullet's
  if (info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING) {
    for (int i = 0; i < m_multiBodyNonContactConstraints.size(); i++) {
      btMultiBodySolverConstraint& c = m_multiBodyNonContactConstraints[i];
      c.m_appliedImpulse = c.m_orgConstraint->getAppliedImpulse(c.m_orgDofIndex) * info.m_articulatedWarmstartingFactor;
      auto warm = [&](btMultiBody* mb, int jac_index, int delta_index) {  // side A, then B
        if (!mb) return;
        btScalar* delta = &m_data.m_deltaVelocitiesUnitImpulse[jac_index];
        const btScalar impulse = c.m_appliedImpulse;
        mb->applyDeltaVeeMultiDof2(delta, impulse);
        applyDeltaVee(delta, impulse, delta_index, mb->getNumDofs() + 6);
      };
      if (c.m_appliedImpulse) {
        warm(c.m_multiBodyA, c.m_jacAindex, c.m_deltaVelAindex);
        warm(c.m_multiBodyB, c.m_jacBindex, c.m_deltaVelBindex);
      }
    }
  } else {
    for (int i = 0; i < m_multiBodyNonContactConstraints.size(); i++) m_multiBodyNonContactConstraints[i].m_appliedImpulse = 0;
  }
}

bool CachedRowSolver::createMotorRows(JointMotor& motor, const btContactSolverInfo& info) {
  btMultiBody* mb = motor.m_bodyA;
  if (!mb || motor.m_bodyB != mb || !ChainResponse::supports(*mb)) return false;
  const auto type = mb->getLink(motor.m_linkA).m_jointType;
  if (type != btMultibodyLink::eRevolute && type != btMultibodyLink::ePrismatic) return false;
  if (motor.m_numDofsFinalized != motor.m_jacSizeBoth) motor.finalizeMultiDof();
  if (motor.m_numDofsFinalized != motor.m_jacSizeBoth) return true;  // as Bullet: no row
  if (motor.m_maxAppliedImpulse == 0.f) return true;
  const int ndof = mb->getNumDofs() + 6;
  const int k = 6 + mb->getLink(motor.m_linkA).m_dofOffset;  // the motor's one Jacobian entry (finalizeMultiDof)
  const btScalar* unit = response_.unitResponse(*mb, k, m_data);
  if (!unit) return false;
  const btScalar* none = response_.zeroResponse(*mb, m_data);
  for (int row = 0; row < motor.getNumRows(); row++) {
    btMultiBodySolverConstraint& c = m_multiBodyNonContactConstraints.expandNonInitializing();
    // btMultiBodyJointMotor::createConstraintRows
    const int dof = 0;
    const btScalar position = mb->getJointPosMultiDof(motor.m_linkA)[dof];
    const btScalar velocity = mb->getJointVelMultiDof(motor.m_linkA)[dof];
    const btScalar stabilization = motor.m_erp * (motor.m_desiredPosition - position) / info.m_timeStep;
    const btScalar velocity_error = (motor.m_desiredVelocity - velocity);
    btScalar rhs = motor.m_kp * stabilization + velocity + motor.m_kd * velocity_error;
    if (rhs > motor.m_rhsClamp) rhs = motor.m_rhsClamp;
    if (rhs < -motor.m_rhsClamp) rhs = -motor.m_rhsClamp;
    // fillMultiBodyConstraint for two sides on one multibody, given Jacobians, no normals, no
    // position error, relaxation 1, not friction, desired velocity rhs, damping 1
    const btScalar* jac_a = motor.jacobianA(row);
    const btScalar* jac_b = motor.jacobianB(row);
    c.m_multiBodyA = motor.m_bodyA;
    c.m_multiBodyB = motor.m_bodyB;
    c.m_linkA = motor.m_linkA;
    c.m_linkB = motor.m_linkB;
    auto side = [&](const btScalar* jac, const btScalar* response, int& delta_index, int& jac_index) {
      allocateMultiBodySide(*mb, delta_index, jac_index);
      for (int i = 0; i < ndof; i++) m_data.m_jacobians[jac_index + i] = jac[i];
      for (int i = 0; i < ndof; i++) m_data.m_deltaVelocitiesUnitImpulse[jac_index + i] = response[i];
    };
    side(jac_a, unit, c.m_deltaVelAindex, c.m_jacAindex);
    side(jac_b, none, c.m_deltaVelBindex, c.m_jacBindex);
    const btScalar* ja = &m_data.m_jacobians[c.m_jacAindex];
    const btScalar* jb = &m_data.m_jacobians[c.m_jacBindex];
    const btScalar d = rowMass(*mb, ja, &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex]) +
                       rowMass(*mb, jb, &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacBindex]);
    const btScalar relaxation = 1.f;
    c.m_jacDiagABInv = d > SIMD_EPSILON ? relaxation / d : 0.f;
    const btScalar penetration = 0;
    btScalar rel_vel = 0.f;  // one sum over both sides, in Bullet's order
    for (int i = 0; i < ndof; ++i) rel_vel += mb->getVelocityVector()[i] * ja[i];
    for (int i = 0; i < ndof; ++i) rel_vel += mb->getVelocityVector()[i] * jb[i];
    c.m_friction = 0.f;
    c.m_appliedImpulse = 0.f;
    c.m_appliedPushImpulse = 0.f;
    const btScalar damping = 1.0;
    const btScalar velocity_error_row = (rhs - rel_vel) * damping;
    const btScalar erp = info.m_erp;
    const btScalar positional_error = -penetration * erp / info.m_timeStep;
    const btScalar penetration_impulse = positional_error * c.m_jacDiagABInv;
    const btScalar velocity_impulse = velocity_error_row * c.m_jacDiagABInv;
    c.m_rhs = penetration_impulse + velocity_impulse;
    c.m_rhsPenetration = 0.f;
    c.m_cfm = 0.f;
    c.m_lowerLimit = -motor.m_maxAppliedImpulse;
    c.m_upperLimit = motor.m_maxAppliedImpulse;
    // back in createConstraintRows
    c.m_orgConstraint = &motor;
    c.m_orgDofIndex = row;
    const btMultibodyLink& link = mb->getLink(motor.m_linkA);
    if (type == btMultibodyLink::eRevolute) {
      c.m_contactNormal1.setZero();
      c.m_contactNormal2.setZero();
      const btVector3 axis = quatRotate(link.m_cachedWorldTransform.getRotation(), link.m_axes[0].m_topVec);
      c.m_relpos1CrossNormal = axis;
      c.m_relpos2CrossNormal = -axis;
    } else {
      const btVector3 axis = quatRotate(link.m_cachedWorldTransform.getRotation(), link.m_axes[0].m_bottomVec);
      c.m_contactNormal1 = axis;
      c.m_contactNormal2 = -axis;
      c.m_relpos1CrossNormal.setZero();
      c.m_relpos2CrossNormal.setZero();
    }
  }
  return true;
}

}  // namespace feedsim::physics
