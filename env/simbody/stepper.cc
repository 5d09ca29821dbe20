#include "env/simbody/stepper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace walkopt {

namespace {

std::unique_ptr<SimTK::Integrator> MakeIntegrator(const IntegratorSettings& s,
                                                  SimTK::MultibodySystem& system) {
  std::unique_ptr<SimTK::Integrator> integ;
  if (s.method == "semi_explicit_euler") {
    integ = std::make_unique<SimTK::SemiExplicitEulerIntegrator>(system, s.step);
  } else if (s.method == "semi_explicit_euler2") {
    integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
  } else if (s.method == "explicit_euler") {
    integ = std::make_unique<SimTK::ExplicitEulerIntegrator>(system);
  } else if (s.method == "rk2") {
    integ = std::make_unique<SimTK::RungeKutta2Integrator>(system);
  } else if (s.method == "rk3") {
    integ = std::make_unique<SimTK::RungeKutta3Integrator>(system);
  } else {
    integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  }
  integ->setFixedStepSize(s.step);
  integ->setAllowInterpolation(false);
  integ->setProjectInterpolatedStates(false);
  integ->setReturnEveryInternalStep(false);
  return integ;
}

}  // namespace

Stepper::Stepper(const EnvConfig& config, NaoSystem& nao, ServoWorkMeter& work)
    : config_(config), nao_(nao), work_(work) {
  own_stepper_ = config_.integrator.method == "semi_implicit_euler";
  if (!own_stepper_) integ_ = MakeIntegrator(config_.integrator, nao_.system());
  has_constraints_ = nao_.matter().getNumConstraints() > 0;
  n_ = nao_.actuated_count();
  coupled_ = own_stepper_ && config_.servo_solve == ServoSolve::kCoupled;
  servo_guess_ = Eigen::VectorXd::Zero(n_);
  zero_torques_.assign(n_, 0.0);
}

void Stepper::Initialize(const SimTK::State& state) {
  nao_.contact().ResetAnchors();
  servo_guess_.setZero();  // the episode must not depend on the one before
  work_.Reset();
  if (own_stepper_) {
    state_ = state;
    nao_.system().realize(state_, SimTK::Stage::Position);
    UpdateJointInertias();
    nao_.contact().UpdateAnchors(state_);
  } else {
    integ_->initialize(state);
  }
}

// Effective inertia of each joint with every other joint free, 1 / (M^-1)_ii, for the implicit
// servo and stop law. (M_ii, the inertia with the others locked, overestimates it and leaves the
// feet under-damped.) It changes with the pose, so it is refreshed every control tick; an
// 18 x 18 inverse per 25 ms costs little.
void Stepper::UpdateJointInertias() {
  nao_.system().realize(state_, SimTK::Stage::Position);
  nao_.matter().calcMInv(state_, m_inv_);
  joint_inertia_.resize(n_);
  joint_u_.resize(n_);
  joint_q_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    const auto& b = nao_.matter().getMobilizedBody(nao_.actuated_body(i));
    joint_u_[i] = b.getFirstUIndex(state_);
    joint_q_[i] = b.getFirstQIndex(state_);
    joint_inertia_[i] = 1.0 / m_inv_(joint_u_[i], joint_u_[i]);
  }
  if (coupled_) {
    joint_m_inv_.resize(n_, n_);
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < n_; ++j) joint_m_inv_(i, j) = m_inv_(joint_u_[i], joint_u_[j]);
    }
  }
  nao_.servos().set_implicit(config_.integrator.step, joint_inertia_);
}

// Simbody's integrators must drop cached dynamics when the targets change.
void Stepper::TargetsChanged() {
  if (own_stepper_) {
    UpdateJointInertias();
    state_.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
  } else {
    integ_->reinitialize(SimTK::Stage::Dynamics, false);
  }
}

void Stepper::Advance(double t_end) {
  if (own_stepper_) {
    StepOwn(t_end);
    return;
  }
  // Simbody's integrators evaluate the servo torque at several stages of a step: their work
  // is sampled once per Advance (a control tick), the last torque times the tick's turn.
  const std::vector<double> q_before = ActuatedQ();
  // stepTo() returns early at the start of a continuous interval (after (re)initialize).
  int guard = 0;
  while (integ_->getTime() < t_end - 1e-12) {
    const auto status = integ_->stepTo(t_end);
    if (status == SimTK::Integrator::EndOfSimulation || ++guard > 1000000) {
      throw std::runtime_error("integrator stopped: " +
                               integ_->getTerminationReasonString(integ_->getTerminationReason()));
    }
  }
  AddWork(q_before);
}

