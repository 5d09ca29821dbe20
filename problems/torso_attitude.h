#ifndef WALKOPT_PROBLEMS_TORSO_ATTITUDE_H_
#define WALKOPT_PROBLEMS_TORSO_ATTITUDE_H_

#include <algorithm>
#include <cmath>
#include <vector>

namespace walkopt {

// The torso's z-y-x Euler angles (rad) from the quaternion in observation[3..6] (w, x, y, z),
// as the gaits' loops read them: yaw about the world's vertical, pitch about the torso's own
// left-right axis after yaw (> 0 leaning forward), roll about its forward axis (> 0 leaning
// right). One definition for the C++ episode loop and the Python one.
struct TorsoAttitude {
  double yaw, pitch, roll;
};

inline TorsoAttitude TorsoAttitudeOf(const std::vector<double>& observation) {
  const double w = observation[3], x = observation[4], y = observation[5], z = observation[6];
  return {std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)),
          std::asin(std::clamp(2.0 * (w * y - z * x), -1.0, 1.0)),
          std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))};
}

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_TORSO_ATTITUDE_H_
