// The MuJoCo engine: MuJoCo's rigid-body dynamics, contact solver and semi-implicit Euler on
// the robot model (env/mujoco/mujoco_model.h), with walkopt's servo model: every step the coupled
// servo solve (SolveServoStep) gets the joints' block of MuJoCo's inverse mass matrix and the
// joints' end-of-step speeds without servo torque, and its torques go in as applied joint forces.

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "base/config_reader.h"
#include "env/mujoco/mujoco_model.h"
#include "env/physics_engine.h"
#include "env/robot_engine.h"
#include "env/servo_solver.h"

namespace walkopt {
namespace {

// MuJoCo prints its warnings to stdout by default; the engine checks its warning counters
// itself (a bad acceleration, which MuJoCo answers with a silent reset, ends the episode).
void QuietWarning(const char*) {}

mjModel* LoadModel(const std::string& xml, const std::string& source) {
  static std::mutex mutex;  // MuJoCo 2.2's XML parser is not re-entrant
  std::lock_guard<std::mutex> lock(mutex);
  mju_user_warning = QuietWarning;
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "nao.xml";
  mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!model) throw ConfigError(source + ": env.engine: MuJoCo rejects the model: " + error);
  return model;
}

class MujocoEngine : public CommandedRobotEngine {
 public:
  MujocoEngine(const EnvConfig& config, const UrdfModel& urdf)
      : CommandedRobotEngine(urdf, config),
        config_(config),
        model_(LoadModel(MujocoModelXml(model(), config), urdf.file)),
        data_(mj_makeData(model_)),
        n_(static_cast<int>(actuated().size())) {
    for (int i = 0; i < n_; ++i) {
      const int j = mj_name2id(model_, mjOBJ_JOINT, actuated()[i].c_str());
      joint_q_.push_back(model_->jnt_qposadr[j]);
      joint_u_.push_back(model_->jnt_dofadr[j]);
      const ServoJoint& s = model().servo_joints()[i];
      servo_step_.push_back({s.servo, 0, 0, s.lower, s.upper});
    }
    const int coupled = mj_name2id(model_, mjOBJ_JOINT, "RHipYawPitch");
    coupled_q_ = coupled < 0 ? -1 : model_->jnt_qposadr[coupled];
    for (int b = 0; b < static_cast<int>(body_names().size()); ++b) {
      bodies_.push_back(mj_name2id(model_, mjOBJ_BODY, body_names()[b].c_str()));
    }
    const std::vector<ModelGeometry::Sphere>& spheres = Geometry().spheres;
    geom_foot_.assign(model_->ngeom, -1);
    for (size_t i = 0; i < spheres.size(); ++i) {
      const std::string name = "sphere" + std::to_string(i);
      geom_foot_[mj_name2id(model_, mjOBJ_GEOM, name.c_str())] = spheres[i].foot;
    }
    torques_.assign(n_, 0.0);
    q_before_.assign(n_, 0.0);
    guess_ = Eigen::VectorXd::Zero(n_);
    u_free_.resize(n_);
    total_mass_ = mj_getTotalmass(model_);
    Start(std::vector<double>(n_, 0.0), 1.0);  // all joints at zero: straight legs
    zero_pose_height_ = data_->xpos[3 * bodies_[0] + 2];
  }
  ~MujocoEngine() override {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  MujocoEngine(const MujocoEngine&) = delete;
  MujocoEngine& operator=(const MujocoEngine&) = delete;

  double total_mass() const override { return total_mass_; }
  double zero_pose_torso_height() const override { return zero_pose_height_; }
  int degrees_of_freedom() const override { return model_->nv; }

  void Start(const std::vector<double>& pose, double friction_scale) override;
  void Advance(double t_end) override;

  double Now() const override { return data_->time; }
  bool StateFinite() const override {
    for (int i = 0; i < model_->nq; ++i) {
      if (!std::isfinite(data_->qpos[i])) return false;
    }
    for (int i = 0; i < model_->nv; ++i) {
      if (!std::isfinite(data_->qvel[i]) || std::abs(data_->qvel[i]) > 1e3) return false;
    }
    return true;
  }
  TorsoState Torso() const override;
  double JointQ(int i) const override { return data_->qpos[joint_q_[i]]; }
  double JointU(int i) const override { return data_->qvel[joint_u_[i]]; }
  double FootForce(int foot) const override { return foot_force_[foot]; }
  std::array<double, 7> BodyPose(int b) const override {
    const mjtNum* p = data_->xpos + 3 * bodies_[b];
    const mjtNum* q = data_->xquat + 4 * bodies_[b];
    return {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
  }
  const std::vector<double>& LastTorques() const override { return torques_; }

 private:
  void Step(bool refresh_inverse_mass);
  void UpdateFootForces();
  double LowestSolePoint() const;

  const EnvConfig& config_;
  mjModel* model_;
  mjData* data_;
  int n_;
  std::vector<int> joint_q_, joint_u_, bodies_, geom_foot_;
  int coupled_q_ = -1;  // RHipYawPitch's qpos address, when it is in the tree
  std::vector<double> torques_;
  std::vector<double> q_before_;  // the joints' angles before a step, for its work
  double foot_force_[2] = {0, 0};
  double total_mass_ = 0, zero_pose_height_ = 0;
  std::vector<ServoStepJoint> servo_step_;
  Eigen::MatrixXd joint_m_inv_;
  Eigen::VectorXd guess_, u_free_;
  std::vector<mjtNum> unit_, column_;
};

double MujocoEngine::LowestSolePoint() const {
  double lowest = 1e9;
  for (int g = 0; g < model_->ngeom; ++g) {
    if (geom_foot_[g] < 0) continue;
    const mjtNum* p = data_->geom_xpos + 3 * g;
    lowest = std::min(lowest, p[2] - model_->geom_size[3 * g] - terrain().HeightAt(p[0]));
  }
  return lowest;
}

void MujocoEngine::Start(const std::vector<double>& pose, double friction_scale) {
  mj_resetData(model_, data_);
  for (int g = 0; g < model_->ngeom; ++g) {
    model_->geom_friction[3 * g] = config_.contact.mu_static * friction_scale;
  }
  for (int i = 0; i < n_; ++i) data_->qpos[joint_q_[i]] = pose[i];
  if (coupled_q_ >= 0) {
    for (int i = 0; i < n_; ++i) {
      if (actuated()[i] == "LHipYawPitch") data_->qpos[coupled_q_] = pose[i];
    }
  }
  data_->qpos[2] = 1.0;  // free joint: x y z, then the quaternion (1 0 0 0 from the reset)
  mj_kinematics(model_, data_);
  data_->qpos[2] = 1.0 - LowestSolePoint();
  mj_forward(model_, data_);
  ResetCommands(pose);
  torques_.assign(n_, 0.0);
  guess_.setZero();  // the episode must not depend on the one before
  foot_force_[0] = foot_force_[1] = 0;
  work_meter().Reset();
}

void MujocoEngine::Advance(double t_end) {
  const double h = model_->opt.timestep;
  const int warnings = data_->warning[mjWARN_BADQACC].number;
  // The inverse mass matrix's joint block, like the Simbody stepper's, is refreshed once per
  // Advance (a control tick, or the settling).
  bool first = true;
  while (data_->time < t_end - 0.5 * h) {
    Step(first);
    first = false;
    if (data_->warning[mjWARN_BADQACC].number != warnings) {
      throw std::runtime_error("MuJoCo: bad acceleration (simulation unstable)");
    }
  }
  mj_kinematics(model_, data_);  // the poses of the new state, for observations and records
  UpdateFootForces();
}

// One MuJoCo step with the servo torques solved at the end-of-step speeds: mj_step1 (position,
// velocity, contacts), a constraint solve with no servo torque for the free speeds, the coupled
// solve, then mj_step2 (acceleration and constraint solve with the torques, and the Euler step).
void MujocoEngine::Step(bool refresh_inverse_mass) {
  const double h = model_->opt.timestep;
  mj_step1(model_, data_);
  mju_zero(data_->qfrc_applied, model_->nv);
  mju_zero(data_->xfrc_applied, 6 * model_->nbody);
  if (PushActive(data_->time)) {
    for (int k = 0; k < 3; ++k) data_->xfrc_applied[6 * bodies_[0] + k] = push()[k];
  }
  if (refresh_inverse_mass) {
    unit_.assign(model_->nv, 0.0);
    column_.assign(model_->nv, 0.0);
    joint_m_inv_.resize(n_, n_);
    for (int j = 0; j < n_; ++j) {
      unit_[joint_u_[j]] = 1.0;
      mj_solveM(model_, data_, column_.data(), unit_.data(), 1);
      unit_[joint_u_[j]] = 0.0;
      for (int i = 0; i < n_; ++i) joint_m_inv_(i, j) = column_[joint_u_[i]];
    }
  }
  mj_fwdActuation(model_, data_);
  mj_fwdAcceleration(model_, data_);
  mj_fwdConstraint(model_, data_);
  for (int i = 0; i < n_; ++i) {
    servo_step_[i].q = data_->qpos[joint_q_[i]];
    servo_step_[i].target = targets()[i];
    u_free_[i] = data_->qvel[joint_u_[i]] + h * data_->qacc[joint_u_[i]];
  }
  const ServoStepResult r = SolveServoStep(joint_m_inv_, h, u_free_, servo_step_, guess_);
  guess_ = r.torque;
  for (int i = 0; i < n_; ++i) {
    torques_[i] = r.torque[i];
    data_->qfrc_applied[joint_u_[i]] = r.torque[i] + r.stop[i];
    q_before_[i] = data_->qpos[joint_q_[i]];
  }
  mj_step2(model_, data_);
  for (int i = 0; i < n_; ++i)
    work_meter().Add(torques_[i], data_->qpos[joint_q_[i]] - q_before_[i]);
}

// The vertical force on each sole from the last step's contacts.
void MujocoEngine::UpdateFootForces() {
  foot_force_[0] = foot_force_[1] = 0;
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& contact = data_->contact[c];
    const int foot =
        geom_foot_[contact.geom1] >= 0 ? geom_foot_[contact.geom1] : geom_foot_[contact.geom2];
    if (foot < 0) continue;
    mjtNum f[6];
    mj_contactForce(model_, data_, c, f);
    // Contact frame rows: normal, then the two tangents (ground frame).
    const double fz = f[0] * contact.frame[2] + f[1] * contact.frame[5] + f[2] * contact.frame[8];
    foot_force_[foot] += std::abs(fz);
  }
}

TorsoState MujocoEngine::Torso() const {
  TorsoState t;
  const int b = bodies_[0];
  const mjtNum* R = data_->xmat + 9 * b;  // body to ground, row-major
  const mjtNum* w = data_->qvel + 3;      // free joint: angular speed in the body frame
  for (int i = 0; i < 3; ++i) {
    t.position[i] = data_->xpos[3 * b + i];
    t.velocity[i] = data_->qvel[i];
    t.angular[i] = R[3 * i] * w[0] + R[3 * i + 1] * w[1] + R[3 * i + 2] * w[2];
  }
  for (int i = 0; i < 4; ++i) t.quaternion[i] = data_->xquat[4 * b + i];
  return t;
}

}  // namespace

std::unique_ptr<PhysicsEngine> MakeMujocoEngine(const EnvConfig& config, const UrdfModel& urdf) {
  return std::make_unique<MujocoEngine>(config, urdf);
}

}  // namespace walkopt
