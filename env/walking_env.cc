#include "env/walking_env.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <random>
#include <stdexcept>
#include <string>

#include "env/nao_system.h"
#include "env/servo_solver.h"
#include "env/urdf_model.h"

namespace walkopt {

using SimTK::Vec3;

double PaperScore(int ticks, double dx, double dy) {
  const double distance = std::sqrt(dx * dx + dy * dy);
  return 1.0 + 15.0 * ticks / 600.0 + 10.0 * distance + 20.0 * std::max(dx, 0.0);
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// Seeded noise source for the perturbation model. Box-Muller on raw 64-bit draws: portable
// across standard libraries, unlike std::normal_distribution.
class NoiseSource {
 public:
  explicit NoiseSource(uint64_t seed) : engine_(seed) {}
  double Normal() {
    double u1 = Uniform();
    while (u1 <= 0) u1 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * Uniform());
  }

 private:
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 engine_;
};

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

class WalkingEnv::Impl {
 public:
  explicit Impl(const EnvConfig& config)
      : config_(config), urdf_(LoadUrdf(config.ResolvedUrdf())), nao_(urdf_, config_) {
    own_stepper_ = config_.integrator.method == "semi_implicit_euler";
    if (!own_stepper_) integ_ = MakeIntegrator(config_.integrator, nao_.system());
    has_constraints_ = nao_.matter().getNumConstraints() > 0;
    n_ = static_cast<int>(nao_.actuated().size());
    coupled_ = own_stepper_ && config_.servo_solve == ServoSolve::kCoupled;
    servo_guess_ = Eigen::VectorXd::Zero(n_);
    zero_torques_.assign(n_, 0.0);
  }

  std::vector<double> Reset(uint64_t seed, const std::vector<double>& start_pose) {
    NoiseSource noise(seed);
    noise_ = std::make_unique<NoiseSource>(seed ^ 0x5bd1e995u);
    const NoiseSettings& ns = config_.noise;
    std::vector<double> pose = nao_.initial_angles();
    if (!start_pose.empty()) {
      if (static_cast<int>(start_pose.size()) != n_) {
        throw std::invalid_argument("Reset: pose has " + std::to_string(start_pose.size()) +
                                    " angles, the robot " + std::to_string(n_) + " joints");
      }
      for (int i = 0; i < n_; ++i) {
        pose[i] = std::isfinite(start_pose[i])
                      ? std::clamp(start_pose[i], nao_.lower()[i], nao_.upper()[i])
                      : pose[i];
      }
    }
    if (ns.initial_joint_stddev > 0) {
      for (int i = 0; i < n_; ++i) {
        pose[i] = std::clamp(pose[i] + ns.initial_joint_stddev * noise.Normal(), nao_.lower()[i],
                             nao_.upper()[i]);
      }
    }
    nao_.contact().set_friction_scale(
        ns.friction_rel_stddev > 0 ? std::max(0.1, 1.0 + ns.friction_rel_stddev * noise.Normal())
                                   : 1.0);
    nao_.push().set(Vec3(0), -1);
    SimTK::State state = nao_.system().getDefaultState();
    nao_.Pose(state, pose);
    nao_.servos().set_targets(pose);
    info_ = {};
    done_ = false;
    torso_.clear();
    bodies_.clear();
    try {
      Initialize(state);
      if (config_.episode.settle_time > 0) Advance(config_.episode.settle_time);
    } catch (const std::exception& e) {
      if (std::getenv("WALKOPT_DEBUG")) std::fprintf(stderr, "reset: %s\n", e.what());
      return BlowUp();
    }
    t0_ = Now();
    const Vec3 p = TorsoP();
    x0_ = p[0];
    y0_ = p[1];
    z_max_ = p[2];
    x_best_ = p[0];
    dx_ = dy_ = 0;
    Record();
    return Observation();
  }

