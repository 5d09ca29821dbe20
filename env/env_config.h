#ifndef WALKOPT_ENV_ENV_CONFIG_H_
#define WALKOPT_ENV_ENV_CONFIG_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "base/config_reader.h"
#include "env/bullet_settings.h"
#include "env/robot_profile.h"
#include "env/settings_table.h"

namespace walkopt {

enum class ServoLine { kCutoff, kDc };
// "cutoff", "dc" (the config's names); throws std::invalid_argument.
ServoLine ParseServoLine(const std::string& name);

// How the servo torques of a step are found (EnvConfig::servo_solve).
//   coupled (the default): all joints at once, the PD and the line both at the
//     end-of-step speeds through the joints' block of the inverse mass matrix
//     (env/servo_solver.h). Measured: at 1 ms it matches 0.25 ms steps where diagonal does not
//     (docs/environment.md, Actuation).
//   diagonal: each joint on its own, the PD at the end-of-step state with the joint's
//     effective inertia, the torque-speed line at the start-of-step speed. At 2 ms it lets a
//     saturated hip run at 3x its no-load speed. The diagonal 2 ms physics: every result that does
//     not say "coupled" used it (their configs pin it); Simbody's integrators always use it.
enum class ServoSolve { kDiagonal, kCoupled };
ServoSolve ParseServoSolve(const std::string& name);  // "diagonal", "coupled"
std::string ServoSolveName(ServoSolve solve);         // the inverse

// How a servo turns its target into torque (ServoSettings::law).
//   position: a PD law bounded by a DC motor's torque-speed line (the datasheet NAO).
//   velocity: V-REP's joint controller, as the paper's authors ran it: commanded speed
//     clamp(speed_gain (target - q), +-max_speed), held with up to max_torque at any speed (a
//     motor constraint in Bullet). walkopt solves it as a very stiff velocity servo at the
//     end-of-step speed inside the coupled solve (env/servo_solver.h), which is stable at any
//     step; the commanded speed is taken at the start of the step, as V-REP does each step.
enum class ServoLaw { kPosition, kVelocity };
ServoLaw ParseServoLaw(const std::string& name);  // "position", "velocity"; invalid_argument
std::string ServoLawName(ServoLaw law);

// Position servo of one joint: tau = clamp(kp (target - q) - kd qdot, +-max_torque), with the
// torque available in the direction of motion falling linearly to zero at no_load_speed
// (a DC motor's torque-speed line; how it is applied: `line`). law = velocity: see ServoLaw.
struct ServoSettings {
  double kp = 0;             // N m / rad
  double kd = 0;             // N m s / rad
  double max_torque = 0;     // N m (stall torque at the joint)
  double no_load_speed = 0;  // rad/s
  // How the motor's torque-speed line bounds the PD torque (EnvConfig::servo_line sets it for
  // every joint):
  //   "cutoff": the line cut at zero: past the no-load speed the motor neither drives nor
  //     brakes. Every published result here used it. Measured: applied at the start-of-step
  //     speed, it chatters on light joints between 0 and stall torque step by step, so a
  //     saturated joint can run past its no-load speed (docs/environment.md, Actuation).
  //   "dc": a DC motor at any voltage within the supply: past the no-load speed the line
  //     brakes (back-EMF), stall x (1 - |u|/w0), capped at the stall torque; the braking part
  //     is taken at the end-of-step speed (its slope is a damping too stiff for 2 ms steps).
  ServoLine line = ServoLine::kCutoff;
  ServoLaw law = ServoLaw::kPosition;
  double speed_gain = 0;  // 1/s, velocity law: V-REP's P over its dynamics step
  double max_speed = 0;   // rad/s, velocity law: the commanded speed's cap

