#ifndef WALKOPT_ENV_SIMBODY_STEPPER_H_
#define WALKOPT_ENV_SIMBODY_STEPPER_H_

// The Simbody engine: advances the NAO's Simbody system in time, with walkopt's own
// semi-implicit Euler (EnvConfig integrator "semi_implicit_euler") or one of Simbody's
// integrators, and with the servo torques solved per joint or coupled (EnvConfig::servo_solve).

#include <SimTKsimbody.h>

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "env/env_config.h"
#include "env/servo_solver.h"
#include "env/servo_work.h"
#include "env/simbody/nao_system.h"

namespace walkopt {

class Stepper {
 public:
  // `work` meters the servos' work of every step (Initialize resets it).
  Stepper(const EnvConfig& config, NaoSystem& nao, ServoWorkMeter& work);

  // Starts an episode from `state` (posed, not yet realized).
  void Initialize(const SimTK::State& state);
  // The servo targets changed (they live outside the State): refresh what depends on them.
  void TargetsChanged();
  // Steps to time t_end; throws std::runtime_error if Simbody's integrator gives up.
  void Advance(double t_end);

  const SimTK::State& state() const { return own_stepper_ ? state_ : integ_->getState(); }

 private:
  void UpdateJointInertias();
  void StepOwn(double t_end);
  void AddCoupledServoTorques(double dt, SimTK::Vector& udot);
  std::vector<double> ActuatedQ() const;
  void AddWork(const std::vector<double>& q_before);

  const EnvConfig& config_;
  NaoSystem& nao_;
  ServoWorkMeter& work_;
  std::unique_ptr<SimTK::Integrator> integ_;
  SimTK::State state_;
  bool own_stepper_ = true;
  bool has_constraints_ = false;
  bool coupled_ = false;  // EnvConfig::servo_solve == coupled
  int n_ = 0;
  int quat_ = -1;  // index of the torso quaternion in Q
  std::vector<double> joint_inertia_;
  std::vector<int> joint_u_;  // each actuated joint's index in U
  std::vector<int> joint_q_;  // ... and in Q
  SimTK::Matrix m_inv_;
  Eigen::MatrixXd joint_m_inv_;  // the actuated joints' block of M^-1, refreshed per tick
  Eigen::VectorXd servo_guess_;  // last step's servo torques
  std::vector<double> zero_torques_;
  std::vector<ServoStepJoint> servo_step_;  // the solve's inputs, reused step to step
  Eigen::VectorXd u_free_;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_SIMBODY_STEPPER_H_