  StepResult Step(const std::vector<double>& targets) {
    StepResult r;
    if (done_) {
      r.observation = Observation();
      r.terminated = info_.fell;
      r.truncated = !info_.fell;
      r.info = info_;
      return r;
    }
    const double before = PaperScore(info_.ticks, dx_, dy_);
    std::vector<double> clamped(n_);
    const double target_noise = config_.noise.target_stddev;
    for (int i = 0; i < n_; ++i) {
      double t = i < static_cast<int>(targets.size()) && std::isfinite(targets[i])
                     ? targets[i]
                     : nao_.servos().targets()[i];
      if (target_noise > 0) t += target_noise * noise_->Normal();
      clamped[i] = std::clamp(t, nao_.lower()[i], nao_.upper()[i]);
    }
    nao_.servos().set_targets(clamped);
    const double tick = config_.episode.control_tick;
    const double t_next = t0_ + (info_.ticks + 1) * tick;
    if (config_.noise.push_stddev > 0) {
      nao_.push().set(Vec3(config_.noise.push_stddev * noise_->Normal(),
                           config_.noise.push_stddev * noise_->Normal(), 0),
                      t_next);
    }
    bool ok = true;
    try {
      TargetsChanged();
      Advance(t_next);
    } catch (const std::exception& e) {
      if (std::getenv("WALKOPT_DEBUG")) std::fprintf(stderr, "step: %s\n", e.what());
      ok = false;
    }
    if (!ok || !Finite()) {
      BlowUp();
    } else {
      info_.ticks += 1;
      const Vec3 p = TorsoP();
      dx_ = p[0] - x0_;
      dy_ = p[1] - y0_;
      z_max_ = std::max(z_max_, p[2]);
      x_best_ = std::max(x_best_, p[0]);
      Record();
      const EpisodeSettings& e = config_.episode;
      if (p[2] < z_max_ - e.fall_drop) {
        End(true, "fall");
      } else if (nao_.terrain().is_ramp() && std::abs(dy_) > e.ramp_max_drift) {
        End(true, "ramp_drift");
      } else if (nao_.terrain().is_ramp() && p[0] > nao_.terrain().ramp_start_x() &&
                 p[0] < x_best_ - e.ramp_backwards) {
        End(true, "ramp_backwards");
      } else if (e.max_distance > 0 && std::hypot(dx_, dy_) >= e.max_distance) {
        End(false, "max_distance");
      } else if (e.time_limit > 0 && info_.ticks * tick >= e.time_limit - 1e-9) {
        End(false, "time_limit");
      }
    }
    info_.time = info_.ticks * tick;
    r.observation = Observation();
    r.reward = PaperScore(info_.ticks, dx_, dy_) - before;
    r.terminated = done_ && (info_.fell);
    r.truncated = done_ && !info_.fell;
    r.info = info_;
    return r;
  }

  const SimTK::State& State() const { return own_stepper_ ? state_ : State(); }
  double Now() const { return State().getTime(); }

  void Initialize(const SimTK::State& state) {
    nao_.contact().ResetAnchors();
    servo_guess_.setZero();  // the episode must not depend on the one before
    if (own_stepper_) {
      state_ = state;
      nao_.system().realize(state_, SimTK::Stage::Position);
      UpdateJointInertias();
      nao_.contact().UpdateAnchors(state_);
    } else {
      integ_->initialize(state);
    }
  }