  // env.servo.<joint>: the table of docs/environment.md (env/settings_table.h). `line` is
  // env.servo_line's, for every joint.
  template <class S, class V>
  static void Fields(S& s, V& v) {
    v.OneOf("law", s.law, {{"position", ServoLaw::kPosition}, {"velocity", ServoLaw::kVelocity}});
    v.Number("kp", s.kp, Bound::AtLeast(0));
    v.Number("kd", s.kd, Bound::AtLeast(0));
    v.Number("max_torque", s.max_torque, Bound::Above(0));
    v.Number("no_load_speed", s.no_load_speed, Bound::Any());
    v.Number("speed_gain", s.speed_gain, Bound::Any());
    v.Number("max_speed", s.max_speed, Bound::Any());
    const bool velocity = s.law == ServoLaw::kVelocity;
    v.Require(velocity || s.no_load_speed > 0, "no_load_speed", "must be > 0");
    v.Require(!velocity || s.speed_gain > 0, "speed_gain", "must be > 0 for a velocity servo");
    v.Require(!velocity || s.max_speed > 0, "max_speed", "must be > 0 for a velocity servo");
  }
};

struct ContactSettings {
  // Soft enough for stable 2 ms steps: the robot sinks ~1.3 mm standing on its 8 spheres.
  double stiffness = 5.0e3;  // N/m per contact sphere (linear spring)
  double damping = 10.0;     // N s/m per contact sphere
  // Coulomb friction: Gazebo's NAO value (naoGazebo.xacro mu1 = mu2 = 0.5, source S3 of
  // docs/facts/nao_h25.md).
  // No friction figure of the real sole is published, and the walking results depend on it
  // strongly (docs/environment.md, "Friction").
  double mu_static = 0.5;
  double mu_dynamic = 0.5;
  // "anchor": a tangential spring to the point where the sphere touched down, capped at
  // Coulomb's limit, the anchor sliding when the cap is hit (needs the walkopt stepper).
  // "regularized": force proportional to slip speed below transition_velocity; its
  // equivalent damping on the light foot makes explicit steps above ~0.3 ms unstable.
  std::string friction_model = "anchor";
  double tangential_stiffness = 5.0e3;  // N/m per sphere (anchor model)
  double tangential_damping = 5.0;      // N s/m per sphere (anchor model)
  double transition_velocity = 0.05;    // m/s (regularized model)

