#include "env/simbody/nao_system.h"

#include <algorithm>

namespace walkopt {

using SimTK::Inertia;
using SimTK::Mat33;
using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

Vec3 ToVec3(const std::array<double, 3>& v) { return Vec3(v[0], v[1], v[2]); }

Mat33 ToMat33(const std::array<double, 9>& m) {
  return Mat33(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
}

// Rotation whose z axis is the joint axis: Simbody's Pin turns about its frames' z axes.
Rotation AxisFrame(const std::array<double, 3>& axis) {
  return Rotation(SimTK::UnitVec3(ToVec3(axis)), SimTK::ZAxis);
}

}  // namespace

NaoSystem::NaoSystem(const RobotModel& model, const Terrain& terrain, const EnvConfig& config)
    : matter_(system_), forces_(system_), terrain_(terrain) {
  SimTK::Force::Gravity(forces_, matter_, -SimTK::ZAxis, config.gravity);
  AddBodies(model);
  std::vector<ContactSphere> spheres;
  for (const ModelGeometry::Sphere& s : model.Geometry().spheres) {
    spheres.push_back({bodies_[s.body], ToVec3(s.center), s.radius, s.foot});
  }
  std::vector<ServoForce::Joint> servo_joints;
  for (const ServoJoint& j : model.servo_joints()) {
    actuated_bodies_.push_back(bodies_[j.body]);
    servo_joints.push_back({bodies_[j.body], j.servo, j.lower, j.upper});
  }
  if (model.coupled_hip_yaw_pitch()) AddHipYawPitchCoupler(model);

  contact_ = new SphereContactForce(matter_, terrain_, spheres, config.contact);
  SimTK::Force::Custom(forces_, contact_);
  servos_ = new ServoForce(matter_, servo_joints);
  SimTK::Force::Custom(forces_, servos_);
  push_ = new PushForce(matter_, bodies_[0]);
  SimTK::Force::Custom(forces_, push_);
  system_.realizeTopology();
  zero_pose_height_ = ZeroPoseHeight();
}

// The torso is free, every other body hangs from its parent on a pin, with the model's mass
// properties (inertia about the body origin, as Simbody takes it).
void NaoSystem::AddBodies(const RobotModel& model) {
  for (const MergedBody& m : model.merged_bodies()) {
    SimTK::Body::Rigid body(
        SimTK::MassProperties(m.mass, ToVec3(m.com), Inertia(ToMat33(m.inertia_origin))));
    if (m.parent < 0) {
      MobilizedBody::Free torso(matter_.Ground(), Transform(), body, Transform());
      bodies_.push_back(torso.getMobilizedBodyIndex());
      continue;
    }
    const Rotation R = AxisFrame(m.axis);
    const Rotation R_parent_joint(ToMat33(m.rotation), true);
    MobilizedBody::Pin pin(matter_.updMobilizedBody(bodies_[m.parent]),
                           Transform(R_parent_joint * R, ToVec3(m.position)), body,
                           Transform(R, Vec3(0)));
    bodies_.push_back(pin.getMobilizedBodyIndex());
  }
}

// One motor drives both HipYawPitch joints: q_R = q_L.
void NaoSystem::AddHipYawPitchCoupler(const RobotModel& model) {
  MobilizedBodyIndex left, right;
  const std::vector<MergedBody>& bodies = model.merged_bodies();
  for (size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].joint == "LHipYawPitch") left = bodies_[b];
    if (bodies[b].joint == "RHipYawPitch") right = bodies_[b];
  }
  SimTK::Vector coefficients(3);
  coefficients[0] = 1;
  coefficients[1] = -1;
  coefficients[2] = 0;
  std::vector<MobilizedBodyIndex> coupled = {right, left};
  std::vector<SimTK::MobilizerQIndex> qs = {SimTK::MobilizerQIndex(0), SimTK::MobilizerQIndex(0)};
  SimTK::Constraint::CoordinateCoupler(matter_, new SimTK::Function::Linear(coefficients), coupled,
                                       qs);
}

// Torso origin above the soles with every joint at zero (straight legs).
double NaoSystem::ZeroPoseHeight() const {
  SimTK::State s = system_.getDefaultState();
  system_.realize(s, SimTK::Stage::Position);
  double lowest = 1e9;
  for (const auto& c : contact_->spheres()) {
    if (c.foot < 0) continue;
    const Vec3 p = matter_.getMobilizedBody(c.body).findStationLocationInGround(s, c.station);
    lowest = std::min(lowest, p[2] - c.radius);
  }
  return -lowest;
}

const MobilizedBody& NaoSystem::torso() const { return matter_.getMobilizedBody(bodies_[0]); }

void NaoSystem::Pose(SimTK::State& state, const std::vector<double>& angles) const {
  for (size_t i = 0; i < actuated_bodies_.size(); ++i) {
    const MobilizedBody& b = matter_.getMobilizedBody(actuated_bodies_[i]);
    b.setOneQ(state, SimTK::MobilizerQIndex(0), angles[i]);
    b.setOneU(state, SimTK::MobilizerUIndex(0), 0.0);
  }
  torso().setQToFitTransform(state, Transform(Vec3(0, 0, 1.0)));
  torso().setUToFitVelocity(state, SimTK::SpatialVec(Vec3(0), Vec3(0)));
  system_.realize(state, SimTK::Stage::Position);
  double lowest = 1e9;
  for (const auto& c : contact_->spheres()) {
    if (c.foot < 0) continue;
    const Vec3 p = matter_.getMobilizedBody(c.body).findStationLocationInGround(state, c.station);
    lowest = std::min(lowest, p[2] - c.radius - terrain_.HeightAt(p[0]));
  }
  torso().setQToFitTransform(state, Transform(Vec3(0, 0, 1.0 - lowest)));
  system_.realize(state, SimTK::Stage::Position);
}

}  // namespace walkopt
