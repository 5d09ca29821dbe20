#include "env/env_config.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "base/data_dir.h"
#include "env/terrain_course.h"

namespace walkopt {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// env.servo: per joint, over the joint's default servo.
void ReadServos(const ConfigReader& env, EnvConfig& c) {
  if (!env.Has("servo")) return env.Allow("servo");
  const ConfigReader servo = env.Child("servo");
  for (const auto& joint : servo.Keys()) {
    ServoSettings s = DefaultServo(joint);
    SettingsReader::Read(servo.Child(joint), s);
    c.servo[joint] = s;
  }
}

void ReadInitialPose(const ConfigReader& env, EnvConfig& c) {
  if (!env.Has("initial_pose")) return env.Allow("initial_pose");
  const ConfigReader pose = env.Child("initial_pose");
  c.initial_pose.clear();
  for (const auto& key : pose.Keys()) c.initial_pose[key] = pose.GetDouble(key, 0);
}

// Course segments are at least this long, so a contact sphere near a kink only ever meets
// the two faces that meet there (env/terrain.cc).
constexpr double kMinSegmentLength = 0.5;  // m

void ParseSegments(const ConfigReader& k, TerrainSettings& t) {
  const YAML::Node list = k.node()["segments"];
  k.Allow("segments");
  if (!list.IsSequence() || list.size() == 0) {
    k.Fail("segments", "expected a non-empty list like [{length: 2}, {length: 3, angle_deg: 5}]");
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = k.KeyPath("segments") + "[" + std::to_string(i) + "]";
    if (!list[i].IsMap()) {
      throw ConfigError(k.file() + ": " + path +
                        ": expected a mapping like {length: 3, angle_deg: 5}");
    }
    const ConfigReader seg(list[i], k.file(), path);
    TerrainSegment s;
    s.length = seg.RequireDouble("length");
    s.angle_deg = seg.GetDouble("angle_deg", 0.0);
    if (!(s.length >= kMinSegmentLength && s.length <= 1000)) {
      seg.Fail("length", "must be in [0.5, 1000] m (measured along the segment's surface)");
    }
    if (!(s.angle_deg >= -30 && s.angle_deg <= 30))
      seg.Fail("angle_deg", "must be within [-30, 30]");
    seg.CheckNoUnknownKeys();
    t.segments.push_back(s);
  }
}

void ParseCourse(const ConfigReader& k, TerrainSettings& t) {
  for (const char* key : {"ramp_angle_deg", "ramp_start_x"}) {
    if (k.Has(key))
      k.Fail(key, "applies to type ramp; a course takes `course`, `segments` or `random`");
  }
  const int given = k.Has("course") + k.Has("segments") + k.Has("random");
  if (given != 1) {
    const char* key = given == 0 ? "course" : !k.Has("random") ? "segments" : "random";
    k.Fail(key,
           "a course takes exactly one of `course` (a name), `segments` (a list) or `random` "
           "(a seed)");
  }
  if (k.Has("segments")) return ParseSegments(k, t);
  if (k.Has("random")) {
    const RandomCourseSpec spec = ParseRandomCourse(k.Child("random"));
    t.course = RandomCourseName(spec);
    t.segments = RandomCourse(spec);  // the first seed's, for a course per episode
    if (spec.per_episode) t.random = spec;
    return;
  }
  t.course = k.GetString("course", "");
  const std::vector<TerrainSegment>* named = NamedCourse(t.course);
  if (named == nullptr) {
    const std::vector<std::string> names = CourseNames();
    const std::string hint = SuggestKey(t.course, names);
    std::string all;
    for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
    k.Fail("course", "unknown course '" + t.course + "'" +
                         (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                         "; courses: " + all);
  }
  t.segments = *named;
}

void ParseTerrain(const ConfigReader& k, TerrainSettings& t) {
  t.type = k.GetString("type", t.type);
  if (t.type != "flat" && t.type != "ramp" && t.type != "course") {
    k.Fail("type", "must be flat, ramp or course");
  }
  if (t.type == "course") {
    ParseCourse(k, t);
  } else {
    for (const char* key : {"course", "segments", "random"}) {
      if (k.Has(key)) k.Fail(key, "applies to type course only");
    }
    t.ramp_angle_deg = k.GetDouble("ramp_angle_deg", t.ramp_angle_deg);
    t.ramp_start_x = k.GetDouble("ramp_start_x", t.ramp_start_x);
    if (t.ramp_angle_deg < -30 || t.ramp_angle_deg > 30) {
      k.Fail("ramp_angle_deg", "must be within [-30, 30]");
    }
    if (t.ramp_start_x < 0.2) k.Fail("ramp_start_x", "must be >= 0.2 m (the feet start at 0)");
  }
  k.CheckNoUnknownKeys();
}

// Names a failure of CheckEnvCombination by the reader of its section.
[[noreturn]] void FailCombination(const SettingFailure& f, const ConfigReader& env,
                                  const ConfigReader& terrain) {
  const size_t dot = f.key.find('.');
  const std::string section = f.key.substr(0, dot);
  (section == "terrain" ? terrain : env).Fail(f.key.substr(dot + 1), f.what);
}

// Every env setting, read once: the profile first (so what it fixes is refused by the key the
// user wrote), then env's table, its servo and pose maps, the terrain, episode and noise
// sections, what the profile fixes, and the conditions across them.
EnvConfig ParseSections(const ConfigReader& env, const ConfigReader& terrain,
                        const ConfigReader& episode, const ConfigReader& noise) {
  EnvConfig c;
  c.profile = ParseRobotProfile(env);
  RejectProfileOverrides(env, episode, c.profile);
  SettingsReader::ReadFields(env, c);
  // The coupled solve lives in walkopt's stepper: Simbody's integrators get the diagonal one
  // unless the config asks for coupled, which is then an error (CheckEnvCombination).
  if (!env.Has("servo_solve") && c.integrator.method != "semi_implicit_euler") {
    c.servo_solve = ServoSolve::kDiagonal;
  }
  ReadServos(env, c);
  // Every actuated joint's servo resolved once, here: the model only looks it up.
  for (const std::string& joint : c.actuated) {
    if (c.servo.count(joint)) continue;
    c.servo[joint] = DefaultServo(joint, c.servo_kp_scale);
  }
  ReadInitialPose(env, c);
  ParseTerrain(terrain, c.terrain);
  SettingsReader::Read(episode, c.episode);
  SettingsReader::Read(noise, c.noise);
  ApplyRobotProfile(c);
  const SettingFailure f = CheckEnvCombination(c);
  if (f.failed()) FailCombination(f, env, terrain);
  return c;
}

// The NAO6 datasheet's motors (motor figure x gear ratio, docs/facts/nao_h25.md section 4.1),
// with gains that reach the stall torque at ~0.1 rad of error (docs/environment.md).
ServoSettings MotorServo(const std::string& joint) {
  if (EndsWith(joint, "HipPitch") || EndsWith(joint, "KneePitch") ||
      EndsWith(joint, "AnklePitch")) {
    return {80.0, 0.15, 8.505, 6.963};  // motor type 5 x 130.85
  }
  if (EndsWith(joint, "HipRoll") || EndsWith(joint, "AnkleRoll") ||
      EndsWith(joint, "HipYawPitch")) {
    return {120.0, 0.15, 13.085, 4.526};  // motor type 1 x 201.3
  }
  if (EndsWith(joint, "ShoulderPitch")) return {30.0, 0.05, 3.366, 7.944};  // type 4 x 150.27
  if (EndsWith(joint, "WristYaw")) return {5.0, 0.01, 0.476, 17.381};       // type 2 x 50.61
  if (joint == "HeadYaw" || EndsWith(joint, "ElbowYaw")) {
    return {20.0, 0.03, 2.149, 7.457};  // type 3 x 150.27
  }
  return {20.0, 0.03, 2.477, 6.469};  // type 3 x 173.22: HeadPitch, ShoulderRoll, ElbowRoll
}

}  // namespace

ServoSettings DefaultServo(const std::string& joint, double kp_scale) {
  ServoSettings s = MotorServo(joint);
  s.kp *= kp_scale;
  return s;
}

std::string EnvConfig::ResolvedUrdf() const {
  if (!urdf.empty()) return urdf;
  return DataPath("env/models/nao_h25.urdf");
}

ServoLine ParseServoLine(const std::string& name) {
  if (name == "cutoff") return ServoLine::kCutoff;
  if (name == "dc") return ServoLine::kDc;
  throw std::invalid_argument("unknown servo line '" + name + "'");
}

ServoLaw ParseServoLaw(const std::string& name) {
  if (name == "position") return ServoLaw::kPosition;
  if (name == "velocity") return ServoLaw::kVelocity;
  throw std::invalid_argument("unknown servo law '" + name + "'");
}

std::string ServoLawName(ServoLaw law) {
  return law == ServoLaw::kVelocity ? "velocity" : "position";
}

ServoSolve ParseServoSolve(const std::string& name) {
  if (name == "diagonal") return ServoSolve::kDiagonal;
  if (name == "coupled") return ServoSolve::kCoupled;
  throw std::invalid_argument("unknown servo solve '" + name + "'");
}

std::string ServoSolveName(ServoSolve solve) {
  return solve == ServoSolve::kCoupled ? "coupled" : "diagonal";
}

SettingFailure CheckEnvCombination(const EnvConfig& c) {
  SettingsCheck v;
  const bool own_stepper = c.integrator.method == "semi_implicit_euler";
  const bool coupled = c.servo_solve == ServoSolve::kCoupled;
  v.Require(!coupled || own_stepper, "env.servo_solve",
            "coupled needs integrator.method semi_implicit_euler (walkopt's own stepper), got '" +
                c.integrator.method + "'");
  // MuJoCo steps with its own semi-implicit Euler and gets the servo torques from the coupled
  // solve only: the other combinations have no MuJoCo counterpart.
  const bool mujoco = c.engine == "mujoco";
  v.Require(!mujoco || own_stepper, "env.integrator.method",
            "engine mujoco needs semi_implicit_euler, got '" + c.integrator.method + "'");
  v.Require(!mujoco || coupled, "env.servo_solve", "engine mujoco needs servo_solve coupled");
  v.Require(!c.profile.is_vrep() || (coupled && own_stepper),
            own_stepper ? "env.servo_solve" : "env.integrator.method",
            "env.profile vrep_nao needs servo_solve coupled and integrator.method "
            "semi_implicit_euler (its velocity servos are solved there)");
  for (const auto& [joint, servo] : c.servo) {
    v.Require(servo.law != ServoLaw::kVelocity || coupled, "env.servo." + joint + ".law",
              "velocity needs servo_solve coupled");
  }
  // MuJoCo raises a time constant under two steps to two steps without a word.
  const double step = c.integrator.step;
  const std::vector<double>& solref = c.mujoco.solref;
  v.Require(solref.size() != 2 || !(solref[0] > 0) || solref[0] >= 2 * step, "env.mujoco.solref[0]",
            "time constant must be >= 2 steps (" + std::to_string(2 * step) + " s)");
  return v.failure();
}

template <class Node>
Node EnvSettingsTable(const EnvConfig& c) {
  using Writer = SettingsWriter<Node>;
  Node out = Writer::Write(c);
  Node profile;
  if (c.profile.is_vrep()) profile = Writer::Write(c.profile.vrep);
  profile["name"] = c.profile.name;
  out["profile"] = profile;
  Node servo;
  for (const std::string& joint : c.actuated) {
    servo[joint] = Writer::Write(c.ServoFor(joint));
  }
  out["servo"] = servo;
  Node pose;
  for (const auto& [joint, angle] : c.initial_pose) pose[joint] = Writer::NumberNode(angle);
  out["initial_pose"] = pose;
  Node terrain;
  terrain["type"] = c.terrain.type;
  if (c.terrain.type == "course") {
    Node segments;
    for (const TerrainSegment& s : c.terrain.segments) {
      Node segment;
      segment["length"] = Writer::NumberNode(s.length);
      segment["angle_deg"] = Writer::NumberNode(s.angle_deg);
      segments.push_back(segment);
    }
    terrain["segments"] = segments;
  } else {
    terrain["ramp_angle_deg"] = Writer::NumberNode(c.terrain.ramp_angle_deg);
    terrain["ramp_start_x"] = Writer::NumberNode(c.terrain.ramp_start_x);
  }
  out["terrain"] = terrain;
  out["episode"] = Writer::Write(c.episode);
  out["noise"] = Writer::Write(c.noise);
  return out;
}

template nlohmann::json EnvSettingsTable<nlohmann::json>(const EnvConfig&);
template YAML::Node EnvSettingsTable<YAML::Node>(const EnvConfig&);

YAML::Node WriteEnvConfig(const EnvConfig& c) {
  YAML::Node env = EnvSettingsTable<YAML::Node>(c);
  if (c.profile.is_vrep()) {
    for (const auto& [section, key] : ProfileFixedKeys()) {
      (std::string(section) == "env" ? env : env[section]).remove(key);
    }
  }
  return env;
}

EnvConfig ParseEnvConfig(const ConfigReader& env) {
  EnvConfig c = ParseSections(env, env.Child("terrain"), env.Child("episode"), env.Child("noise"));
  env.CheckNoUnknownKeys();
  return c;
}

EnvConfig ParseEnvConfigSections(const ConfigReader& problem) {
  const ConfigReader env = problem.Child("env");
  EnvConfig c = ParseSections(env, problem.Child("terrain"), problem.Child("episode"),
                              problem.Child("noise"));
  env.CheckNoUnknownKeys();
  return c;
}

}  // namespace walkopt