  template <class S, class V>
  static void Fields(S& s, V& v) {
    v.Number("stiffness", s.stiffness, Bound::Above(0));
    v.Number("damping", s.damping, Bound::AtLeast(0));
    v.Number("mu_static", s.mu_static, Bound::AtLeast(0));
    v.Number("mu_dynamic", s.mu_dynamic, Bound::Any());
    v.Require(s.mu_dynamic >= 0 && s.mu_dynamic <= s.mu_static, "mu_dynamic",
              "must be in [0, mu_static]");
    v.OneOf("friction_model", s.friction_model,
            {{"anchor", std::string("anchor")}, {"regularized", std::string("regularized")}});
    v.Number("tangential_stiffness", s.tangential_stiffness, Bound::Above(0));
    v.Number("tangential_damping", s.tangential_damping, Bound::AtLeast(0));
    v.Number("transition_velocity", s.transition_velocity, Bound::Above(0));
  }
};

// One stretch of a course: `length` m measured along its surface, rising at angle_deg along +x
// (0 flat, > 0 uphill, < 0 downhill).
struct TerrainSegment {
  double length = 0;
  double angle_deg = 0;
};

// A course drawn from a seed (terrain `random: {seed: 3, length: 12, ...}`, env/terrain_course.h):
// a 2 m flat start (the gait's ramp-in), then segments of lengths uniform in `segment`, each of a
// kind other than the one before it (flat, up or down: so an up runs straight into a down at a
// crest half the time), a slope's angle uniform in [max_slope_deg / 4, max_slope_deg]; lengths
// to 0.01 m, angles to 0.1 deg. The last segment takes the rest, so the course is `length` m
// long (it may then be up to segment[0] longer than segment[1]). The same seed gives the same
// course on any machine (the generator is splitmix64 with its own uniform mapping, not
// <random>'s).
struct RandomCourseSpec {
  uint64_t seed = 0;
  double length = 12;        // m along the surface, the start included
  double max_slope_deg = 8;  // (0, 30]
  double segment_min = 0.5;  // m, >= 0.5 (the contact rule's minimum face)
  double segment_max = 4;    // m, >= segment_min
  // `seeds: [seed, seed_last]` instead of `seed`: every episode walks the course of one seed
  // of that range, drawn from the episode's seed (EpisodeTerrain).
  bool per_episode = false;
  uint64_t seed_last = 0;
  // With `seeds`, `per_run: true`: run r of an evaluation walks the course of seed
  // seed + r (wrapping inside the range) instead, the same courses for every candidate.
  bool per_run = false;
};

struct TerrainSettings {
  std::string type = "flat";    // flat | ramp | course
  double ramp_angle_deg = 5.0;  // uphill along +x (< 0: downhill)
  double ramp_start_x = 0.5;    // m ahead of the start, flat before
  // type course: the segments in order from x = 0 (the robot's start), either listed in
  // `segments` or named by `course` (NamedCourse). The first segment also extends behind the
  // start and the last one past the finish, the end of the last segment.
  std::string course;
  std::vector<TerrainSegment> segments;
  // `random: {seeds: [first, last], ...}`: a course per episode (random.per_episode); until an
  // episode draws its own, `segments` are the first seed's course.
  RandomCourseSpec random;
};

// The built-in courses by name ("hill", "valley", ...); null for an unknown name.
const std::vector<TerrainSegment>* NamedCourse(const std::string& name);
std::vector<std::string> CourseNames();

struct EpisodeSettings {
  double control_tick = 0.025;  // s: targets set once per tick, held between
  double time_limit = 15.0;     // s; 0 = no limit (env only: a problem needs one)
  double fall_drop = 0.15;      // m below the running maximum torso height
  double ramp_max_drift = 1.0;  // m sideways (|dy|) before a ramp run stops
  double ramp_backwards = 0.3;  // m behind the best x reached that stops a ramp run
  // Where that rule applies (a ramp study exists to climb):
  //   anywhere (default): on the flat approach too, so walking away from the ramp backwards
  //     stops the run after 0.3 m and scores below standing still;
  //   on_ramp: only with the torso past the ramp's start ("goes back down", the paper's text);
  //   off: no such stop, as in the authors' client (only the fall rule; equation 5 then credits
  //     the straight-line distance whichever way the robot walks).
  std::string ramp_backwards_rule = "anywhere";
  double max_distance = 0;   // m of straight-line travel that ends a run; 0 = none
  double settle_time = 0.5;  // s of standing in the initial pose before each episode
  // "initial": settle in the initial pose (straight legs), as the authors did; "gait": the
  // controller (the walking problem) settles the robot in its gait's first targets instead, so
  // the episode does not start with the drop into the gait's crouch.
  std::string start_pose = "initial";

  template <class S, class V>
  static void Fields(S& e, V& v) {
    v.Number("control_tick", e.control_tick, Bound::In(0.001, 0.2).Unit("s"));
    v.Number("time_limit", e.time_limit, Bound::AtLeast(0).Unit("s").Note("(0 = no time limit)"));
    v.Number("fall_drop", e.fall_drop, Bound::Above(0));
    v.Number("ramp_max_drift", e.ramp_max_drift, Bound::Above(0));
    v.Number("ramp_backwards", e.ramp_backwards, Bound::Above(0));
    v.OneOf("ramp_backwards_rule", e.ramp_backwards_rule, Names({"anywhere", "on_ramp", "off"}));
    v.Number("max_distance", e.max_distance, Bound::AtLeast(0));
    v.Number("settle_time", e.settle_time, Bound::AtLeast(0));
    v.OneOf("start_pose", e.start_pose, Names({"initial", "gait"}));
  }
};

struct NoiseSettings {
  double initial_joint_stddev = 0;  // rad, per actuated joint, on the initial pose
  double target_stddev = 0;         // rad, per joint per tick, on the servo targets
  double friction_rel_stddev = 0;   // relative, one draw per episode
  double push_stddev = 0;           // N, horizontal force on the torso, one draw per tick
  bool enabled() const {
    return initial_joint_stddev > 0 || target_stddev > 0 || friction_rel_stddev > 0 ||
           push_stddev > 0;
  }

