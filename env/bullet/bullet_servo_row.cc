#include "env/bullet/bullet_servo_row.h"

namespace walkopt {

// A type of its own: Bullet never serialises this row.
BulletServoRow::BulletServoRow(btRigidBody& parent, btRigidBody& child,
                               const btVector3& axis_in_child)
    : btTypedConstraint(MAX_CONSTRAINT_TYPE, parent, child), axis_in_child_(axis_in_child) {}

void BulletServoRow::Set(double kp, double kd, double error, double h, double inverse_inertia,
                         const std::array<double, 2>& bounds, bool implicit) {
  h_ = h;
  gain_ = kp * h + kd;
  on_ = implicit && gain_ > 0;
  velocity_ = gain_ > 0 ? kp * error / gain_ : 0.0;
  inverse_inertia_ = inverse_inertia;
  lo_ = bounds[0];
  hi_ = bounds[1];
  if (!on_) internalSetAppliedImpulse(0);
}

void BulletServoRow::getInfo1(btConstraintInfo1* info) {
  info->m_numConstraintRows = on_ ? 1 : 0;
  info->nub = 0;  // bounded by the motor's torque
}

void BulletServoRow::getInfo2(btConstraintInfo2* info) {
  const btVector3 a = m_rbB.getWorldTransform().getBasis() * axis_in_child_;
  for (int k = 0; k < 3; ++k) {
    info->m_J1angularAxis[k] = -a[k];
    info->m_J2angularAxis[k] = a[k];
  }
  info->m_constraintError[0] = velocity_;
  info->cfm[0] = static_cast<btScalar>(1.0 / (h_ * gain_ * inverse_inertia_));
  info->m_lowerLimit[0] = lo_ * h_;
  info->m_upperLimit[0] = hi_ * h_;
}

}  // namespace walkopt
