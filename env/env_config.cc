#include "env/env_config.h"

#include <algorithm>
#include <stdexcept>

#include "base/data_dir.h"
#include "env/terrain_course.h"

namespace walkopt {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Joint-side stall torque and no-load speed of the NAO's motors, derived from the NAO6
// datasheet (motor figure x gear ratio, docs/facts/nao_h25.md section 4.1), and servo gains
// chosen so the stall torque is reached at ~0.1 rad of error (documented in
// docs/environment.md).
ServoSettings DefaultServo(const std::string& joint) {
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

void ParseServo(const ConfigReader& r, ServoSettings& s) {
  if (r.Has("law")) {
    const std::string law = r.GetString("law", "position");
    try {
      s.law = ParseServoLaw(law);
    } catch (const std::invalid_argument&) {
      r.Fail("law", "must be position or velocity, got '" + law + "'");
    }
  }
  s.kp = r.GetDouble("kp", s.kp);
  s.kd = r.GetDouble("kd", s.kd);
  s.max_torque = r.GetDouble("max_torque", s.max_torque);
  s.no_load_speed = r.GetDouble("no_load_speed", s.no_load_speed);
  s.speed_gain = r.GetDouble("speed_gain", s.speed_gain);
  s.max_speed = r.GetDouble("max_speed", s.max_speed);
  if (!(s.kp >= 0)) r.Fail("kp", "must be >= 0");
  if (!(s.kd >= 0)) r.Fail("kd", "must be >= 0");
  if (!(s.max_torque > 0)) r.Fail("max_torque", "must be > 0");
  if (s.law == ServoLaw::kPosition && !(s.no_load_speed > 0)) {
    r.Fail("no_load_speed", "must be > 0");
  }
  if (s.law == ServoLaw::kVelocity) {
    if (!(s.speed_gain > 0)) r.Fail("speed_gain", "must be > 0 for a velocity servo");
    if (!(s.max_speed > 0)) r.Fail("max_speed", "must be > 0 for a velocity servo");
  }
  r.CheckNoUnknownKeys();
}

void ParseServoKeys(const ConfigReader& r, EnvConfig& c) {
  if (r.Has("servo")) {
    ConfigReader servo = r.Child("servo");
    for (const auto& joint : servo.Keys()) {
      ServoSettings s = c.ServoFor(joint);
      ParseServo(servo.Child(joint), s);
      c.servo[joint] = s;
    }
  }
  c.servo_kp_scale = r.GetDouble("servo_kp_scale", c.servo_kp_scale);
  if (c.servo_kp_scale <= 0) r.Fail("servo_kp_scale", "must be > 0");
  if (r.Has("servo_line")) {
    const std::string line = r.GetString("servo_line", "cutoff");
    try {
      c.servo_line = ParseServoLine(line);
    } catch (const std::invalid_argument&) {
      r.Fail("servo_line", "must be cutoff or dc, got '" + line + "'");
    }
  }
  if (r.Has("servo_solve")) {
    const std::string solve = r.GetString("servo_solve", "diagonal");
    try {
      c.servo_solve = ParseServoSolve(solve);
    } catch (const std::invalid_argument&) {
      r.Fail("servo_solve", "must be diagonal or coupled, got '" + solve + "'");
    }
  }
}

void ParseContact(const ConfigReader& k, ContactSettings& s) {
  s.stiffness = k.GetDouble("stiffness", s.stiffness);
  s.damping = k.GetDouble("damping", s.damping);
  s.mu_static = k.GetDouble("mu_static", s.mu_static);
  s.mu_dynamic = k.GetDouble("mu_dynamic", s.mu_dynamic);
  s.transition_velocity = k.GetDouble("transition_velocity", s.transition_velocity);
  s.friction_model = k.GetString("friction_model", s.friction_model);
  s.tangential_stiffness = k.GetDouble("tangential_stiffness", s.tangential_stiffness);
  s.tangential_damping = k.GetDouble("tangential_damping", s.tangential_damping);
  if (s.friction_model != "anchor" && s.friction_model != "regularized") {
    k.Fail("friction_model", "must be anchor or regularized");
  }
  if (s.tangential_stiffness <= 0) k.Fail("tangential_stiffness", "must be > 0");
  if (s.tangential_damping < 0) k.Fail("tangential_damping", "must be >= 0");
  if (s.stiffness <= 0) k.Fail("stiffness", "must be > 0");
  if (s.damping < 0) k.Fail("damping", "must be >= 0");
  if (s.mu_static < 0) k.Fail("mu_static", "must be >= 0");
  if (s.mu_dynamic < 0 || s.mu_dynamic > s.mu_static) {
    k.Fail("mu_dynamic", "must be in [0, mu_static]");
  }
  if (s.transition_velocity <= 0) k.Fail("transition_velocity", "must be > 0");
  k.CheckNoUnknownKeys();
}

void ParseIntegrator(const ConfigReader& k, IntegratorSettings& s) {
  s.method = k.GetString("method", s.method);
  s.step = k.GetDouble("step", s.step);
  const std::vector<std::string> methods = {"semi_implicit_euler",
                                            "semi_explicit_euler",
                                            "semi_explicit_euler2",
                                            "explicit_euler",
                                            "rk2",
                                            "rk3",
                                            "rkm"};
  if (std::find(methods.begin(), methods.end(), s.method) == methods.end()) {
    const std::string suggestion = SuggestKey(s.method, methods);
    k.Fail("method", "unknown integrator '" + s.method + "'" +
                         (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
  }
  if (s.step <= 0 || s.step > 0.01) k.Fail("step", "must be in (0, 0.01] s");
  k.CheckNoUnknownKeys();
}

// The combinations of engine, stepper and servo solve that exist.
void CheckSolverCombination(const ConfigReader& r, EnvConfig& c) {
  // The coupled solve lives in walkopt's stepper: Simbody's integrators get the diagonal one
  // unless the config asks for coupled, which is then an error.
  if (!r.Has("servo_solve") && c.integrator.method != "semi_implicit_euler") {
    c.servo_solve = ServoSolve::kDiagonal;
  }
  if (c.servo_solve == ServoSolve::kCoupled && c.integrator.method != "semi_implicit_euler") {
    r.Fail("servo_solve",
           "coupled needs integrator.method semi_implicit_euler (walkopt's own "
           "stepper), got '" +
               c.integrator.method + "'");
  }
  // MuJoCo steps with its own semi-implicit Euler and gets the servo torques from the coupled
  // solve only: the other combinations have no MuJoCo counterpart.
  if (c.engine == "mujoco" && c.integrator.method != "semi_implicit_euler") {
    r.Child("integrator")
        .Fail("method",
              "engine mujoco needs semi_implicit_euler, got '" + c.integrator.method + "'");
  }
  if (c.engine == "mujoco" && c.servo_solve != ServoSolve::kCoupled) {
    r.Fail("servo_solve", "engine mujoco needs servo_solve coupled");
  }
  for (const auto& [joint, servo] : c.servo) {
    if (servo.law == ServoLaw::kVelocity && c.servo_solve != ServoSolve::kCoupled) {
      r.Child("servo").Child(joint).Fail("law", "velocity needs servo_solve coupled");
    }
  }
}

void ParseEnvKeys(const ConfigReader& r, EnvConfig& c) {
  c.profile = ParseRobotProfile(r);
  RejectProfileOverrides(r, c.profile);
  c.engine = r.GetString("engine", c.engine);
  if (c.engine != "simbody" && c.engine != "mujoco" && c.engine != "bullet") {
    r.Fail("engine", "must be simbody, mujoco or bullet, got '" + c.engine + "'");
  }
  c.urdf = r.GetString("urdf", c.urdf);
  c.actuated = r.GetStringList("actuated", c.actuated);
  if (r.Has("initial_pose")) {
    ConfigReader pose = r.Child("initial_pose");
    c.initial_pose.clear();
    for (const auto& key : pose.Keys()) c.initial_pose[key] = pose.GetDouble(key, 0);
  }
  ParseServoKeys(r, c);
  c.gravity = r.GetDouble("gravity", c.gravity);
  if (r.Has("contact")) ParseContact(r.Child("contact"), c.contact);
  if (r.Has("integrator")) ParseIntegrator(r.Child("integrator"), c.integrator);
  if (r.Has("mujoco")) c.mujoco = ParseMujocoSettings(r.Child("mujoco"), c.integrator.step);
  if (r.Has("bullet")) c.bullet = ParseBulletSettings(r.Child("bullet"));
  CheckSolverCombination(r, c);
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
    t.segments = RandomCourse(spec);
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

// MuJoCo's terrain is planes (env/mujoco/mujoco_model.cc): their union is the uphill ramp's solid,
// not a downhill or a course's.
void CheckTerrainEngine(const ConfigReader& k, const EnvConfig& c) {
  if (c.engine != "mujoco") return;
  if (c.terrain.type == "course") k.Fail("type", "a course needs engine simbody or bullet");
  if (c.terrain.type == "ramp" && c.terrain.ramp_angle_deg < 0) {
    k.Fail("ramp_angle_deg", "a downhill ramp needs engine simbody");
  }
}

void ParseEpisode(const ConfigReader& k, EpisodeSettings& e) {
  e.control_tick = k.GetDouble("control_tick", e.control_tick);
  e.time_limit = k.GetDouble("time_limit", e.time_limit);
  e.fall_drop = k.GetDouble("fall_drop", e.fall_drop);
  e.ramp_max_drift = k.GetDouble("ramp_max_drift", e.ramp_max_drift);
  e.ramp_backwards = k.GetDouble("ramp_backwards", e.ramp_backwards);
  e.max_distance = k.GetDouble("max_distance", e.max_distance);
  e.ramp_backwards_rule = k.GetString("ramp_backwards_rule", e.ramp_backwards_rule);
  if (e.ramp_backwards_rule != "anywhere" && e.ramp_backwards_rule != "on_ramp" &&
      e.ramp_backwards_rule != "off") {
    k.Fail("ramp_backwards_rule",
           "must be anywhere, on_ramp or off, got '" + e.ramp_backwards_rule + "'");
  }
  if (!(e.ramp_backwards > 0)) k.Fail("ramp_backwards", "must be > 0");
  if (!(e.ramp_max_drift > 0)) k.Fail("ramp_max_drift", "must be > 0");
  e.settle_time = k.GetDouble("settle_time", e.settle_time);
  e.start_pose = k.GetString("start_pose", e.start_pose);
  if (e.start_pose != "initial" && e.start_pose != "gait") {
    k.Fail("start_pose", "must be initial or gait, got '" + e.start_pose + "'");
  }
  if (e.control_tick < 0.001 || e.control_tick > 0.2) {
    k.Fail("control_tick", "must be in [0.001, 0.2] s");
  }
  if (e.time_limit < 0) k.Fail("time_limit", "must be >= 0 s (0 = no time limit)");
  if (e.fall_drop <= 0) k.Fail("fall_drop", "must be > 0");
  if (e.settle_time < 0) k.Fail("settle_time", "must be >= 0");
  if (e.max_distance < 0) k.Fail("max_distance", "must be >= 0");
  k.CheckNoUnknownKeys();
}

void ParseNoise(const ConfigReader& k, NoiseSettings& n) {
  n.initial_joint_stddev = k.GetDouble("initial_joint_stddev", n.initial_joint_stddev);
  n.target_stddev = k.GetDouble("target_stddev", n.target_stddev);
  n.friction_rel_stddev = k.GetDouble("friction_rel_stddev", n.friction_rel_stddev);
  n.push_stddev = k.GetDouble("push_stddev", n.push_stddev);
  for (const char* key :
       {"initial_joint_stddev", "target_stddev", "friction_rel_stddev", "push_stddev"}) {
    if (k.GetDouble(key, 0) < 0) k.Fail(key, "must be >= 0");
  }
  k.CheckNoUnknownKeys();
}

}  // namespace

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

ServoSettings EnvConfig::ServoFor(const std::string& joint) const {
  if (profile.is_vrep()) return VrepServo(profile.vrep, joint);
  auto it = servo.find(joint);
  ServoSettings s = it != servo.end() ? it->second : DefaultServo(joint);
  if (it == servo.end()) s.kp *= servo_kp_scale;
  s.line = servo_line;
  return s;
}

EnvConfig ParseEnvConfig(const ConfigReader& env) {
  EnvConfig c;
  ParseEnvKeys(env, c);
  if (env.Has("terrain")) {
    ParseTerrain(env.Child("terrain"), c.terrain);
    CheckTerrainEngine(env.Child("terrain"), c);
  }
  const ConfigReader episode = env.Child("episode");
  ParseEpisode(episode, c.episode);
  if (env.Has("noise")) ParseNoise(env.Child("noise"), c.noise);
  ApplyRobotProfile(env, episode, c);
  env.CheckNoUnknownKeys();
  return c;
}

EnvConfig ParseEnvConfigSections(const ConfigReader& problem) {
  EnvConfig c;
  ConfigReader env = problem.Child("env");
  ParseEnvKeys(env, c);
  env.CheckNoUnknownKeys();
  ParseTerrain(problem.Child("terrain"), c.terrain);
  CheckTerrainEngine(problem.Child("terrain"), c);
  const ConfigReader episode = problem.Child("episode");
  ParseEpisode(episode, c.episode);
  ParseNoise(problem.Child("noise"), c.noise);
  ApplyRobotProfile(env, episode, c);
  return c;
}

}  // namespace walkopt
