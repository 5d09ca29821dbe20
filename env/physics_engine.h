#ifndef WALKOPT_ENV_PHYSICS_ENGINE_H_
#define WALKOPT_ENV_PHYSICS_ENGINE_H_

// Internal to env/: the physics behind WalkingEnv (EnvConfig::engine). Neither Simbody's nor
// MuJoCo's headers appear here; each engine keeps its own behind its implementation file.
// WalkingEnv owns the episode (noise, targets' clamping, fall rule, score, recording) and asks
// the engine only to pose, hold targets, step and report the robot's state.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "env/env_config.h"
#include "env/terrain.h"
#include "env/urdf_model.h"
#include "env/walking_env.h"

namespace walkopt {

struct TorsoState {
  std::array<double, 3> position;
  std::array<double, 4> quaternion;  // w, x, y, z
  std::array<double, 3> velocity;    // of the torso origin, ground frame
  std::array<double, 3> angular;     // ground frame
};

class PhysicsEngine {
 public:
  virtual ~PhysicsEngine() = default;

  // The robot, identical in both engines (merged and described by NaoSystem).
  virtual const std::vector<std::string>& actuated() const = 0;
  virtual const std::vector<double>& lower() const = 0;
  virtual const std::vector<double>& upper() const = 0;
  virtual const std::vector<double>& initial_angles() const = 0;
  virtual const std::vector<std::string>& body_names() const = 0;
  virtual const ModelGeometry& Geometry() const = 0;
  virtual double total_mass() const = 0;
  virtual double zero_pose_torso_height() const = 0;
  virtual int degrees_of_freedom() const = 0;
  virtual const Terrain& terrain() const = 0;

  // Poses the actuated joints at `pose` (zero speeds, servo targets = pose, no push), the
  // torso upright at x = y = 0 with the lowest sole point on the ground, time 0, and scales the
  // contact friction by `friction_scale` for the episode.
  virtual void Start(const std::vector<double>& pose, double friction_scale) = 0;
  virtual void SetTargets(const std::vector<double>& targets) = 0;
  virtual const std::vector<double>& targets() const = 0;
  // A constant force on the torso (ground frame, N) until simulated time `until`.
  virtual void SetPush(const std::array<double, 3>& force, double until) = 0;
  // Steps to time t_end; throws std::runtime_error when the engine gives up.
  virtual void Advance(double t_end) = 0;

  virtual double Now() const = 0;
  // Every coordinate finite and no speed above 1000 (rad/s or m/s).
  virtual bool StateFinite() const = 0;
  virtual TorsoState Torso() const = 0;
  virtual double JointQ(int i) const = 0;
  virtual double JointU(int i) const = 0;
  virtual double FootForce(int foot) const = 0;  // vertical, N, from the last step
  // Pose of body b (body_names order): x, y, z, qw, qx, qy, qz.
  virtual std::array<double, 7> BodyPose(int b) const = 0;
  virtual const std::vector<double>& LastTorques() const = 0;
  // The servos' work since Start (env/servo_work.h).
  virtual ServoWork servo_work() const = 0;
};

// `config.engine`: "simbody", "mujoco" or "bullet".
std::unique_ptr<PhysicsEngine> MakePhysicsEngine(const EnvConfig& config, const UrdfModel& urdf);
std::unique_ptr<PhysicsEngine> MakeSimbodyEngine(const EnvConfig& config, const UrdfModel& urdf);
std::unique_ptr<PhysicsEngine> MakeMujocoEngine(const EnvConfig& config, const UrdfModel& urdf);
std::unique_ptr<PhysicsEngine> MakeBulletEngine(const EnvConfig& config, const UrdfModel& urdf);

}  // namespace walkopt

#endif  // WALKOPT_ENV_PHYSICS_ENGINE_H_