std::vector<double> Stepper::ActuatedQ() const {
  std::vector<double> q(n_);
  for (int i = 0; i < n_; ++i) {
    q[i] = nao_.matter()
               .getMobilizedBody(nao_.actuated_body(i))
               .getOneQ(state(), SimTK::MobilizerQIndex(0));
  }
  return q;
}

void Stepper::AddWork(const std::vector<double>& q_before) {
  const std::vector<double>& torques = nao_.servos().last_torques();
  const std::vector<double> q = ActuatedQ();
  for (int i = 0; i < n_; ++i) work_.Add(torques[i], q[i] - q_before[i]);
}

// Semi-implicit (symplectic) Euler with one realization per step: u += h udot(q, u),
// q += h N(q) u_new. Contact anchors move after each completed step.
void Stepper::StepOwn(double t_end) {
  const SimTK::MultibodySystem& system = nao_.system();
  const SimTK::SimbodyMatterSubsystem& matter = nao_.matter();
  const double h = config_.integrator.step;
  if (quat_ < 0) quat_ = nao_.torso().getFirstQIndex(state_);
  SimTK::Vector qdot;
  while (state_.getTime() < t_end - 1e-9) {
    const double dt = std::min(h, t_end - state_.getTime());
    if (coupled_) {
      nao_.servos().set_applied_torques(zero_torques_, zero_torques_);
      state_.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    }
    system.realize(state_, SimTK::Stage::Acceleration);
    SimTK::Vector udot = state_.getUDot();
    if (coupled_) AddCoupledServoTorques(dt, udot);
    state_.updU() += dt * udot;
    matter.multiplyByN(state_, false, state_.getU(), qdot);
    const std::vector<double>& torques = nao_.servos().last_torques();
    for (int i = 0; i < n_; ++i) work_.Add(torques[i], dt * qdot[joint_q_[i]]);
    state_.updQ() += dt * qdot;
    state_.setTime(state_.getTime() + dt);
    // The torso quaternion is the only one; Simbody's normalizeQuaternions() costs a sixth of a
    // step, this costs nothing.
    SimTK::Vector& q = state_.updQ();
    const double norm = std::sqrt(q[quat_] * q[quat_] + q[quat_ + 1] * q[quat_ + 1] +
                                  q[quat_ + 2] * q[quat_ + 2] + q[quat_ + 3] * q[quat_ + 3]);
    for (int k = 0; k < 4; ++k) q[quat_ + k] /= norm;
    if (has_constraints_) system.project(state_, 1e-6);
    system.realize(state_, SimTK::Stage::Position);
    nao_.contact().UpdateAnchors(state_);
  }
}

// servo_solve = coupled: `udot` was realized with no servo torque; find the torques at the
// end-of-step speeds (SolveServoStep) and add their accelerations.
void Stepper::AddCoupledServoTorques(double dt, SimTK::Vector& udot) {
  const std::vector<ServoForce::Joint>& joints = nao_.servos().joints();
  if (servo_step_.empty()) {  // the constant part: settings and limits
    servo_step_.resize(n_);
    for (int i = 0; i < n_; ++i) {
      servo_step_[i].servo = joints[i].servo;
      servo_step_[i].lower = joints[i].lower;
      servo_step_[i].upper = joints[i].upper;
    }
    u_free_.resize(n_);
  }
  const std::vector<double>& targets = nao_.servos().targets();
  for (int i = 0; i < n_; ++i) {
    servo_step_[i].q = state_.getQ()[joint_q_[i]];
    servo_step_[i].target = targets[i];
    u_free_[i] = state_.getU()[joint_u_[i]] + dt * udot[joint_u_[i]];
  }
  const ServoStepResult r = SolveServoStep(joint_m_inv_, dt, u_free_, servo_step_, servo_guess_);
  servo_guess_ = r.torque;
  nao_.servos().set_applied_torques(std::vector<double>(r.torque.begin(), r.torque.end()),
                                    std::vector<double>(r.stop.begin(), r.stop.end()));
  if (has_constraints_) {  // the constraint forces change with the torques: realize again
    state_.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    nao_.system().realize(state_, SimTK::Stage::Acceleration);
    udot = state_.getUDot();
    return;
  }
  // Accelerations are linear in the applied forces: add M^-1 tau (O(n), no realization).
  SimTK::Vector f(state_.getNU(), 0.0), du;
  for (int i = 0; i < n_; ++i) f[joint_u_[i]] = r.torque[i] + r.stop[i];
  nao_.matter().multiplyByMInv(state_, f, du);
  udot += du;
}

}  // namespace walkopt
