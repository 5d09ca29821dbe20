// The Bullet engine: Debian's Bullet 3.24 (single precision, like V-REP's 2.83) driven as
// V-REP 3.4 drove Bullet 2.83 (docs/engines.md, "Bullet, driven as V-REP drove it"). Every
// 5 ms Bullet step V-REP's position loop sets each hinge's velocity motor; every episode starts
// from a freshly built world, so the solver's order randomisation restarts from its seed.

#include "env/bullet/bullet_engine.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "base/config_reader.h"
#include "env/bullet/bullet_world.h"
#include "env/physics_engine.h"
#include "env/robot_engine.h"
#include "env/servo_line.h"

namespace walkopt {
namespace {

constexpr double kSoleBoxHeight = 0.015;  // m: V-REP's NAO sole boxes are 15 mm tall
constexpr double kPi = 3.14159265358979323846;

bool HasSoleBoxes(const UrdfModel& urdf) {
  for (const UrdfLink& link : urdf.links) {
    for (const UrdfSphere& s : link.spheres) {
      if (s.name.find("_sole_box") != std::string::npos) return true;
    }
  }
  return false;
}

// Below this constraint-force mixing a servo's row converges (BulletServoRow).
constexpr double kImplicitRowMixing = 0.5;

class BulletEngine : public CommandedRobotEngine {
 public:
  BulletEngine(const EnvConfig& config, const UrdfModel& urdf)
      : CommandedRobotEngine(urdf, config), config_(config) {
    spec_ = DescribeRobot(urdf);
    h_ = config.bullet.step;
    if (h_ == 0) {
      h_ = 0.005;
      for (const BulletJointSpec& j : spec_.joints) {
        if (j.servo.law != ServoLaw::kVelocity) h_ = 0.001;
      }
    }
    n_ = static_cast<int>(spec_.joints.size());
    Start(std::vector<double>(n_, 0.0), 1.0);  // all joints at zero: straight legs
    zero_pose_height_ = world_->BodyFramePose(0)[2];
    total_mass_ = world_->total_mass();
  }

  double total_mass() const override { return total_mass_; }
  double zero_pose_torso_height() const override { return zero_pose_height_; }
  int degrees_of_freedom() const override { return 6 + n_; }

  void Start(const std::vector<double>& pose, double friction_scale) override;
  void Advance(double t_end) override {
    while (steps_ * h_ < t_end - 0.5 * h_) Step();
    world_->FootForces(h_, foot_force_);
  }
  double Now() const override { return steps_ * h_; }
  bool StateFinite() const override;
  TorsoState Torso() const override;
  double JointQ(int i) const override { return world_->JointQ(i); }
  double JointU(int i) const override { return world_->JointU(i); }
  double FootForce(int foot) const override { return foot_force_[foot]; }
  std::array<double, 7> BodyPose(int b) const override { return world_->BodyFramePose(b); }
  const std::vector<double>& LastTorques() const override { return torques_; }

  const BulletWorld& world() const { return *world_; }

 private:
  BulletWorldSpec DescribeRobot(const UrdfModel& urdf) const;
  void Step();
  double LowestSolePoint() const;

