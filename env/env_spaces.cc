#include "env/env_spaces.h"

#include <limits>

namespace walkopt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void Add(BoxSpace& space, std::string name, double low, double high) {
  space.names.push_back(std::move(name));
  space.low.push_back(low);
  space.high.push_back(high);
}

}  // namespace

// The layout documented above StepResult in walking_env.h; WalkingEnv's observation writes it.
BoxSpace MakeObservationSpace(const std::vector<std::string>& joints) {
  BoxSpace space;
  for (const char* axis : {"x", "y", "z"}) Add(space, std::string("torso_") + axis, -kInf, kInf);
  for (const char* part : {"qw", "qx", "qy", "qz"}) {
    Add(space, std::string("torso_") + part, -1.0, 1.0);
  }
  for (const char* axis : {"vx", "vy", "vz", "wx", "wy", "wz"}) {
    Add(space, std::string("torso_") + axis, -kInf, kInf);
  }
  // Joint angles may pass their limits by a little (the stops are springs), so they are not
  // bounded by them; the limits are the action space's.
  for (const std::string& joint : joints) Add(space, "q_" + joint, -kInf, kInf);
  for (const std::string& joint : joints) Add(space, "u_" + joint, -kInf, kInf);
  Add(space, "contact_left_n", 0.0, kInf);
  Add(space, "contact_right_n", 0.0, kInf);
  return space;
}

BoxSpace MakeActionSpace(const std::vector<std::string>& joints, const std::vector<double>& lower,
                         const std::vector<double>& upper) {
  BoxSpace space;
  for (size_t i = 0; i < joints.size(); ++i) Add(space, "target_" + joints[i], lower[i], upper[i]);
  return space;
}

}  // namespace walkopt
