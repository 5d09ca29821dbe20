#ifndef WALKOPT_ENV_WALKING_ENV_H_
#define WALKOPT_ENV_WALKING_ENV_H_

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "env/env_config.h"
#include "env/observation_layout.h"

namespace walkopt {

// The observation is laid out by ObservationLayout (env/observation_layout.h, WalkingEnv::Layout):
// the torso's position, quaternion, velocity and angular velocity, the actuated joints' angles
// and speeds, the soles' contact forces.
struct StepResult {
  std::vector<double> observation;
  double reward = 0;  // increase of the equation-5 score over this tick
  bool terminated = false;
  bool truncated = false;
  struct Info {
    double time = 0;
    int ticks = 0;  // control ticks survived
    bool fell = false;
    bool blew_up = false;
    std::string end_reason;  // "", time_limit, fall, blow_up, ramp_drift, ramp_backwards,
                             // max_distance, course_complete
    std::string error;       // blow_up: what the physics threw, if it threw
  } info;
};

// A box-shaped space as Gymnasium and envpool declare one: a name and bounds per element.
struct BoxSpace {
  std::vector<std::string> names;
  std::vector<double> low;
  std::vector<double> high;
  int size() const { return static_cast<int>(names.size()); }
};

// Reset's answer, as Gymnasium's reset: the first observation and an info (time and ticks 0;
// end_reason empty, as the episode has not ended).
struct ResetResult {
  std::vector<double> observation;
  StepResult::Info info;
};

// The servos' mechanical work (J), split by sign (negative work as a magnitude): per step and
// actuated joint, the servo torque times the angle turned (env/servo_work.h).
struct ServoWork {
  double positive = 0;
  double negative = 0;
};

struct TorsoSample {
  double t, x, y, z;
};

// Pose of every body at one tick, for replays.
struct BodyPoses {
  double t;
  std::vector<std::array<double, 7>> poses;  // x, y, z, qw, qx, qy, qz per body
  std::vector<uint8_t> contacts;  // 1 where ModelGeometry::spheres[i] touches the terrain
};

// Shapes to draw the simulated bodies with, each in its body's frame (m). The URDF has no
// visual geometry, so every link is drawn as its inertia-equivalent box (the solid box of the
// link's mass and moments about its axes) joined to its child joints by segments.
struct ModelGeometry {
  struct Box {
    int body;
    std::string link;
    std::array<double, 3> center;
    std::array<double, 4> quaternion;  // w, x, y, z: the link's axes in the body frame
    std::array<double, 3> size;        // edge lengths along the link's axes
  };
  struct Segment {
    int body;
    std::array<double, 3> from, to;  // a link origin and one of its child joints
  };
  struct Sphere {
    int body;
    std::array<double, 3> center;
    double radius;
    int foot;  // 0 left sole, 1 right sole, -1 elsewhere
  };
  std::vector<std::string> bodies;  // BodyPoses::poses order
  std::vector<Box> boxes;
  std::vector<Segment> segments;
  std::vector<Sphere> spheres;  // the contact spheres, BodyPoses::contacts order
};

struct ModelFacts {
  double total_mass_kg = 0;
  int urdf_links = 0;
  int simulated_bodies = 0;  // after merging locked bodies
  int degrees_of_freedom = 0;
  std::vector<std::string> actuated_joints;
  std::vector<std::string> body_names;
  double zero_pose_torso_height_m = 0;
  double stand_torso_height_m = 0;
};

// A Gymnasium-style walking environment around a Simbody NAO. The Simbody system is built
// once in the constructor; Reset() only resets the State. Not thread-safe: use one instance
// per thread (instances share nothing).
class WalkingEnv {
 public:
  explicit WalkingEnv(const EnvConfig& config);
  ~WalkingEnv();
  WalkingEnv(const WalkingEnv&) = delete;
  WalkingEnv& operator=(const WalkingEnv&) = delete;

  const EnvConfig& config() const;
  const std::vector<std::string>& ActuatedJoints() const;
  // Joint limits of the actuated joints (rad), in action order.
  const std::vector<double>& LowerLimits() const;
  const std::vector<double>& UpperLimits() const;
  int ObservationSize() const;
  // The spaces as data: the observation layout above (names such as "torso_qw",
  // "q_LKneePitch", "contact_left_n"; bounded where the layout is: the quaternion in [-1, 1],
  // contact forces >= 0) and the action (a target per actuated joint within its limits).
  const BoxSpace& ObservationSpace() const;
  // Where each block of the observation is (ObservationSpace() is built from it).
  const ObservationLayout& Layout() const;
  const BoxSpace& ActionSpace() const;

  // Starts an episode: initial pose (with seeded noise), settled for settle_time. A non-empty
  // `pose` (one angle per actuated joint, clamped to the limits) replaces the initial pose.
  ResetResult Reset(uint64_t seed, const std::vector<double>& pose = {});
  // Holds `targets` (rad, action order; clamped to the joint limits) for one control tick.
  // Never throws: a simulation blow-up ends the episode as a fall with info.blew_up.
  StepResult Step(const std::vector<double>& targets);
  // Paper equation 5 for the episode so far: 1 + 15 ticks/600 + 10 D + 20 max(dx, 0); on a
  // course, CourseScore.
  double Score() const;
  // On a course: the distance covered along its surface since Reset (m, < 0 backwards; the
  // torso's x projected onto the profile), and whether the torso has passed the finish.
  double along() const;
  bool completed() const;

  bool done() const;
  double time() const;  // simulated seconds since Reset (settling excluded)
  int ticks() const;
  double dx() const;  // torso displacement since Reset
  double dy() const;
  // The servos' work since Reset (settling excluded).
  ServoWork servo_work() const;
  // The robot's weight, total mass times gravity (N).
  double weight() const;
  const StepResult::Info& info() const;

  void set_record_bodies(bool on);
  bool record_bodies() const;
  const std::vector<TorsoSample>& torso_trajectory() const;  // one sample per tick
  const std::vector<BodyPoses>& body_trajectory() const;

  // Physics-level access used by tests and the benchmark.
  ModelFacts Facts();
  ModelGeometry Geometry() const;            // does not reset the env, unlike Facts()
  std::vector<double> JointAngles() const;   // actuated joints
  std::vector<double> JointTorques() const;  // last applied servo torques
  std::array<double, 3> TorsoPosition() const;
  void ApplyTorsoPush(const std::array<double, 3>& force_n, double duration_s);
  // Simulated seconds computed per wall second by the last Reset+Steps (diagnostic).
  double SimulatedSeconds() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The paper's equation 5.
double PaperScore(int ticks, double dx, double dy);
// A course's score: 10 per metre along the course, + 2 per second left of the time limit
// when completed, - 20 when the run stopped (a fall, a 1 m drift, walking back).
double CourseScore(double along, bool completed, bool stopped, double time, double time_limit);

}  // namespace walkopt

#endif  // WALKOPT_ENV_WALKING_ENV_H_