  template <class S, class V>
  static void Fields(S& n, V& v) {
    v.Number("initial_joint_stddev", n.initial_joint_stddev, Bound::AtLeast(0));
    v.Number("target_stddev", n.target_stddev, Bound::AtLeast(0));
    v.Number("friction_rel_stddev", n.friction_rel_stddev, Bound::AtLeast(0));
    v.Number("push_stddev", n.push_stddev, Bound::AtLeast(0));
  }
};

struct IntegratorSettings {
  // "semi_implicit_euler": walkopt's own fixed-step loop (one realization per step, anchor
  // friction updated after each step). Others are Simbody's integrators at a fixed step:
  // semi_explicit_euler, semi_explicit_euler2, explicit_euler, rk2, rk3, rkm.
  std::string method = "semi_implicit_euler";
  // s: with the coupled solve, 1 ms agrees with 0.25 ms on every committed gait's speed
  // (scripts/step-convergence); the diagonal 2 ms physics uses 2 ms with the diagonal solve.
  double step = 0.001;

  template <class S, class V>
  static void Fields(S& s, V& v) {
    v.OneOf("method", s.method,
            Names({"semi_implicit_euler", "semi_explicit_euler", "semi_explicit_euler2",
                   "explicit_euler", "rk2", "rk3", "rkm"}));
    v.Number("step", s.step, Bound::AboveTo(0, 0.01).Unit("s"));
  }
};

// MuJoCo's contact solver (engine mujoco only; the Simbody engine ignores it). The defaults are
// MuJoCo's own. docs/engines.md, "MuJoCo's contact".
struct MujocoSettings {
  // Soft-constraint reference: [time constant s, damping ratio] (both > 0), or, both <= 0,
  // [-stiffness, -damping] in MuJoCo's acceleration units (1/s^2, 1/s).
  std::vector<double> solref = {0.02, 1.0};
  // Impedance: dmin, dmax, width (m), midpoint, power.
  std::vector<double> solimp = {0.9, 0.95, 0.001, 0.5, 2.0};
  std::string cone = "pyramidal";  // pyramidal | elliptic friction cones
  double impratio = 1.0;           // friction-to-normal impedance ratio (elliptic cones)
  int noslip_iterations = 0;       // MuJoCo's post-solve that removes contact slip

  // The time constant's bound (>= 2 steps) depends on integrator.step: CheckEnvCombination.
  template <class S, class V>
  static void Fields(S& m, V& v) {
    v.NumberList("solref", m.solref);
    const auto& r = m.solref;
    v.Require(r.size() == 2, "solref",
              "expected [timeconst, dampratio] or [-stiffness, -damping], got " +
                  std::to_string(r.size()) + " numbers");
    v.Require(r.size() != 2 || (r[0] > 0 && r[1] > 0) || (r[0] < 0 && r[1] <= 0), "solref",
              "expected both > 0 ([timeconst, dampratio]) or stiffness < 0 and damping <= 0");
    v.NumberList("solimp", m.solimp);
    v.Complete(m.solimp, 3, {0.5, 2.0});  // MuJoCo's midpoint and power
    const auto& i = m.solimp;
    v.Require(i.size() == 5, "solimp",
              "expected [dmin, dmax, width] or [dmin, dmax, width, midpoint, power]");
    if (i.size() == 5) {
      v.Require(i[0] > 0 && i[0] < 1, "solimp[0]", "must be in (0, 1)");
      v.Require(i[1] > 0 && i[1] < 1, "solimp[1]", "must be in (0, 1)");
      v.Require(i[2] >= 0, "solimp[2]", "width must be >= 0 m");
      v.Require(i[3] > 0 && i[3] < 1, "solimp[3]", "midpoint must be in (0, 1)");
      v.Require(i[4] >= 1, "solimp[4]", "power must be >= 1");
    }
    v.OneOf("cone", m.cone, Names({"pyramidal", "elliptic"}));
    v.Number("impratio", m.impratio, Bound::In(1, 1000));
    v.Integer("noslip_iterations", m.noslip_iterations, 0, 1000);
  }
};

// Joint-side stall torque and no-load speed of the joint's NAO motor, and its PD gains (kp times
// kp_scale).
ServoSettings DefaultServo(const std::string& joint, double kp_scale = 1.0);

struct EnvConfig {
  // The robot: body, servos and contact (env/robot_profile.h). Settings the profile fixes are
  // filled in by ParseEnvConfig*; the config may not set them itself.
  RobotProfile profile;
  // Physics engine: simbody (the reference), mujoco (MuJoCo's rigid-body dynamics and
  // contact solver, walkopt's servo model) or bullet (Bullet driven as V-REP drove it, V-REP's
  // joint controller as the hinge motors; docs/engines.md).
  std::string engine = "simbody";
  std::string urdf;  // empty -> env/models/nao_h25.urdf
  // Joints driven by servos, in action order. Every other joint is locked at its initial
  // angle and its body merged into the parent. RHipYawPitch is coupled to LHipYawPitch.
  std::vector<std::string> actuated = {
      "LHipRoll",  "LHipPitch",  "LKneePitch",  "LAnklePitch", "LAnkleRoll",     "RHipRoll",
      "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",  "LShoulderPitch", "RShoulderPitch"};
  // Initial joint angles (rad); joints not named start at 0.
  std::map<std::string, double> initial_pose = {{"LShoulderPitch", 1.57}, {"RShoulderPitch", 1.57}};
  std::map<std::string, ServoSettings> servo;  // per joint; defaults by motor type
  double servo_kp_scale = 1.0;                 // multiplies every default kp
  ServoLine servo_line = ServoLine::kCutoff;   // ServoSettings::line of every joint
  ServoSolve servo_solve = ServoSolve::kCoupled;
  double gravity = 9.81;
  ContactSettings contact;
  TerrainSettings terrain;
  EpisodeSettings episode;
  NoiseSettings noise;
  IntegratorSettings integrator;
  MujocoSettings mujoco;
  BulletSettings bullet;  // engine bullet only

