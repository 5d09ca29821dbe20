#include "env/walking_env.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "env/env_spaces.h"
#include "env/physics_engine.h"
#include "env/urdf_model.h"

namespace walkopt {

using Vec3 = std::array<double, 3>;

double PaperScore(int ticks, double dx, double dy) {
  const double distance = std::sqrt(dx * dx + dy * dy);
  return 1.0 + 15.0 * ticks / 600.0 + 10.0 * distance + 20.0 * std::max(dx, 0.0);
}

double CourseScore(double along, bool completed, bool stopped, double time, double time_limit) {
  double score = 10.0 * along;
  if (completed && time_limit > 0) score += 2.0 * std::max(0.0, time_limit - time);
  if (stopped) score -= 20.0;
  return score;
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// Seeded noise source for the perturbation model. Box-Muller on raw 64-bit draws: portable
// across standard libraries, unlike std::normal_distribution.
class NoiseSource {
 public:
  explicit NoiseSource(uint64_t seed) : engine_(seed) {}
  double Normal() {
    double u1 = Uniform();
    while (u1 <= 0) u1 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * Uniform());
  }

 private:
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 engine_;
};

// The vector v (body frame) in the ground frame of the pose x (x, y, z, qw, qx, qy, qz).
Vec3 Rotate(const std::array<double, 7>& x, const std::array<double, 3>& v) {
  const double w = x[3], qx = x[4], qy = x[5], qz = x[6];
  // v + 2 w (q x v) + 2 q x (q x v)
  const Vec3 c = {qy * v[2] - qz * v[1], qz * v[0] - qx * v[2], qx * v[1] - qy * v[0]};
  const Vec3 cc = {qy * c[2] - qz * c[1], qz * c[0] - qx * c[2], qx * c[1] - qy * c[0]};
  return {v[0] + 2 * (w * c[0] + cc[0]), v[1] + 2 * (w * c[1] + cc[1]),
          v[2] + 2 * (w * c[2] + cc[2])};
}

}  // namespace

class WalkingEnv::Impl {
 public:
  explicit Impl(const EnvConfig& config)
      : config_(config),
        urdf_(LoadUrdf(config.ResolvedUrdf())),
        engine_(MakePhysicsEngine(config_, urdf_)),
        nao_(*engine_),
        n_(static_cast<int>(nao_.actuated().size())),
        clamp_targets_(!config_.profile.is_vrep() || config_.profile.vrep.clamp_targets),
        layout_(nao_.actuated()),
        observation_space_(MakeObservationSpace(layout_)),
        action_space_(MakeActionSpace(nao_.actuated(), nao_.lower(), nao_.upper())) {}

  std::vector<double> Reset(uint64_t seed, const std::vector<double>& start_pose) {
    NoiseSource noise(seed);
    noise_ = std::make_unique<NoiseSource>(seed ^ 0x5bd1e995u);
    const NoiseSettings& ns = config_.noise;
    std::vector<double> pose = nao_.initial_angles();
    if (!start_pose.empty()) {
      if (static_cast<int>(start_pose.size()) != n_) {
        throw std::invalid_argument("Reset: pose has " + std::to_string(start_pose.size()) +
                                    " angles, the robot " + std::to_string(n_) + " joints");
      }
      for (int i = 0; i < n_; ++i) {
        pose[i] = std::isfinite(start_pose[i])
                      ? std::clamp(start_pose[i], nao_.lower()[i], nao_.upper()[i])
                      : pose[i];
      }
    }
    if (ns.initial_joint_stddev > 0) {
      for (int i = 0; i < n_; ++i) {
        pose[i] = std::clamp(pose[i] + ns.initial_joint_stddev * noise.Normal(), nao_.lower()[i],
                             nao_.upper()[i]);
      }
    }
    const double friction_scale = ns.friction_rel_stddev > 0
                                      ? std::max(0.1, 1.0 + ns.friction_rel_stddev * noise.Normal())
                                      : 1.0;
    info_ = {};
    work0_ = {};
    done_ = false;
    torso_.clear();
    bodies_.clear();
    try {
      nao_.Start(pose, friction_scale);
      if (config_.episode.settle_time > 0) nao_.Advance(config_.episode.settle_time);
    } catch (const std::exception& e) {
      info_.error = e.what();
      return BlowUp();
    }
    t0_ = Now();
    work0_ = nao_.servo_work();  // the settling's work is not the episode's
    const Vec3 p = TorsoP();
    x0_ = p[0];
    y0_ = p[1];
    z_max_ = Elevation(p);
    x_best_ = p[0];
    dx_ = dy_ = 0;
    along_ = 0;
    Record();
    return Observation();
  }

