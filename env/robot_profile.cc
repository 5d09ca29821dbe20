#include "env/robot_profile.h"

#include <sstream>

#include "base/config_reader.h"
#include "base/data_dir.h"
#include "env/env_config.h"

namespace walkopt {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void ParseVrepParameters(const ConfigReader& r, VrepNaoProfile& p) {
  p.servo_gain = r.GetDouble("servo_gain", p.servo_gain);
  p.servo_max_speed = r.GetDouble("servo_max_speed", p.servo_max_speed);
  p.servo_max_torque = r.GetDouble("servo_max_torque", p.servo_max_torque);
  p.head_servo_gain = r.GetDouble("head_servo_gain", p.head_servo_gain);
  p.friction = r.GetDouble("friction", p.friction);
  p.contact_stiffness = r.GetDouble("contact_stiffness", p.contact_stiffness);
  p.contact_damping = r.GetDouble("contact_damping", p.contact_damping);
  p.settle_time = r.GetDouble("settle_time", p.settle_time);
  p.body = r.GetString("body", p.body);
  p.clamp_targets = r.GetBool("clamp_targets", p.clamp_targets);
  for (const char* key : {"servo_gain", "servo_max_speed", "servo_max_torque", "head_servo_gain",
                          "contact_stiffness"}) {
    if (!(r.GetDouble(key, 1) > 0)) r.Fail(key, "must be > 0");
  }
  if (!(p.friction >= 0)) r.Fail("friction", "must be >= 0");
  if (!(p.contact_damping >= 0)) r.Fail("contact_damping", "must be >= 0");
  if (!(p.settle_time >= 0)) r.Fail("settle_time", "must be >= 0");
  if (p.body != "vrep" && p.body != "datasheet") {
    r.Fail("body", "must be vrep or datasheet, got '" + p.body + "'");
  }
  r.CheckNoUnknownKeys();
}

// The keys of `r` the profile sets itself.
void RejectOverridden(const ConfigReader& r, const std::vector<std::string>& keys,
                      const std::string& profile) {
  for (const auto& key : keys) {
    if (r.Has(key)) {
      r.Fail(key, "set by env.profile " + profile +
                      "; vary the profile's own parameters instead (docs/environment.md, "
                      "Robot profiles)");
    }
  }
}

}  // namespace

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
    ParseVrepParameters(params, profile.vrep);
  } else if (profile.name == "datasheet") {
    params.CheckNoUnknownKeys();
  } else {
    const std::string hint = SuggestKey(profile.name, {"datasheet", "vrep_nao"});
    env.Fail("profile", "unknown robot profile '" + profile.name + "' (datasheet or vrep_nao" +
                            (hint.empty() ? "" : "; did you mean '" + hint + "'?") + ")");
  }
  return profile;
}

void RejectProfileOverrides(const ConfigReader& env, const RobotProfile& profile) {
  if (!profile.is_vrep()) return;
  RejectOverridden(env, {"urdf", "servo", "servo_kp_scale", "servo_line", "contact"}, "vrep_nao");
}

void ApplyRobotProfile(const ConfigReader& env, const ConfigReader& episode, EnvConfig& c) {
  if (!c.profile.is_vrep()) return;
  const VrepNaoProfile& p = c.profile.vrep;
  RejectProfileOverrides(env, c.profile);
  RejectOverridden(episode, {"settle_time"}, "vrep_nao");
  if (c.servo_solve != ServoSolve::kCoupled || c.integrator.method != "semi_implicit_euler") {
    env.Fail(env.Has("servo_solve") ? "servo_solve" : "integrator.method",
             "env.profile vrep_nao needs servo_solve coupled and integrator.method "
             "semi_implicit_euler (its velocity servos are solved there)");
  }
  if (p.body == "vrep") c.urdf = DataPath("env/models/nao_h25_vrep.urdf");
  c.contact.stiffness = p.contact_stiffness;
  c.contact.damping = p.contact_damping;
  c.contact.mu_static = c.contact.mu_dynamic = p.friction;
  c.contact.friction_model = "anchor";
  // Bullet's friction is rigid until it slips: the tangential spring as stiff as the normal one.
  c.contact.tangential_stiffness = p.contact_stiffness;
  c.contact.tangential_damping = p.contact_damping / 2;
  c.episode.settle_time = p.settle_time;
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
  const VrepNaoProfile facts;
  const VrepNaoProfile& p = profile.vrep;
  std::ostringstream out;
  auto add = [&](const char* key, double value, double fact) {
    if (value != fact) out << (out.tellp() > 0 ? ", " : "") << key << "=" << value;
  };
  add("servo_gain", p.servo_gain, facts.servo_gain);
  add("servo_max_speed", p.servo_max_speed, facts.servo_max_speed);
  add("servo_max_torque", p.servo_max_torque, facts.servo_max_torque);
  add("head_servo_gain", p.head_servo_gain, facts.head_servo_gain);
  add("friction", p.friction, facts.friction);
  add("contact_stiffness", p.contact_stiffness, facts.contact_stiffness);
  add("contact_damping", p.contact_damping, facts.contact_damping);
  add("settle_time", p.settle_time, facts.settle_time);
  if (p.clamp_targets) out << (out.tellp() > 0 ? ", " : "") << "clamp_targets=true";
  if (p.body != facts.body) out << (out.tellp() > 0 ? ", " : "") << "body=" << p.body;
  return out.tellp() > 0 ? profile.name + " (" + out.str() + ")" : profile.name;
}

}  // namespace walkopt
