#ifndef WALKOPT_ENV_ROBOT_MODEL_H_
#define WALKOPT_ENV_ROBOT_MODEL_H_

// Internal to env/: the robot every engine simulates, in plain numbers (no engine's types).
// Built once from the URDF and the configuration; each engine builds its own world from it
// (env/simbody/, env/mujoco/), so all of them see one robot.

#include <array>
#include <string>
#include <vector>

#include "env/env_config.h"
#include "env/urdf_model.h"
#include "env/walking_env.h"

namespace walkopt {

// One body of the merged tree: a URDF link with every link hanging from it on a locked
// joint, in that first link's frame.
struct MergedBody {
  std::string name;                  // its first URDF link
  int parent = -1;                   // index in the tree; -1: the free torso
  std::string joint;                 // the pin joining it to the parent
  std::array<double, 3> axis;        // the pin's axis in this body's frame
  std::array<double, 3> position;    // this body's frame in the parent's at joint angle 0
  std::array<double, 4> quaternion;  // w, x, y, z: `rotation` as a quaternion
  std::array<double, 9> rotation;    // row-major: this body's axes in the parent's
  double mass = 0;
  std::array<double, 3> com;             // in this body's frame
  std::array<double, 6> inertia_com;     // about the com, body axes: xx yy zz xy xz yz
  std::array<double, 9> inertia_origin;  // row-major, about the body origin, body axes
};

// One actuated joint: its body in the tree, its servo law and its stops.
struct ServoJoint {
  std::string name;
  int body = 0;  // index in merged_bodies()
  ServoSettings servo;
  double lower = 0, upper = 0;  // joint stops (rad)
};

// The NAO as one tree: free torso, one pin per actuated joint (the coupled RHipYawPitch too
// when LHipYawPitch is actuated), every other joint locked at its initial angle and its link
// merged into the parent body.
class RobotModel {
 public:
  // Throws ConfigError when an actuated joint is not a movable joint of the URDF.
  RobotModel(const UrdfModel& urdf, const EnvConfig& config);

  const std::vector<MergedBody>& merged_bodies() const { return bodies_; }
  const std::vector<ServoJoint>& servo_joints() const { return servo_joints_; }
  const std::vector<std::string>& actuated() const { return actuated_; }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  const std::vector<double>& initial_angles() const { return initial_; }
  const std::vector<std::string>& body_names() const { return body_names_; }
  // Contact spheres (ModelGeometry::spheres) and the shapes to draw.
  const ModelGeometry& Geometry() const { return geometry_; }
  double total_mass() const { return total_mass_; }  // the URDF's, locked links included
  // One motor drives both HipYawPitch joints: q_R = q_L is a constraint of the tree.
  bool coupled_hip_yaw_pitch() const { return coupled_; }

 private:
  struct Build;
  void AddActuatedJoints(const UrdfModel& urdf, const EnvConfig& config);

  std::vector<MergedBody> bodies_;
  std::vector<ServoJoint> servo_joints_;
  std::vector<std::string> actuated_;
  std::vector<double> lower_, upper_, initial_;
  std::vector<std::string> body_names_;
  ModelGeometry geometry_;
  double total_mass_ = 0;
  bool coupled_ = false;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_ROBOT_MODEL_H_