  StepResult Step(const std::vector<double>& targets) {
    StepResult r;
    if (done_) {
      r.observation = Observation();
      r.terminated = info_.fell;
      r.truncated = !info_.fell;
      r.info = info_;
      return r;
    }
    const double before = CurrentScore();
    const std::vector<double> held = HeldTargets(targets);
    const double tick = config_.episode.control_tick;
    const double t_next = t0_ + (info_.ticks + 1) * tick;
    if (config_.noise.push_stddev > 0) {
      nao_.SetPush({config_.noise.push_stddev * noise_->Normal(),
                    config_.noise.push_stddev * noise_->Normal(), 0},
                   t_next);
    }
    bool ok = true;
    try {
      nao_.SetTargets(held);
      nao_.Advance(t_next);
    } catch (const std::exception& e) {
      info_.error = e.what();
      ok = false;
    }
    if (!ok || !Finite()) {
      BlowUp();
    } else {
      info_.ticks += 1;
      const Vec3 p = TorsoP();
      dx_ = p[0] - x0_;
      dy_ = p[1] - y0_;
      const Terrain& terrain = nao_.terrain();
      if (terrain.is_course()) along_ = terrain.SurfaceDistance(x0_, p[0]);
      z_max_ = std::max(z_max_, Elevation(p));
      x_best_ = std::max(x_best_, p[0]);
      Record();
      ApplyEndRules(p);
    }
    info_.time = info_.ticks * tick;
    r.observation = Observation();
    r.reward = CurrentScore() - before;
    r.terminated = done_ && (info_.fell);
    r.truncated = done_ && !info_.fell;
    r.info = info_;
    return r;
  }

  // The targets held for the next tick: a missing or non-finite entry keeps the joint's last
  // target; target noise is added, then the joint limits clamp (unless the profile says not).
  std::vector<double> HeldTargets(const std::vector<double>& targets) {
    std::vector<double> held(n_);
    const double target_noise = config_.noise.target_stddev;
    for (int i = 0; i < n_; ++i) {
      double t = i < static_cast<int>(targets.size()) && std::isfinite(targets[i])
                     ? targets[i]
                     : nao_.targets()[i];
      if (target_noise > 0) t += target_noise * noise_->Normal();
      held[i] = clamp_targets_ ? std::clamp(t, nao_.lower()[i], nao_.upper()[i]) : t;
    }
    return held;
  }

  // Ends the episode after a tick that left the torso at p, by the first rule that applies.
  void ApplyEndRules(const Vec3& p) {
    const EpisodeSettings& e = config_.episode;
    const Terrain& terrain = nao_.terrain();
    if (Elevation(p) < z_max_ - e.fall_drop) {
      End(true, "fall");
    } else if (InLane() && std::abs(dy_) > e.ramp_max_drift) {
      End(true, "ramp_drift");
    } else if (WentBackwards(p[0])) {
      End(true, "ramp_backwards");
    } else if (terrain.is_course() && p[0] >= terrain.finish_x()) {
      End(false, "course_complete");
    } else if (e.max_distance > 0 && std::hypot(dx_, dy_) >= e.max_distance) {
      End(false, "max_distance");
    } else if (e.time_limit > 0 &&
               info_.ticks * config_.episode.control_tick >= e.time_limit - 1e-9) {
      End(false, "time_limit");
    }
  }

  // The ramp's stop rules (drift, backwards) hold on a ramp and on a course.
  bool InLane() const { return nao_.terrain().is_ramp() || nao_.terrain().is_course(); }

  // EpisodeSettings::ramp_backwards_rule; on a course on_ramp means anywhere.
  bool WentBackwards(double x) const {
    const EpisodeSettings& e = config_.episode;
    if (!InLane() || e.ramp_backwards_rule == "off") return false;
    if (e.ramp_backwards_rule == "on_ramp" && nao_.terrain().is_ramp() &&
        x <= nao_.terrain().ramp_start_x()) {
      return false;
    }
    return x < x_best_ - e.ramp_backwards;
  }