  const EnvConfig& config_;
  double h_;
  BulletWorldSpec spec_;
  int n_ = 0;
  std::unique_ptr<BulletWorld> world_;
  int64_t steps_ = 0;
  std::vector<double> torques_;
  std::vector<double> q_before_;  // the joints' angles before a step, for its work
  double foot_force_[2] = {0, 0};
  double total_mass_ = 0, zero_pose_height_ = 0;
};

// The one place the robot is read: the merged tree, the actuated joints' servos and ranges,
// the contact geometry and the terrain, as plain structs.
BulletWorldSpec BulletEngine::DescribeRobot(const UrdfModel& urdf) const {
  BulletWorldSpec spec;
  spec.bodies = &model().merged_bodies();
  const std::vector<MergedBody>& merged = model().merged_bodies();
  for (const MergedBody& m : merged) {
    if (m.joint == "RHipYawPitch") {
      throw ConfigError(urdf.file +
                        ": env.actuated: engine bullet does not couple the two "
                        "HipYawPitch joints; leave them locked");
    }
  }
  const std::vector<ServoJoint>& servos = model().servo_joints();
  for (size_t i = 0; i < actuated().size(); ++i) {
    BulletJointSpec j;
    for (size_t b = 0; b < merged.size(); ++b) {
      if (merged[b].joint == actuated()[i]) j.body = static_cast<int>(b);
    }
    if (j.body < 0) throw std::logic_error("actuated joint without a merged body");
    j.servo = servos[i].servo;
    j.lower = servos[i].lower;
    j.upper = servos[i].upper;
    spec.joints.push_back(j);
  }
  spec.geometry = &Geometry();
  spec.sole_boxes = SoleBoxesFromCorners(Geometry(), HasSoleBoxes(urdf), kSoleBoxHeight);
  spec.terrain = &terrain();
  spec.settings = config_.bullet;
  spec.gravity = config_.gravity;
  return spec;
}

void BulletEngine::Start(const std::vector<double>& pose, double friction_scale) {
  world_.reset();
  world_ = std::make_unique<BulletWorld>(spec_, pose, config_.contact.mu_static * friction_scale);
  world_->Lift(-LowestSolePoint());
  steps_ = 0;
  ResetCommands(pose);
  torques_.assign(n_, 0.0);
  q_before_.assign(n_, 0.0);
  work_meter().Reset();
  foot_force_[0] = foot_force_[1] = 0;
}

double BulletEngine::LowestSolePoint() const {
  double lowest = 1e9;
  auto point = [&](int body, double x, double y, double z) {
    const std::array<double, 7> f = world_->BodyFramePose(body);
    const btTransform t(btQuaternion(f[4], f[5], f[6], f[3]), btVector3(f[0], f[1], f[2]));
    const btVector3 p = t * btVector3(x, y, z);
    return p.z() - terrain().HeightAt(p.x());
  };
  if (!spec_.sole_boxes.empty()) {
    for (const SoleBox& b : spec_.sole_boxes) {
      for (int c = 0; c < 4; ++c) {
        const double x = b.center[0] + (c & 1 ? b.half[0] : -b.half[0]);
        const double y = b.center[1] + (c & 2 ? b.half[1] : -b.half[1]);
        lowest = std::min(lowest, point(b.body, x, y, b.center[2] - b.half[2]));
      }
    }
    return lowest;
  }
  for (const ModelGeometry::Sphere& s : Geometry().spheres) {
    if (s.foot < 0) continue;
    lowest = std::min(lowest, point(s.body, s.center[0], s.center[1], s.center[2]) - s.radius);
  }
  return lowest;
}

// One Bullet step. A velocity-law joint gets V-REP's position loop as its hinge motor:
// speed clamp(gain e, +-max_speed) held with an impulse up to max_torque x step. A position-law
// joint (the datasheet servo) gets its PD law at the end-of-step speed under the motor line:
// stiff against its two bodies' inertia (the light ankle links, where the law taken at the
// start-of-step speed is unstable at a millisecond), as a row solved with the contacts;
// otherwise as a torque pair, its end-of-step speed predicted from those two bodies.
void BulletEngine::Step() {
  for (int i = 0; i < n_; ++i) {
    const ServoSettings& s = spec_.joints[i].servo;
    const double q = world_->JointQ(i);
    q_before_[i] = q;
    if (s.law == ServoLaw::kVelocity) {
      const double v = std::clamp(s.speed_gain * (targets()[i] - q), -s.max_speed, s.max_speed);
      world_->hinge(i).enableAngularMotor(true, v, s.max_torque * h_);
      continue;
    }
    const double u = world_->JointU(i), e = targets()[i] - q;
    const std::array<double, 2> bounds = ServoTorqueBounds(s, u);
    const double gain = s.kp * h_ + s.kd, inverse_inertia = world_->JointInverseInertia(i);
    const bool implicit = h_ * gain * inverse_inertia * kImplicitRowMixing > 1.0;
    world_->servo_row(i)->Set(s.kp, s.kd, e, h_, inverse_inertia, bounds, implicit);
    torques_[i] = 0;
    if (implicit) continue;
    const double tau = std::clamp((s.kp * e - gain * u) / (1.0 + h_ * gain * inverse_inertia),
                                  bounds[0], bounds[1]);
    const std::array<double, 3> a = world_->JointAxis(i);
    const btVector3 t = tau * btVector3(a[0], a[1], a[2]);
    world_->hinge(i).getRigidBodyB().applyTorque(t);
    world_->hinge(i).getRigidBodyA().applyTorque(-t);
    torques_[i] = tau;
  }
  if (PushActive(Now())) {
    btRigidBody& torso = world_->body(0);
    torso.applyForce(btVector3(push()[0], push()[1], push()[2]),
                     world_->BodyFrameOrigin(0) - torso.getCenterOfMassPosition());
  }
  if (world_->world().stepSimulation(h_, 1, h_) != 1) {
    throw std::logic_error("Bullet: a step did not run exactly one internal step");
  }
  ++steps_;
  for (int i = 0; i < n_; ++i) {
    // The motor (and limit) row's impulse over the step: the joint torque V-REP reports.
    if (spec_.joints[i].servo.law == ServoLaw::kVelocity) {
      torques_[i] = world_->hinge(i).getAppliedImpulse() / h_;
    } else {
      torques_[i] += world_->servo_row(i)->Torque();
    }
    // Bullet reports hinge angles in (-pi, pi]: a step never turns a joint by half a turn.
    double dq = world_->JointQ(i) - q_before_[i];
    if (dq > kPi) dq -= 2 * kPi;
    if (dq < -kPi) dq += 2 * kPi;
    work_meter().Add(torques_[i], dq);
  }
}

bool BulletEngine::StateFinite() const {
  for (int b = 0; b < world_->body_count(); ++b) {
    const btRigidBody& body = world_->body(b);
    const btVector3& p = body.getCenterOfMassPosition();
    const btVector3& v = body.getLinearVelocity();
    const btVector3& w = body.getAngularVelocity();
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k]) || !(std::abs(v[k]) <= 1e3) || !(std::abs(w[k]) <= 1e3)) {
        return false;
      }
    }
  }
  return true;
}

TorsoState BulletEngine::Torso() const {
  TorsoState t;
  const std::array<double, 7> x = world_->BodyFramePose(0);
  const std::array<double, 3> v = world_->BodyFrameVelocity(0);
  const btVector3& w = world_->body(0).getAngularVelocity();
  for (int i = 0; i < 3; ++i) {
    t.position[i] = x[i];
    t.velocity[i] = v[i];
    t.angular[i] = w[i];
  }
  for (int i = 0; i < 4; ++i) t.quaternion[i] = x[3 + i];
  return t;
}

}  // namespace

std::vector<int> BulletTouchingSoleBoxes(const PhysicsEngine& engine) {
  const auto* bullet = dynamic_cast<const BulletEngine*>(&engine);
  return bullet ? bullet->world().TouchingSoleBoxes() : std::vector<int>();
}

std::unique_ptr<PhysicsEngine> MakeBulletEngine(const EnvConfig& config, const UrdfModel& urdf) {
  return std::make_unique<BulletEngine>(config, urdf);
}

}  // namespace walkopt