  // Effective inertia of each joint with every other joint free, 1 / (M^-1)_ii, for the
  // implicit servo and stop law. (M_ii, the inertia with the others locked, overestimates it
  // and leaves the feet under-damped.) It changes with the pose, so it is refreshed every
  // control tick; an 18 x 18 inverse per 25 ms costs little.
  void UpdateJointInertias() {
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

  // Targets live outside the State: Simbody's integrators must drop cached dynamics.
  void TargetsChanged() {
    if (own_stepper_) {
      UpdateJointInertias();
      state_.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    } else {
      integ_->reinitialize(SimTK::Stage::Dynamics, false);
    }
  }

  void Advance(double t_end) {
    if (own_stepper_) {
      StepOwn(t_end);
      return;
    }
    // stepTo() returns early at the start of a continuous interval (after (re)initialize).
    int guard = 0;
    while (integ_->getTime() < t_end - 1e-12) {
      const auto status = integ_->stepTo(t_end);
      if (status == SimTK::Integrator::EndOfSimulation || ++guard > 1000000) {
        throw std::runtime_error("integrator stopped: " + integ_->getTerminationReasonString(
                                                              integ_->getTerminationReason()));
      }
    }
  }

  // Semi-implicit (symplectic) Euler with one realization per step: u += h udot(q, u),
  // q += h N(q) u_new. Contact anchors move after each completed step.
  void StepOwn(double t_end) {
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
      state_.updQ() += dt * qdot;
      state_.setTime(state_.getTime() + dt);
      // The torso quaternion is the only one; Simbody's normalizeQuaternions() costs a sixth
      // of a step, this costs nothing.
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
  void AddCoupledServoTorques(double dt, SimTK::Vector& udot) {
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

  std::vector<double> Observation() const {
    if (info_.blew_up) return std::vector<double>(13 + 2 * n_ + 2, 0.0);
    std::vector<double> o;
    o.reserve(13 + 2 * n_ + 2);
    const SimTK::State& s = State();
    nao_.system().realize(s, SimTK::Stage::Velocity);
    const SimTK::Transform& X = nao_.torso().getBodyTransform(s);
    const SimTK::Quaternion q = X.R().convertRotationToQuaternion();
    const SimTK::SpatialVec& v = nao_.torso().getBodyVelocity(s);
    for (int i = 0; i < 3; ++i) o.push_back(X.p()[i]);
    for (int i = 0; i < 4; ++i) o.push_back(q[i]);
    for (int i = 0; i < 3; ++i) o.push_back(v[1][i]);
    for (int i = 0; i < 3; ++i) o.push_back(v[0][i]);
    for (int i = 0; i < n_; ++i) o.push_back(JointQ(s, i));
    for (int i = 0; i < n_; ++i) {
      o.push_back(nao_.matter().getMobilizedBody(nao_.actuated_body(i))
                      .getOneU(s, SimTK::MobilizerUIndex(0)));
    }
    o.push_back(nao_.contact().foot_force(0));
    o.push_back(nao_.contact().foot_force(1));
    return o;
  }

  double JointQ(const SimTK::State& s, int i) const {
    return nao_.matter().getMobilizedBody(nao_.actuated_body(i))
        .getOneQ(s, SimTK::MobilizerQIndex(0));
  }

  Vec3 TorsoP() const {
    const SimTK::State& s = State();
    nao_.system().realize(s, SimTK::Stage::Position);
    return nao_.torso().getBodyOriginLocation(s);
  }

  bool Finite() const {
    const SimTK::State& s = State();
    // Raw numbers first: realizing a non-finite state throws inside Simbody.
    for (int i = 0; i < s.getNQ(); ++i) {
      if (!std::isfinite(s.getQ()[i])) return false;
    }
    for (int i = 0; i < s.getNU(); ++i) {
      // Runaway energy: no NAO joint or body moves at 1000 rad/s or m/s.
      if (!std::isfinite(s.getU()[i]) || std::abs(s.getU()[i]) > 1e3) return false;
    }
    try {
      const Vec3 p = TorsoP();
      if (!(p[2] > -1.0 && p[2] < 10.0)) return false;
      // Runaway energy: a NAO's torso never moves at 5 m/s (a fall from standing height lands
      // at ~2.5 m/s); faster means the contact or a stop has thrown the robot, not a gait.
      nao_.system().realize(s, SimTK::Stage::Velocity);
      return nao_.torso().getBodyOriginVelocity(s).norm() < 5.0;
    } catch (const std::exception&) {
      return false;
    }
  }

  std::vector<double> BlowUp() {
    info_.blew_up = true;
    End(true, "blow_up");
    return std::vector<double>(13 + 2 * n_ + 2, 0.0);
  }

  void End(bool fell, const char* reason) {
    done_ = true;
    info_.fell = fell;
    info_.end_reason = reason;
  }

  void Record() {
    if (info_.blew_up) return;
    const Vec3 p = TorsoP();
    torso_.push_back({info_.ticks * config_.episode.control_tick, p[0], p[1], p[2]});
    if (!record_bodies_) return;
    const SimTK::State& s = State();
    BodyPoses poses;
    poses.t = info_.ticks * config_.episode.control_tick;
    for (SimTK::MobilizedBodyIndex b(1); b < nao_.matter().getNumBodies(); ++b) {
      const SimTK::Transform& X = nao_.matter().getMobilizedBody(b).getBodyTransform(s);
      const SimTK::Quaternion q = X.R().convertRotationToQuaternion();
      poses.poses.push_back({X.p()[0], X.p()[1], X.p()[2], q[0], q[1], q[2], q[3]});
    }
    bodies_.push_back(std::move(poses));
  }

  EnvConfig config_;
  UrdfModel urdf_;
  NaoSystem nao_;
  std::unique_ptr<SimTK::Integrator> integ_;
  SimTK::State state_;
  bool own_stepper_ = true;
  bool has_constraints_ = false;
  int quat_ = -1;  // index of the torso quaternion in Q
  std::vector<double> joint_inertia_;
  std::vector<int> joint_u_;  // each actuated joint's index in U
  std::vector<int> joint_q_;  // ... and in Q
  SimTK::Matrix m_inv_;
  bool coupled_ = false;          // EnvConfig::servo_solve == coupled
  Eigen::MatrixXd joint_m_inv_;   // the actuated joints' block of M^-1, refreshed per tick
  Eigen::VectorXd servo_guess_;   // last step's servo torques
  std::vector<double> zero_torques_;
  std::vector<ServoStepJoint> servo_step_;  // the solve's inputs, reused step to step
  Eigen::VectorXd u_free_;
  std::unique_ptr<NoiseSource> noise_;
  int n_ = 0;
  StepResult::Info info_;
  bool done_ = true;
  double t0_ = 0, x0_ = 0, y0_ = 0, z_max_ = 0, x_best_ = 0, dx_ = 0, dy_ = 0;
  bool record_bodies_ = false;
  std::vector<TorsoSample> torso_;
  std::vector<BodyPoses> bodies_;
};

WalkingEnv::WalkingEnv(const EnvConfig& config) : impl_(std::make_unique<Impl>(config)) {}
WalkingEnv::~WalkingEnv() = default;

const EnvConfig& WalkingEnv::config() const { return impl_->config_; }
const std::vector<std::string>& WalkingEnv::ActuatedJoints() const {
  return impl_->nao_.actuated();
}
const std::vector<double>& WalkingEnv::LowerLimits() const { return impl_->nao_.lower(); }
const std::vector<double>& WalkingEnv::UpperLimits() const { return impl_->nao_.upper(); }
int WalkingEnv::ObservationSize() const { return 13 + 2 * impl_->n_ + 2; }
std::vector<double> WalkingEnv::Reset(uint64_t seed, const std::vector<double>& pose) {
  return impl_->Reset(seed, pose);
}
StepResult WalkingEnv::Step(const std::vector<double>& targets) { return impl_->Step(targets); }
double WalkingEnv::Score() const {
  return PaperScore(impl_->info_.ticks, impl_->dx_, impl_->dy_);
}
bool WalkingEnv::done() const { return impl_->done_; }
double WalkingEnv::time() const { return impl_->info_.ticks * impl_->config_.episode.control_tick; }
int WalkingEnv::ticks() const { return impl_->info_.ticks; }
double WalkingEnv::dx() const { return impl_->dx_; }
double WalkingEnv::dy() const { return impl_->dy_; }
const StepResult::Info& WalkingEnv::info() const { return impl_->info_; }
void WalkingEnv::set_record_bodies(bool on) { impl_->record_bodies_ = on; }
const std::vector<TorsoSample>& WalkingEnv::torso_trajectory() const { return impl_->torso_; }
const std::vector<BodyPoses>& WalkingEnv::body_trajectory() const { return impl_->bodies_; }

ModelFacts WalkingEnv::Facts() {
  ModelFacts f;
  f.total_mass_kg = impl_->nao_.total_mass();
  f.urdf_links = static_cast<int>(impl_->urdf_.links.size());
  f.simulated_bodies = impl_->nao_.body_count();
  f.degrees_of_freedom = impl_->nao_.system().getDefaultState().getNU();
  f.actuated_joints = impl_->nao_.actuated();
  f.body_names = impl_->nao_.body_names();
  f.zero_pose_torso_height_m = impl_->nao_.zero_pose_torso_height();
  Reset(0);
  f.stand_torso_height_m = TorsoPosition()[2];
  return f;
}

std::vector<double> WalkingEnv::JointAngles() const {
  std::vector<double> q;
  for (int i = 0; i < impl_->n_; ++i) q.push_back(impl_->JointQ(impl_->State(), i));
  return q;
}

std::vector<double> WalkingEnv::JointTorques() const {
  return impl_->nao_.servos().last_torques();
}

std::array<double, 3> WalkingEnv::TorsoPosition() const {
  if (impl_->info_.blew_up) {
    if (impl_->torso_.empty()) return {0, 0, 0};
    const TorsoSample& last = impl_->torso_.back();
    return {last.x, last.y, last.z};
  }
  const Vec3 p = impl_->TorsoP();
  return {p[0], p[1], p[2]};
}

void WalkingEnv::ApplyTorsoPush(const std::array<double, 3>& f, double duration_s) {
  impl_->nao_.push().set(Vec3(f[0], f[1], f[2]), impl_->Now() + duration_s);
}

double WalkingEnv::SimulatedSeconds() const { return impl_->Now(); }

}  // namespace walkopt
