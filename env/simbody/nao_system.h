#ifndef WALKOPT_ENV_SIMBODY_NAO_SYSTEM_H_
#define WALKOPT_ENV_SIMBODY_NAO_SYSTEM_H_

// The Simbody engine's robot: includes Simbody (C++17 only).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "SimTKsimbody.h"
#include "env/env_config.h"
#include "env/robot_model.h"
#include "env/terrain.h"

namespace walkopt {

struct ContactSphere {
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 station;  // sphere centre in the body frame
  double radius;
  int foot;  // 0 left sole, 1 right sole, -1 other body part
};

// Spring-damper sphere-vs-terrain contact with regularised Coulomb friction. Cheaper than the
// CompliantContactSubsystem (no contact tracker, no broad phase: 20 spheres against one
// analytic surface) and deterministic.
class SphereContactForce : public SimTK::Force::Custom::Implementation {
 public:
  SphereContactForce(const SimTK::SimbodyMatterSubsystem& matter, const Terrain& terrain,
                     std::vector<ContactSphere> spheres, ContactSettings settings);
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

  void set_friction_scale(double s) { friction_scale_ = s; }
  // Anchor friction model: forget every anchor (new episode), and move the anchors after a
  // completed step (sliding where the spring exceeded Coulomb's limit). `state` must be
  // realized to Position.
  void ResetAnchors();
  void UpdateAnchors(const SimTK::State& state);
  bool uses_anchors() const { return settings_.friction_model == "anchor"; }
  // Vertical force on each sole from the last force evaluation (N).
  double foot_force(int foot) const { return foot_force_[foot]; }
  const std::vector<ContactSphere>& spheres() const { return spheres_; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  const Terrain& terrain_;
  std::vector<ContactSphere> spheres_;
  ContactSettings settings_;
  double friction_scale_ = 1.0;
  std::vector<SimTK::Vec3> anchors_;  // ground points, one per sphere
  std::vector<char> anchored_;
  mutable double foot_force_[2] = {0, 0};
};

// PD position servos, limited by a DC motor's torque-speed line: in the direction of motion
// the available torque falls linearly from max_torque at rest to zero at no_load_speed.
// Also the joints' mechanical stops: a stiff spring-damper beyond each limit, evaluated
// implicitly like the servo so it stays stable on the light feet at 2 ms steps.
// Targets are plain members, set between integrator steps (held for a control tick).
class ServoForce : public SimTK::Force::Custom::Implementation {
 public:
  struct Joint {
    SimTK::MobilizedBodyIndex body;
    ServoSettings servo;
    double lower, upper;  // joint stops
  };
  ServoForce(const SimTK::SimbodyMatterSubsystem& matter, std::vector<Joint> joints);
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

  void set_targets(const std::vector<double>& targets) { targets_ = targets; }
  // Implicit ("stable PD", Tan, Liu & Turk 2011) evaluation for a fixed step h: the PD law is
  // applied to the end-of-step state, using each joint's diagonal mass-matrix entry. It keeps
  // stiff servos on the light feet stable at millisecond steps; h = 0 gives the plain PD law.
  void set_implicit(double h, const std::vector<double>& joint_inertia) {
    step_ = h;
    inertia_ = joint_inertia;
  }
  const std::vector<double>& targets() const { return targets_; }
  const std::vector<double>& last_torques() const { return torques_; }
  // Coupled solve (EnvConfig::servo_solve): the stepper computes the servo torques itself
  // and hands them in with the stops' torques; the PD, line and stop laws are skipped here.
  void set_applied_torques(const std::vector<double>& torques, const std::vector<double>& stops) {
    applied_ = true;
    torques_ = torques;
    stops_ = stops;
  }
  const std::vector<Joint>& joints() const { return joints_; }

 private:
  // PD at the end-of-step state with the joint's own effective inertia, then the line at the
  // start-of-step speed (its braking part implicit): servo_solve = diagonal.
  double DiagonalServoTorque(size_t i, double q, double u) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<Joint> joints_;
  std::vector<double> targets_;
  double step_ = 0;
  std::vector<double> inertia_;
  bool applied_ = false;
  mutable std::vector<double> torques_;
  std::vector<double> stops_;  // applied stop torques (coupled solve)
};

// A constant force on the torso for a while (tests' pushes, noise pushes).
class PushForce : public SimTK::Force::Custom::Implementation {
 public:
  PushForce(const SimTK::SimbodyMatterSubsystem& matter, SimTK::MobilizedBodyIndex torso)
      : matter_(matter), torso_(torso) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void set(const SimTK::Vec3& force, double until) {
    force_ = force;
    until_ = until;
  }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBodyIndex torso_;
  SimTK::Vec3 force_{0};
  double until_ = -1;
};

// The robot model (env/robot_model.h) as a Simbody MultibodySystem: free torso, one Pin per
// merged body, the coupled HipYawPitch as a constraint, the sphere contact, servo and push
// forces.
class NaoSystem {
 public:
  // `terrain` must outlive the system.
  NaoSystem(const RobotModel& model, const Terrain& terrain, const EnvConfig& config);

  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  SphereContactForce& contact() { return *contact_; }
  const SphereContactForce& contact() const { return *contact_; }
  ServoForce& servos() { return *servos_; }
  const ServoForce& servos() const { return *servos_; }
  PushForce& push() { return *push_; }
  const SimTK::MobilizedBody& torso() const;

  int actuated_count() const { return static_cast<int>(actuated_bodies_.size()); }
  SimTK::MobilizedBodyIndex actuated_body(int i) const { return actuated_bodies_[i]; }
  // Body b of RobotModel::merged_bodies().
  SimTK::MobilizedBodyIndex body(int b) const { return bodies_[b]; }
  double zero_pose_torso_height() const { return zero_pose_height_; }

  // Sets the actuated joints to `angles`, zero velocities, and places the torso upright at
  // x = y = 0 so that the lowest sole point touches the ground.
  void Pose(SimTK::State& state, const std::vector<double>& angles) const;

 private:
  void AddBodies(const RobotModel& model);
  void AddHipYawPitchCoupler(const RobotModel& model);
  double ZeroPoseHeight() const;

  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  const Terrain& terrain_;
  SphereContactForce* contact_ = nullptr;
  ServoForce* servos_ = nullptr;
  PushForce* push_ = nullptr;
  std::vector<SimTK::MobilizedBodyIndex> bodies_;  // merged_bodies() order
  std::vector<SimTK::MobilizedBodyIndex> actuated_bodies_;
  double zero_pose_height_ = 0;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_SIMBODY_NAO_SYSTEM_H_
