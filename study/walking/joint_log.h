#ifndef WALKOPT_STUDY_WALKING_JOINT_LOG_H_
#define WALKOPT_STUDY_WALKING_JOINT_LOG_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "problems/walking_problem.h"

namespace walkopt {

// How well each servo follows the gait, and how often its motor is the limit: a gait that asks
// for more than the NAO's motors give spends its ticks at the torque-speed line.
struct JointServoSummary {
  std::string joint;
  double max_torque = 0;          // N m, the servo's stall torque
  double no_load_speed = 0;       // rad/s
  double rms_error = 0;           // rad, clamped target - angle at the end of each tick
  double max_speed = 0;           // rad/s, largest |joint speed| at a tick's end
  double saturated_share = 0;     // ticks whose torque is at the motor's torque-speed line
  double near_no_load_share = 0;  // ticks at >= 90% of the no-load speed
};

// Per-tick samples of every actuated joint during one episode (`study replay --joints`).
class JointLog {
 public:
  // The hook for WalkingProblem::RunEpisode.
  StepFn Hook();
  bool empty() const { return rows_.empty(); }
  // CSV: time, then per joint <joint>_target, _angle, _speed, _torque.
  void WriteCsv(const std::string& file) const;
  std::vector<JointServoSummary> Summary() const;

 private:
  struct Limits {
    double lower, upper, max_torque, no_load_speed;
  };
  void Record(const WalkingEnv& env, const std::vector<double>& action,
              const std::vector<double>& observation);
  std::vector<std::string> joints_;
  std::vector<Limits> limits_;
  // One row per tick: time, then target, angle, speed, torque per joint.
  std::vector<std::vector<double>> rows_;
};

std::string FormatJointSummary(const std::vector<JointServoSummary>& summary);
nlohmann::json JointSummaryJson(const std::vector<JointServoSummary>& summary);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_JOINT_LOG_H_
