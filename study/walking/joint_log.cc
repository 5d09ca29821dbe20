#include "study/walking/joint_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "env/walking_env.h"
#include "study/run/results_writer.h"

namespace walkopt {
namespace {

constexpr int kColumnsPerJoint = 4;  // target, angle, speed, torque
// Torque within 5% of what the motor can give at that speed counts as saturated (the torque is
// the last 2 ms substep's, the speed the tick's end state: a small allowance for the gap).
constexpr double kSaturation = 0.95;

// The servo's torque limit at joint speed `speed` for a torque of sign `torque`: the DC
// motor's line in the direction of motion, the stall torque when braking.
double AvailableTorque(double max_torque, double no_load_speed, double torque, double speed) {
  if (torque * speed <= 0 || no_load_speed <= 0) return max_torque;
  return max_torque * std::max(0.0, 1.0 - std::abs(speed) / no_load_speed);
}

std::string Num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

}  // namespace

StepFn JointLog::Hook() {
  return [this](const WalkingEnv& env, const std::vector<double>& action,
                const std::vector<double>& observation) { Record(env, action, observation); };
}

void JointLog::Record(const WalkingEnv& env, const std::vector<double>& action,
                      const std::vector<double>& observation) {
  const size_t n = env.ActuatedJoints().size();
  if (joints_.empty()) {
    joints_ = env.ActuatedJoints();
    for (size_t j = 0; j < n; ++j) {
      const ServoSettings servo = env.config().ServoFor(joints_[j]);
      limits_.push_back(
          {env.LowerLimits()[j], env.UpperLimits()[j], servo.max_torque, servo.no_load_speed});
    }
  }
  const std::vector<double> angles = env.JointAngles();
  const std::vector<double> torques = env.JointTorques();
  std::vector<double> row = {env.time()};
  for (size_t j = 0; j < n; ++j) {
    row.push_back(std::clamp(action[j], limits_[j].lower, limits_[j].upper));
    row.push_back(angles[j]);
    row.push_back(observation[env.Layout().joint_speed(static_cast<int>(j))]);
    row.push_back(j < torques.size() ? torques[j] : 0.0);
  }
  rows_.push_back(std::move(row));
}

void JointLog::WriteCsv(const std::string& file) const {
  std::string out = "time";
  for (const auto& joint : joints_) {
    for (const char* c : {"target", "angle", "speed", "torque"}) out += "," + joint + "_" + c;
  }
  out += "\n";
  for (const auto& row : rows_) {
    for (size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + FormatDouble(row[i]);
    out += "\n";
  }
  WriteFileAtomic(file, out);
}

std::vector<JointServoSummary> JointLog::Summary() const {
  std::vector<JointServoSummary> out;
  const double ticks = static_cast<double>(rows_.size());
  for (size_t j = 0; j < joints_.size(); ++j) {
    JointServoSummary s;
    s.joint = joints_[j];
    s.max_torque = limits_[j].max_torque;
    s.no_load_speed = limits_[j].no_load_speed;
    double sq = 0;
    int saturated = 0, fast = 0;
    for (const auto& row : rows_) {
      const size_t c = 1 + kColumnsPerJoint * j;
      const double error = row[c] - row[c + 1], speed = row[c + 2], torque = row[c + 3];
      sq += error * error;
      s.max_speed = std::max(s.max_speed, std::abs(speed));
      const double available = AvailableTorque(s.max_torque, s.no_load_speed, torque, speed);
      if (std::abs(torque) >= kSaturation * available) ++saturated;
      if (std::abs(speed) >= 0.9 * s.no_load_speed) ++fast;
    }
    if (ticks > 0) {
      s.rms_error = std::sqrt(sq / ticks);
      s.saturated_share = saturated / ticks;
      s.near_no_load_share = fast / ticks;
    }
    out.push_back(s);
  }
  return out;
}

std::string FormatJointSummary(const std::vector<JointServoSummary>& summary) {
  std::string out =
      "| joint | stall torque (N m) | no-load speed (rad/s) | rms error (rad) | max speed (rad/s) "
      "| ticks saturated | ticks >= 90% no-load speed |\n|---|---|---|---|---|---|---|\n";
  for (const auto& s : summary) {
    out += "| " + s.joint + " | " + Num(s.max_torque, 2) + " | " + Num(s.no_load_speed, 2) + " | " +
           Num(s.rms_error, 3) + " | " + Num(s.max_speed, 2) + " | " +
           Num(100 * s.saturated_share, 0) + "% | " + Num(100 * s.near_no_load_share, 0) + "% |\n";
  }
  return out;
}

nlohmann::json JointSummaryJson(const std::vector<JointServoSummary>& summary) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& s : summary) {
    j.push_back({{"joint", s.joint},
                 {"max_torque", s.max_torque},
                 {"no_load_speed", s.no_load_speed},
                 {"rms_error", s.rms_error},
                 {"max_speed", s.max_speed},
                 {"saturated_share", s.saturated_share},
                 {"near_no_load_share", s.near_no_load_share}});
  }
  return j;
}

}  // namespace walkopt
