#ifndef WALKOPT_ENV_SERVO_WORK_H_
#define WALKOPT_ENV_SERVO_WORK_H_

// Internal to env/: the servos' mechanical work, metered the same way on every engine. Each
// step adds, per actuated joint, the servo torque held over the step times the angle the joint
// turned in it (tau dq: with the semi-implicit Euler step dq = h u_new, which is exactly the
// work that torque did on the integrated motion). The joint stops' torques are not counted:
// they are passive. Positive and negative work are kept apart (negative as a magnitude), so a
// cost can count braking as it likes.

#include <cmath>

#include "env/walking_env.h"

namespace walkopt {

class ServoWorkMeter {
 public:
  void Reset() { work_ = {}; }
  void Add(double torque, double dq) {
    const double w = torque * dq;
    if (!std::isfinite(w)) return;  // a blow-up ends the episode anyway
    if (w > 0) {
      work_.positive += w;
    } else {
      work_.negative -= w;
    }
  }
  const ServoWork& work() const { return work_; }

 private:
  ServoWork work_;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_SERVO_WORK_H_
