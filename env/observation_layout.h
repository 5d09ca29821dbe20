#ifndef WALKOPT_ENV_OBSERVATION_LAYOUT_H_
#define WALKOPT_ENV_OBSERVATION_LAYOUT_H_

// Where each quantity is in WalkingEnv's observation: the one place that knows the offsets.
// WalkingEnv writes the observation by it, ObservationSpace() is built from it, and every
// reader (the gait library's senses, the torso attitude, Python's walkopt.gait) looks its
// blocks up here instead of counting.

#include <string>
#include <vector>

namespace walkopt {

// The blocks, in order (all in the ground frame, x forward, y left, z up):
//   torso_position          3   m
//   torso_quaternion        4   w, x, y, z
//   torso_velocity          3   m/s, of the torso origin
//   torso_angular_velocity  3   rad/s
//   joint_angles            n   rad, the actuated joints in EnvConfig::actuated order
//   joint_speeds            n   rad/s
//   foot_forces             2   N, vertical contact force on the left and right sole
class ObservationLayout {
 public:
  struct Block {
    std::string name;
    int offset = 0;
    int size = 0;
  };
  // The torso's blocks come first and do not depend on the robot.
  static constexpr int kTorsoPosition = 0;
  static constexpr int kTorsoQuaternion = 3;
  static constexpr int kTorsoVelocity = 7;
  static constexpr int kTorsoAngularVelocity = 10;

  explicit ObservationLayout(const std::vector<std::string>& joints);

  const std::vector<Block>& blocks() const { return blocks_; }
  // Throws std::out_of_range for a name that is not a block.
  const Block& block(const std::string& name) const;
  // One name per element: torso_x, torso_qw, torso_vx, torso_wx, q_<joint>, u_<joint>,
  // contact_left_n, contact_right_n.
  const std::vector<std::string>& names() const { return names_; }
  int size() const { return static_cast<int>(names_.size()); }

  int joint_angle(int joint) const { return angles_ + joint; }
  int joint_speed(int joint) const { return speeds_ + joint; }
  int foot_force(int side) const { return forces_ + side; }  // 0 left, 1 right

 private:
  void Add(const std::string& name, const std::vector<std::string>& element_names);

  std::vector<Block> blocks_;
  std::vector<std::string> names_;
  int angles_ = 0, speeds_ = 0, forces_ = 0;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_OBSERVATION_LAYOUT_H_
