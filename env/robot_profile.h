#ifndef WALKOPT_ENV_ROBOT_PROFILE_H_
#define WALKOPT_ENV_ROBOT_PROFILE_H_

#include <string>
#include <utility>
#include <vector>

#include "env/settings_table.h"

namespace walkopt {

class ConfigReader;
struct EnvConfig;
struct ServoSettings;

// The robot an episode simulates, chosen by one config key, `env.profile`:
//   datasheet (default): the NAO H25 of its published facts (env/models/nao_h25.urdf), position
//     servos bounded by the motors' torque-speed lines, 4 sphere contacts per sole, mu 0.5.
//   vrep_nao: the robot the paper's authors simulated, from their V-REP scenes
//     (docs/facts/implementation-facts.md): V-REP's body, joint ranges and sole contact boxes
//     (env/models/nao_h25_vrep.urdf), every leg and arm joint a speed-capped velocity servo of
//     V-REP's joint controller (ServoLaw::kVelocity), sole friction 1.0, near-rigid contact, and
//     the authors' reset (0.75 s of settling).
// The vrep_nao parameters below default to the values of docs/facts/implementation-facts.md
// (contact stiffness and damping, which the facts leave open, to walkopt's choice);
// `env.profile` may be a mapping {name: vrep_nao, <parameter>: value} to vary one of them, and the
// value is then recorded.
struct VrepNaoProfile {
  double servo_gain = 20.0;        // 1/s: V-REP's P = 0.1 over its 5 ms dynamics step
  double servo_max_speed = 3.0;    // rad/s: the joints' upper velocity limit
  double servo_max_torque = 30.0;  // N m: the joints' maximum torque
  double head_servo_gain = 200.0;  // 1/s: the head joints' P = 1.0 (only if actuated)
  double friction = 1.0;           // sole and floor Bullet friction, static = dynamic
  // Bullet's contacts are close to rigid; a sphere spring this stiff sinks 0.1 mm standing on
  // 32 sole spheres and stays stable at 1 ms steps (docs/results/physics-fidelity.md measures the
  // results' dependence on it).
  double contact_stiffness = 2.0e4;  // N/m per sphere
  double contact_damping = 20.0;     // N s/m per sphere
  double settle_time = 0.75;         // s: 30 synchronous 25 ms steps after re-placing the base
  std::string body = "vrep";         // vrep | datasheet: the URDF (links, ranges, feet)
  // V-REP's controller takes the target as given (the published gait's knee target reaches
  // 3.91 rad); the joint limit stops the joint. true: targets clamped to the range first, as
  // the datasheet robot's are.
  bool clamp_targets = false;

  // The profile's parameters, listed once: read, checked, described (DescribeProfile), printed.
  template <class S, class V>
  static void Fields(S& p, V& v) {
    v.Number("servo_gain", p.servo_gain, Bound::Above(0));
    v.Number("servo_max_speed", p.servo_max_speed, Bound::Above(0));
    v.Number("servo_max_torque", p.servo_max_torque, Bound::Above(0));
    v.Number("head_servo_gain", p.head_servo_gain, Bound::Above(0));
    v.Number("friction", p.friction, Bound::AtLeast(0));
    v.Number("contact_stiffness", p.contact_stiffness, Bound::Above(0));
    v.Number("contact_damping", p.contact_damping, Bound::AtLeast(0));
    v.Number("settle_time", p.settle_time, Bound::AtLeast(0));
    v.Flag("clamp_targets", p.clamp_targets);
    v.OneOf("body", p.body, Names({"vrep", "datasheet"}));
  }
};

struct RobotProfile {
  std::string name = "datasheet";  // datasheet | vrep_nao
  VrepNaoProfile vrep;
  bool is_vrep() const { return name == "vrep_nao"; }
};

// Reads `env.profile` (absent -> datasheet). Fails on an unknown name or parameter.
RobotProfile ParseRobotProfile(const ConfigReader& env);
// Fails, naming the key, when `env` or `episode` sets what the profile fixes (checked before
// those keys are read, so the message names the key the user wrote).
void RejectProfileOverrides(const ConfigReader& env, const ConfigReader& episode,
                            const RobotProfile& profile);
// What env.profile vrep_nao fixes, by section ("env" or "episode") and key.
const std::vector<std::pair<const char*, const char*>>& ProfileFixedKeys();
// Fills in the settings a non-default profile fixes (the keys RejectProfileOverrides refuses),
// each actuated joint's servo among them.
void ApplyRobotProfile(EnvConfig& config);
// The profile's servo for a joint (vrep_nao only).
ServoSettings VrepServo(const VrepNaoProfile& profile, const std::string& joint);
// "name" or "name (param=value, ...)" for the parameters that differ from the facts.
std::string DescribeProfile(const RobotProfile& profile);

}  // namespace walkopt

#endif  // WALKOPT_ENV_ROBOT_PROFILE_H_