  // The torso height the fall rule watches: above the ground under it on a course or a
  // downhill ramp (which go down), the world height on flat ground and uphill (as every
  // published result measured it).
  double Elevation(const Vec3& p) const {
    const Terrain& t = nao_.terrain();
    return t.vertices().empty() ? p[2] : p[2] - t.HeightAt(p[0]);
  }

  double CurrentScore() const {
    if (!nao_.terrain().is_course()) return PaperScore(info_.ticks, dx_, dy_);
    return CourseScore(along_, info_.end_reason == "course_complete", done_ && info_.fell,
                       info_.ticks * config_.episode.control_tick, config_.episode.time_limit);
  }

  double Now() const { return nao_.Now(); }

  std::vector<double> Observation() const {
    std::vector<double> o(layout_.size(), 0.0);
    if (info_.blew_up) return o;
    const TorsoState t = nao_.Torso();
    auto put = [&o](int offset, const auto& values) {
      std::copy(values.begin(), values.end(), o.begin() + offset);
    };
    put(ObservationLayout::kTorsoPosition, t.position);
    put(ObservationLayout::kTorsoQuaternion, t.quaternion);
    put(ObservationLayout::kTorsoVelocity, t.velocity);
    put(ObservationLayout::kTorsoAngularVelocity, t.angular);
    for (int i = 0; i < n_; ++i) {
      o[layout_.joint_angle(i)] = nao_.JointQ(i);
      o[layout_.joint_speed(i)] = nao_.JointU(i);
    }
    o[layout_.foot_force(0)] = nao_.FootForce(0);
    o[layout_.foot_force(1)] = nao_.FootForce(1);
    return o;
  }

  Vec3 TorsoP() const { return nao_.Torso().position; }

  bool Finite() const {
    // Raw numbers first: realizing a non-finite state throws inside Simbody. Runaway energy:
    // no NAO joint or body moves at 1000 rad/s or m/s.
    if (!nao_.StateFinite()) return false;
    try {
      const TorsoState t = nao_.Torso();
      const Vec3& p = t.position;
      // Measured from the ground under the torso: a long ramp run climbs past 10 m of height.
      const double height = p[2] - nao_.terrain().HeightAt(p[0]);
      if (!(height > -1.0 && height < 10.0)) return false;
      // Runaway energy: a NAO's torso never moves at 5 m/s (a fall from standing height lands
      // at ~2.5 m/s); faster means the contact or a stop has thrown the robot, not a gait.
      const Vec3& v = t.velocity;
      return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) < 5.0;
    } catch (const std::exception&) {
      return false;
    }
  }

  std::vector<double> BlowUp() {
    info_.blew_up = true;
    End(true, "blow_up");
    return std::vector<double>(layout_.size(), 0.0);
  }

  void End(bool fell, const char* reason) {
    done_ = true;
    info_.fell = fell;
    info_.end_reason = reason;
  }

  void Record() {
    if (info_.blew_up) return;
    const Vec3 p = TorsoP();
    torso_.push_back({info_.ticks * config_.episode.control_tick, p[0], p[1], p[2]});
    if (!record_bodies_) return;
    BodyPoses poses;
    poses.t = info_.ticks * config_.episode.control_tick;
    const int bodies = static_cast<int>(nao_.body_names().size());
    for (int b = 0; b < bodies; ++b) poses.poses.push_back(nao_.BodyPose(b));
    for (const ModelGeometry::Sphere& c : nao_.Geometry().spheres) {
      const std::array<double, 7>& x = poses.poses[c.body];
      const Vec3 p = Rotate(x, c.center);
      std::array<double, 3> normal;
      poses.contacts.push_back(nao_.terrain().Penetration({x[0] + p[0], x[1] + p[1], x[2] + p[2]},
                                                          c.radius, normal) > 0);
    }
    bodies_.push_back(std::move(poses));
  }

  EnvConfig config_;
  UrdfModel urdf_;
  std::unique_ptr<PhysicsEngine> engine_;
  PhysicsEngine& nao_;
  std::unique_ptr<NoiseSource> noise_;
  int n_ = 0;
  bool clamp_targets_ = true;  // false: V-REP hands targets past a limit to its controller
  StepResult::Info info_;
  ObservationLayout layout_;
  BoxSpace observation_space_;
  BoxSpace action_space_;
  bool done_ = true;
  ServoWork work0_;
  double t0_ = 0, x0_ = 0, y0_ = 0, z_max_ = 0, x_best_ = 0, dx_ = 0, dy_ = 0, along_ = 0;
  bool record_bodies_ = false;
  std::vector<TorsoSample> torso_;
  std::vector<BodyPoses> bodies_;
};

