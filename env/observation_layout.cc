#include "env/observation_layout.h"

#include <stdexcept>

namespace walkopt {

ObservationLayout::ObservationLayout(const std::vector<std::string>& joints) {
  Add("torso_position", {"torso_x", "torso_y", "torso_z"});
  Add("torso_quaternion", {"torso_qw", "torso_qx", "torso_qy", "torso_qz"});
  Add("torso_velocity", {"torso_vx", "torso_vy", "torso_vz"});
  Add("torso_angular_velocity", {"torso_wx", "torso_wy", "torso_wz"});
  std::vector<std::string> angles, speeds;
  for (const std::string& joint : joints) {
    angles.push_back("q_" + joint);
    speeds.push_back("u_" + joint);
  }
  angles_ = size();
  Add("joint_angles", angles);
  speeds_ = size();
  Add("joint_speeds", speeds);
  forces_ = size();
  Add("foot_forces", {"contact_left_n", "contact_right_n"});
}

void ObservationLayout::Add(const std::string& name,
                            const std::vector<std::string>& element_names) {
  blocks_.push_back({name, size(), static_cast<int>(element_names.size())});
  names_.insert(names_.end(), element_names.begin(), element_names.end());
}

const ObservationLayout::Block& ObservationLayout::block(const std::string& name) const {
  for (const Block& b : blocks_) {
    if (b.name == name) return b;
  }
  throw std::out_of_range("observation: no block '" + name + "'");
}

}  // namespace walkopt
