#ifndef WALKOPT_PROBLEMS_TORSO_ATTITUDE_H_
#define WALKOPT_PROBLEMS_TORSO_ATTITUDE_H_

#include <algorithm>
#include <cmath>
#include <vector>

#include "env/observation_layout.h"

namespace walkopt {

// The torso's z-y-x Euler angles (rad) from the observation's torso quaternion (w, x, y, z),
// as the gaits' loops read them: yaw about the world's vertical, pitch about the torso's own
// left-right axis after yaw (> 0 leaning forward), roll about its forward axis (> 0 leaning
// right). One definition for the C++ episode loop and the Python one.
struct TorsoAttitude {
  double yaw, pitch, roll;
};

inline TorsoAttitude TorsoAttitudeOf(const std::vector<double>& observation) {
  const double* q = observation.data() + ObservationLayout::kTorsoQuaternion;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)),
          std::asin(std::clamp(2.0 * (w * y - z * x), -1.0, 1.0)),
          std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))};
}

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_TORSO_ATTITUDE_H_
