#include "env/robot_profile.h"

#include <utility>
#include <vector>

#include "base/config_reader.h"
#include "base/data_dir.h"
#include "env/env_config.h"

namespace walkopt {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// What env.profile vrep_nao fixes, by section of the problem ("env" or "episode") and key:
// ApplyRobotProfile sets them, and a config may not.
const std::vector<std::pair<const char*, const char*>> kVrepFixed = {
    {"env", "urdf"},       {"env", "servo"},   {"env", "servo_kp_scale"},
    {"env", "servo_line"}, {"env", "contact"}, {"episode", "settle_time"}};

}  // namespace

const std::vector<std::pair<const char*, const char*>>& ProfileFixedKeys() { return kVrepFixed; }

RobotProfile ParseRobotProfile(const ConfigReader& env) {
  RobotProfile profile;
  if (!env.Has("profile")) return profile;
  ConfigReader params(YAML::Node(YAML::NodeType::Map), env.file(), env.KeyPath("profile"));
  if (env.node()["profile"].IsMap()) {
    params = env.Child("profile");
    profile.name = params.RequireString("name");
  } else {
    profile.name = env.GetString("profile", profile.name);
  }
  if (profile.name == "vrep_nao") {
    SettingsReader::Read(params, profile.vrep);
  } else if (profile.name == "datasheet") {
    params.CheckNoUnknownKeys();
  } else {
    const std::string hint = SuggestKey(profile.name, {"datasheet", "vrep_nao"});
    env.Fail("profile", "unknown robot profile '" + profile.name + "' (datasheet or vrep_nao" +
                            (hint.empty() ? "" : "; did you mean '" + hint + "'?") + ")");
  }
  return profile;
}

void RejectProfileOverrides(const ConfigReader& env, const ConfigReader& episode,
                            const RobotProfile& profile) {
  if (!profile.is_vrep()) return;
  for (const auto& [section, key] : ProfileFixedKeys()) {
    const ConfigReader& r = std::string(section) == "env" ? env : episode;
    if (r.Has(key)) {
      r.Fail(key, "set by env.profile " + profile.name +
                      "; vary the profile's own parameters instead (docs/environment.md, "
                      "Robot profiles)");
    }
  }
}

void ApplyRobotProfile(EnvConfig& c) {
  if (!c.profile.is_vrep()) return;
  const VrepNaoProfile& p = c.profile.vrep;
  if (p.body == "vrep") c.urdf = DataPath("env/models/nao_h25_vrep.urdf");
  c.contact.stiffness = p.contact_stiffness;
  c.contact.damping = p.contact_damping;
  c.contact.mu_static = c.contact.mu_dynamic = p.friction;
  c.contact.friction_model = "anchor";
  // Bullet's friction is rigid until it slips: the tangential spring as stiff as the normal one.
  c.contact.tangential_stiffness = p.contact_stiffness;
  c.contact.tangential_damping = p.contact_damping / 2;
  c.episode.settle_time = p.settle_time;
  for (const std::string& joint : c.actuated) c.servo[joint] = VrepServo(p, joint);
}

ServoSettings VrepServo(const VrepNaoProfile& p, const std::string& joint) {
  ServoSettings s;
  s.law = ServoLaw::kVelocity;
  s.max_torque = p.servo_max_torque;
  s.max_speed = p.servo_max_speed;
  s.speed_gain =
      EndsWith(joint, "HeadYaw") || EndsWith(joint, "HeadPitch") ? p.head_servo_gain : p.servo_gain;
  return s;
}

std::string DescribeProfile(const RobotProfile& profile) {
  if (!profile.is_vrep()) return profile.name;
  const auto facts = SettingsText::Of(VrepNaoProfile());
  const auto values = SettingsText::Of(profile.vrep);
  std::string changed;
  for (size_t i = 0; i < values.size(); ++i) {
    if (values[i] == facts[i]) continue;
    changed += (changed.empty() ? "" : ", ") + values[i].first + "=" + values[i].second;
  }
  return changed.empty() ? profile.name : profile.name + " (" + changed + ")";
}

}  // namespace walkopt