  std::string ResolvedUrdf() const;
  // Servo settings of a joint: as loaded (configured, the profile's, or its motor's default
  // with servo_kp_scale, for every actuated joint), else its motor's default; the line is
  // servo_line's.
  ServoSettings ServoFor(const std::string& joint) const {
    auto it = servo.find(joint);
    ServoSettings s = it != servo.end() ? it->second : DefaultServo(joint, servo_kp_scale);
    s.line = servo_line;
    return s;
  }

  // The scalar keys and sections of the `env:` mapping (env.profile, env.servo and
  // env.initial_pose are maps of their own, read by ParseEnvConfig*).
  template <class S, class V>
  static void Fields(S& c, V& v) {
    v.OneOf("engine", c.engine, Names({"simbody", "mujoco", "bullet"}));
    v.Text("urdf", c.urdf);
    v.TextList("actuated", c.actuated);
    v.Number("servo_kp_scale", c.servo_kp_scale, Bound::Above(0));
    v.OneOf("servo_line", c.servo_line, {{"cutoff", ServoLine::kCutoff}, {"dc", ServoLine::kDc}});
    v.OneOf("servo_solve", c.servo_solve,
            {{"diagonal", ServoSolve::kDiagonal}, {"coupled", ServoSolve::kCoupled}});
    v.Number("gravity", c.gravity, Bound::Any());
    v.Section("contact", c.contact);
    v.Section("integrator", c.integrator);
    v.Section("mujoco", c.mujoco);
    v.Section("bullet", c.bullet);
  }
};

// The conditions across settings and engines (the servo solve each engine and stepper has, the
// terrains MuJoCo builds, what a profile needs), the first one failing by key path from the
// problem ("env.servo_solve", "terrain.type"); checked for env.engine and, by the walking
// problem, for each of problem.engines.
SettingFailure CheckEnvCombination(const EnvConfig& config);

// The settings as the table prints and writes them: env's keys, the profile, each actuated
// joint's servo, the episode, the noise and the terrain's type (`study env info`; a YAML::Node
// reads back to the same settings through ParseEnvConfig).
template <class Node>
Node EnvSettingsTable(const EnvConfig& c);

// An `env:` mapping that ParseEnvConfig reads back to the same settings: the table without
// what the profile fixes.
YAML::Node WriteEnvConfig(const EnvConfig& config);

// Reads the `env:` mapping (all keys optional; documented in docs/environment.md).
EnvConfig ParseEnvConfig(const ConfigReader& env);
// Reads the same settings split over `env`, `terrain`, `episode`, `noise` siblings, as the
// walking problem's config lays them out.
EnvConfig ParseEnvConfigSections(const ConfigReader& problem);

}  // namespace walkopt

#endif  // WALKOPT_ENV_ENV_CONFIG_H_
