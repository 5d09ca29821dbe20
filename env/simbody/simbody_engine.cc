// The reference engine: the robot model as a Simbody multibody system with walkopt's sphere
// contact and servo forces (NaoSystem), advanced by its Stepper.

#include <cmath>
#include <stdexcept>
#include <string>

#include "env/physics_engine.h"
#include "env/robot_engine.h"
#include "env/simbody/nao_system.h"
#include "env/simbody/simbody_library.h"
#include "env/simbody/stepper.h"

namespace walkopt {
namespace {

using SimTK::Vec3;

class SimbodyEngine : public RobotEngine {
 public:
  SimbodyEngine(const EnvConfig& config, const UrdfModel& urdf)
      : RobotEngine(urdf, config),
        nao_(model(), terrain(), config),
        stepper_(config, nao_, work_meter()) {}

  double total_mass() const override { return model().total_mass(); }
  double zero_pose_torso_height() const override { return nao().zero_pose_torso_height(); }
  int degrees_of_freedom() const override { return nao().system().getDefaultState().getNU(); }

  void Start(const std::vector<double>& pose, double friction_scale) override {
    nao().contact().set_friction_scale(friction_scale);
    nao().push().set(Vec3(0), -1);
    SimTK::State state = nao().system().getDefaultState();
    nao().Pose(state, pose);
    nao().servos().set_targets(pose);
    stepper_.Initialize(state);
  }
  void SetTargets(const std::vector<double>& targets) override {
    nao().servos().set_targets(targets);
    stepper_.TargetsChanged();
  }
  const std::vector<double>& targets() const override { return nao().servos().targets(); }
  void SetPush(const std::array<double, 3>& f, double until) override {
    nao().push().set(Vec3(f[0], f[1], f[2]), until);
  }
  void Advance(double t_end) override { stepper_.Advance(t_end); }

  double Now() const override { return State().getTime(); }
  bool StateFinite() const override {
    const SimTK::State& s = State();
    for (int i = 0; i < s.getNQ(); ++i) {
      if (!std::isfinite(s.getQ()[i])) return false;
    }
    for (int i = 0; i < s.getNU(); ++i) {
      if (!std::isfinite(s.getU()[i]) || std::abs(s.getU()[i]) > 1e3) return false;
    }
    return true;
  }
  TorsoState Torso() const override {
    const SimTK::State& s = State();
    nao().system().realize(s, SimTK::Stage::Velocity);
    const SimTK::Transform& X = nao().torso().getBodyTransform(s);
    const SimTK::Quaternion q = X.R().convertRotationToQuaternion();
    const SimTK::SpatialVec& v = nao().torso().getBodyVelocity(s);
    TorsoState t;
    for (int i = 0; i < 3; ++i) {
      t.position[i] = X.p()[i];
      t.velocity[i] = v[1][i];
      t.angular[i] = v[0][i];
    }
    for (int i = 0; i < 4; ++i) t.quaternion[i] = q[i];
    return t;
  }
  double JointQ(int i) const override {
    return Joint(i).getOneQ(State(), SimTK::MobilizerQIndex(0));
  }
  double JointU(int i) const override {
    return Joint(i).getOneU(State(), SimTK::MobilizerUIndex(0));
  }
  double FootForce(int foot) const override { return nao().contact().foot_force(foot); }
  std::array<double, 7> BodyPose(int b) const override {
    const SimTK::State& s = State();
    nao().system().realize(s, SimTK::Stage::Position);
    const SimTK::Transform& X = nao().matter().getMobilizedBody(nao().body(b)).getBodyTransform(s);
    const SimTK::Quaternion q = X.R().convertRotationToQuaternion();
    return {X.p()[0], X.p()[1], X.p()[2], q[0], q[1], q[2], q[3]};
  }
  const std::vector<double>& LastTorques() const override { return nao().servos().last_torques(); }

 private:
  NaoSystem& nao() { return nao_; }
  const NaoSystem& nao() const { return nao_; }
  const SimTK::State& State() const { return stepper_.state(); }
  const SimTK::MobilizedBody& Joint(int i) const {
    return nao().matter().getMobilizedBody(nao().actuated_body(i));
  }

  NaoSystem nao_;
  Stepper stepper_;
};

// Simbody's headers change class layouts with NDEBUG, so a program that loads a Simbody built
// the other way than env/ was compiled for (an installed binary finding another copy of the
// library) would crash while realizing the topology: refuse the mismatch in one line instead.
void CheckSimbodyMatchesHeaders() {
  static const std::string error = [] {
    const SimbodyLibrary library = LoadedSimbodyLibrary();
    if (library.debug_checks == (WALKOPT_SIMBODY_NDEBUG == 0)) return std::string();
    return "Simbody library " + library.file + " was built " +
           (library.debug_checks ? "with" : "without") + " its debug checks, walkopt for the " +
           "other kind (docs/simbody-build.md)";
  }();
  if (!error.empty()) throw std::runtime_error(error);
}

}  // namespace

std::unique_ptr<PhysicsEngine> MakeSimbodyEngine(const EnvConfig& config, const UrdfModel& urdf) {
  CheckSimbodyMatchesHeaders();
  return std::make_unique<SimbodyEngine>(config, urdf);
}

}  // namespace walkopt
