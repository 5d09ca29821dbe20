#ifndef WALKOPT_ENV_SERVO_SOLVER_H_
#define WALKOPT_ENV_SERVO_SOLVER_H_

// Internal to env/: the coupled implicit servo step (EnvConfig::servo_solve = coupled).

#include <Eigen/Dense>
#include <vector>

#include "env/env_config.h"

namespace walkopt {

// One joint's servo inputs for a step: the PD law aims at `target` from angle `q`; past
// `lower` / `upper` the joint's mechanical stop pushes back.
struct ServoStepJoint {
  ServoSettings servo;
  double q = 0;
  double target = 0;
  double lower = -1e300;
  double upper = 1e300;
};

// The mechanical stop's torque beyond a joint limit, for end-of-step speed u: c + d u (both 0
// within the limits). A stiff spring-damper (50x the servo's kp), taken at the end-of-step
// position like the PD; with servo_solve diagonal, ServoForce applies the same law per joint.
struct StopLaw {
  double c = 0;
  double d = 0;
};
StopLaw JointStop(const ServoSettings& servo, double q, double lower, double upper, double h);

struct ServoStepResult {
  Eigen::VectorXd torque;  // N m per joint: the motor's
  Eigen::VectorXd stop;    // N m per joint: the mechanical stop's
  int iterations = 0;      // Newton passes (1 = the first guess's pieces held)
  bool converged = false;  // false: the pieces still changed after the last pass
};

// Servo torques for one semi-implicit Euler step of length h, each a function of its joint's
// END-of-step speed u: the implicit PD law kp (target - q - h u) - kd u, bounded by the
// motor's torque-speed line at u (ServoSettings::line). The end-of-step speeds depend on all
// torques through the joints' block of the inverse mass matrix A:
//   u = u_free + h A tau,  tau = g(u),
// where u_free is each joint's end-of-step speed with no servo or stop torque (gravity,
// contact, pushes) and tau includes the stops (JointStop): a stop is as stiff as a servo and
// as coupled. g is piecewise linear and non-increasing, so u minimises a strictly convex
// function; Newton on the pieces with an exact line search finds it in 1-2 passes a step in
// the crouch test (3 on random stiff problems). `guess` (last step's torques) starts it. Taking the
// line at the end-of-step speed is what keeps a saturated light joint from chattering.
ServoStepResult SolveServoStep(const Eigen::MatrixXd& A, double h, const Eigen::VectorXd& u_free,
                               const std::vector<ServoStepJoint>& joints,
                               const Eigen::VectorXd& guess);

}  // namespace walkopt

#endif  // WALKOPT_ENV_SERVO_SOLVER_H_
