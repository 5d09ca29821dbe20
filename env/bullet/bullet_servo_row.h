#ifndef WALKOPT_ENV_BULLET_BULLET_SERVO_ROW_H_
#define WALKOPT_ENV_BULLET_BULLET_SERVO_ROW_H_

// Internal to env/bullet: a position servo's PD law as one implicit constraint row that Bullet's
// solver resolves with the contacts and the hinges.

#include <btBulletDynamicsCommon.h>

#include <array>

namespace walkopt {

// The implicit PD law at the END-of-step joint speed u': tau = kp (target - q - h u') - kd u',
// bounded by [lo, hi]. As a velocity row: tau = K (v - u') with K = kp h + kd and
// v = kp (target - q) / K. Bullet's sequential impulses give a row with constraint-force mixing
// m the relation J v' = v - m lambda J M^-1 J^T, so m = 1 / (h K J M^-1 J^T); its Gauss-Seidel
// sweep converges only for m < 1, a servo stiff against its two bodies' inertia over the step.
class BulletServoRow : public btTypedConstraint {
 public:
  // `axis_in_child`: the joint axis in the child's (body B's) inertia frame, the model's
  // positive sense.
  BulletServoRow(btRigidBody& parent, btRigidBody& child, const btVector3& axis_in_child);

  // The law for the next step (kp N m/rad, kd N m s/rad, error target - q rad, step h s, the
  // joint's inverse inertia between its two bodies 1/(kg m^2), torque bounds {lo <= 0 <= hi}
  // N m), solved by the row when `implicit`, else off.
  void Set(double kp, double kd, double error, double h, double inverse_inertia,
           const std::array<double, 2>& bounds, bool implicit);
  double Torque() const { return h_ > 0 ? getAppliedImpulse() / h_ : 0.0; }  // N m, last solve

  void getInfo1(btConstraintInfo1* info) override;
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0; }

 private:
  btVector3 axis_in_child_;
  bool on_ = false;
  double gain_ = 0;      // K
  double velocity_ = 0;  // v
  double h_ = 0;
  double inverse_inertia_ = 0;
  double lo_ = 0, hi_ = 0;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_BULLET_BULLET_SERVO_ROW_H_