WalkingEnv::WalkingEnv(const EnvConfig& config) : impl_(std::make_unique<Impl>(config)) {}
WalkingEnv::~WalkingEnv() = default;

const EnvConfig& WalkingEnv::config() const { return impl_->config_; }
const std::vector<std::string>& WalkingEnv::ActuatedJoints() const {
  return impl_->nao_.actuated();
}
const std::vector<double>& WalkingEnv::LowerLimits() const { return impl_->nao_.lower(); }
const std::vector<double>& WalkingEnv::UpperLimits() const { return impl_->nao_.upper(); }
int WalkingEnv::ObservationSize() const { return impl_->observation_space_.size(); }
const BoxSpace& WalkingEnv::ObservationSpace() const { return impl_->observation_space_; }
const ObservationLayout& WalkingEnv::Layout() const { return impl_->layout_; }
const BoxSpace& WalkingEnv::ActionSpace() const { return impl_->action_space_; }
ResetResult WalkingEnv::Reset(uint64_t seed, const std::vector<double>& pose) {
  ResetResult result{impl_->Reset(seed, pose), {}};
  result.info = impl_->info_;
  return result;
}
StepResult WalkingEnv::Step(const std::vector<double>& targets) { return impl_->Step(targets); }
double WalkingEnv::Score() const { return impl_->CurrentScore(); }
double WalkingEnv::along() const { return impl_->along_; }
bool WalkingEnv::completed() const { return impl_->info_.end_reason == "course_complete"; }
bool WalkingEnv::done() const { return impl_->done_; }
double WalkingEnv::time() const { return impl_->info_.ticks * impl_->config_.episode.control_tick; }
int WalkingEnv::ticks() const { return impl_->info_.ticks; }
double WalkingEnv::dx() const { return impl_->dx_; }
double WalkingEnv::dy() const { return impl_->dy_; }
const StepResult::Info& WalkingEnv::info() const { return impl_->info_; }
ServoWork WalkingEnv::servo_work() const {
  const ServoWork now = impl_->nao_.servo_work();
  return {now.positive - impl_->work0_.positive, now.negative - impl_->work0_.negative};
}
double WalkingEnv::weight() const { return impl_->nao_.total_mass() * impl_->config_.gravity; }
void WalkingEnv::set_record_bodies(bool on) { impl_->record_bodies_ = on; }
bool WalkingEnv::record_bodies() const { return impl_->record_bodies_; }
const std::vector<TorsoSample>& WalkingEnv::torso_trajectory() const { return impl_->torso_; }
const std::vector<BodyPoses>& WalkingEnv::body_trajectory() const { return impl_->bodies_; }

ModelFacts WalkingEnv::Facts() {
  ModelFacts f;
  f.total_mass_kg = impl_->nao_.total_mass();
  f.urdf_links = static_cast<int>(impl_->urdf_.links.size());
  f.simulated_bodies = static_cast<int>(impl_->nao_.body_names().size());
  f.degrees_of_freedom = impl_->nao_.degrees_of_freedom();
  f.actuated_joints = impl_->nao_.actuated();
  f.body_names = impl_->nao_.body_names();
  f.zero_pose_torso_height_m = impl_->nao_.zero_pose_torso_height();
  Reset(0);
  f.stand_torso_height_m = TorsoPosition()[2];
  return f;
}

ModelGeometry WalkingEnv::Geometry() const { return impl_->nao_.Geometry(); }

std::vector<double> WalkingEnv::JointAngles() const {
  std::vector<double> q;
  for (int i = 0; i < impl_->n_; ++i) q.push_back(impl_->nao_.JointQ(i));
  return q;
}

std::vector<double> WalkingEnv::JointTorques() const { return impl_->nao_.LastTorques(); }

std::array<double, 3> WalkingEnv::TorsoPosition() const {
  if (impl_->info_.blew_up) {
    if (impl_->torso_.empty()) return {0, 0, 0};
    const TorsoSample& last = impl_->torso_.back();
    return {last.x, last.y, last.z};
  }
  return impl_->TorsoP();
}

void WalkingEnv::ApplyTorsoPush(const std::array<double, 3>& f, double duration_s) {
  impl_->nao_.SetPush(f, impl_->Now() + duration_s);
}

double WalkingEnv::SimulatedSeconds() const { return impl_->Now(); }

}  // namespace walkopt
