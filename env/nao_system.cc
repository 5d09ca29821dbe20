#include "env/nao_system.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "env/config_reader.h"

namespace walkopt {

using SimTK::Inertia;
using SimTK::Mat33;
using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

Vec3 ToVec3(const Vec3d& v) { return Vec3(v[0], v[1], v[2]); }

Rotation FromRpy(const Vec3d& rpy) {
  // URDF: fixed-axis roll about x, then pitch about y, then yaw about z.
  return Rotation(rpy[2], SimTK::ZAxis) * Rotation(rpy[1], SimTK::YAxis) *
         Rotation(rpy[0], SimTK::XAxis);
}

// Rotation whose z axis is the joint axis: Simbody's Pin turns about its frames' z axes.
Rotation AxisFrame(const Vec3d& axis) {
  return Rotation(SimTK::UnitVec3(ToVec3(axis)), SimTK::ZAxis);
}

Mat33 Skew2(const Vec3& c) {
  // c.c I - c c^T: the parallel-axis term per unit mass.
  // Element by element: Simbody's Mat expression here trips GCC 12's -Warray-bounds.
  const double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  Mat33 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = (i == j ? cc : 0.0) - c[i] * c[j];
  }
  return m;
}

bool IsCoupledPartner(const std::string& joint, const std::vector<std::string>& actuated) {
  return joint == "RHipYawPitch" &&
         std::find(actuated.begin(), actuated.end(), "LHipYawPitch") != actuated.end();
}

}  // namespace

struct NaoSystem::BodyBuild {
  std::string name;
  int parent = -1;
  const UrdfJoint* joint = nullptr;
  Transform X_parent_joint;  // joint origin frame in the parent body's frame
  double mass = 0;
  Vec3 first_moment{0};
  Mat33 inertia_origin{0};  // about the body origin, body axes
  std::vector<ContactSphere> spheres;
  struct PlacedLink {
    const UrdfLink* link;
    Transform X_body_link;
    std::vector<Vec3> child_joints;  // in the body frame
  };
  std::vector<PlacedLink> links;  // the URDF links merged into this body (for drawing)
};

void NaoSystem::CheckActuated(const UrdfModel& urdf, const EnvConfig& config) {
  for (const auto& name : config.actuated) {
    const UrdfJoint* j = urdf.FindJoint(name);
    if (!j || j->type == "fixed") {
      throw ConfigError(urdf.file + ": robot.joint[" + name +
                        "]: actuated joint is not a movable joint of the URDF");
    }
    if (name == "RHipYawPitch") {
      throw ConfigError(urdf.file +
                        ": robot.joint[RHipYawPitch]: coupled to LHipYawPitch "
                        "(one motor); actuate LHipYawPitch instead");
    }
  }
}

NaoSystem::NaoSystem(const UrdfModel& urdf, const EnvConfig& config)
    : matter_(system_), forces_(system_), terrain_(config.terrain), config_(config) {
  SimTK::Force::Gravity(forces_, matter_, -SimTK::ZAxis, config.gravity);
  CheckActuated(urdf, config);
  total_mass_ = urdf.TotalMass();

  std::vector<BodyBuild> bodies(1);
  bodies[0].name = urdf.RootLink();
  AddSubtree(urdf, bodies[0].name, 0, Transform(), bodies);
  std::vector<ContactSphere> spheres;
  const std::map<std::string, MobilizedBodyIndex> joint_body = AddBodies(bodies, spheres);
  AddGeometry(bodies);
  for (const ContactSphere& c : spheres) {
    // Mobilized bodies were added in `bodies` order after Ground: body b has index b + 1.
    geometry_.spheres.push_back({static_cast<int>(c.body) - 1,
                                 {c.station[0], c.station[1], c.station[2]},
                                 c.radius,
                                 c.foot});
  }
  const std::vector<ServoForce::Joint> servo_joints = AddActuatedJoints(urdf, joint_body);

  contact_ = new SphereContactForce(matter_, terrain_, spheres, config.contact);
  SimTK::Force::Custom(forces_, contact_);
  servos_ = new ServoForce(matter_, servo_joints);
  SimTK::Force::Custom(forces_, servos_);
  push_ = new PushForce(matter_, torso_index_);
  SimTK::Force::Custom(forces_, push_);
  system_.realizeTopology();
  zero_pose_height_ = ZeroPoseHeight(spheres);
}

// The torso is free, every other body hangs from its parent on a pin; returns each joint's
// body and collects the contact spheres with their bodies.
std::map<std::string, MobilizedBodyIndex> NaoSystem::AddBodies(
    const std::vector<BodyBuild>& bodies, std::vector<ContactSphere>& spheres) {
  std::vector<MobilizedBodyIndex> index(bodies.size());
  std::map<std::string, MobilizedBodyIndex> joint_body;
  for (size_t b = 0; b < bodies.size(); ++b) {
    const BodyBuild& bb = bodies[b];
    const Vec3 com = bb.mass > 0 ? bb.first_moment / bb.mass : Vec3(0);
    SimTK::Body::Rigid body(SimTK::MassProperties(bb.mass, com, Inertia(bb.inertia_origin)));
    if (b == 0) {
      MobilizedBody::Free torso(matter_.Ground(), Transform(), body, Transform());
      index[b] = torso.getMobilizedBodyIndex();
    } else {
      const Rotation R = AxisFrame(bb.joint->axis);
      MobilizedBody::Pin pin(matter_.updMobilizedBody(index[bb.parent]),
                             Transform(bb.X_parent_joint.R() * R, bb.X_parent_joint.p()), body,
                             Transform(R, Vec3(0)));
      index[b] = pin.getMobilizedBodyIndex();
      joint_body[bb.joint->name] = index[b];
    }
    body_names_.push_back(bb.name);
    merged_.push_back(Describe(bb, com));
    for (ContactSphere s : bb.spheres) {
      s.body = index[b];
      spheres.push_back(s);
    }
  }
  torso_index_ = index[0];
  return joint_body;
}

// The actuated joints' limits, initial angles and servos; one motor drives both HipYawPitch
// joints, so q_R = q_L is a constraint.
std::vector<ServoForce::Joint> NaoSystem::AddActuatedJoints(
    const UrdfModel& urdf, const std::map<std::string, MobilizedBodyIndex>& joint_body) {
  std::vector<ServoForce::Joint> servo_joints;
  for (const auto& name : config_.actuated) {
    const UrdfJoint* j = urdf.FindJoint(name);
    actuated_.push_back(name);
    actuated_bodies_.push_back(joint_body.at(name));
    lower_.push_back(j->lower);
    upper_.push_back(j->upper);
    auto it = config_.initial_pose.find(name);
    initial_.push_back(
        std::clamp(it == config_.initial_pose.end() ? 0.0 : it->second, j->lower, j->upper));
    servo_joints.push_back({joint_body.at(name), config_.ServoFor(name), j->lower, j->upper});
  }
  if (joint_body.count("RHipYawPitch")) {
    SimTK::Vector coefficients(3);
    coefficients[0] = 1;
    coefficients[1] = -1;
    coefficients[2] = 0;
    std::vector<MobilizedBodyIndex> coupled = {joint_body.at("RHipYawPitch"),
                                               joint_body.at("LHipYawPitch")};
    std::vector<SimTK::MobilizerQIndex> qs = {SimTK::MobilizerQIndex(0), SimTK::MobilizerQIndex(0)};
    SimTK::Constraint::CoordinateCoupler(matter_, new SimTK::Function::Linear(coefficients),
                                         coupled, qs);
  }
  return servo_joints;
}

// Torso origin above the soles with every joint at zero (straight legs).
double NaoSystem::ZeroPoseHeight(const std::vector<ContactSphere>& spheres) const {
  SimTK::State s = system_.getDefaultState();
  system_.realize(s, SimTK::Stage::Position);
  double lowest = 1e9;
  for (const auto& c : spheres) {
    if (c.foot < 0) continue;
    const Vec3 p = matter_.getMobilizedBody(c.body).findStationLocationInGround(s, c.station);
    lowest = std::min(lowest, p[2] - c.radius);
  }
  return -lowest;
}

MergedBody NaoSystem::Describe(const BodyBuild& bb, const Vec3& com) {
  MergedBody m;
  m.name = bb.name;
  m.parent = bb.parent;
  m.mass = bb.mass;
  m.com = {com[0], com[1], com[2]};
  const Mat33 I = bb.inertia_origin - bb.mass * Skew2(com);
  m.inertia_com = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
  m.axis = {0, 0, 1};
  m.position = {0, 0, 0};
  m.quaternion = {1, 0, 0, 0};
  if (bb.joint) {
    m.joint = bb.joint->name;
    m.axis = bb.joint->axis;
    const Vec3& p = bb.X_parent_joint.p();
    const SimTK::Quaternion q = bb.X_parent_joint.R().convertRotationToQuaternion();
    m.position = {p[0], p[1], p[2]};
    m.quaternion = {q[0], q[1], q[2], q[3]};
  }
  return m;
}

void NaoSystem::AddSubtree(const UrdfModel& urdf, const std::string& link_name, int body,
                           const Transform& X_body_link, std::vector<BodyBuild>& bodies) const {
  const UrdfLink* link = urdf.FindLink(link_name);
  const size_t placed = bodies[body].links.size();
  {
    BodyBuild& bb = bodies[body];
    const Rotation& R = X_body_link.R();
    const Vec3 com = X_body_link * ToVec3(link->com);
    const auto& ic = link->inertia_com;
    // URDF stores the tensor elements (products with their minus sign included).
    const Mat33 I_link(ic[0], ic[3], ic[4], ic[3], ic[1], ic[5], ic[4], ic[5], ic[2]);
    bb.mass += link->mass;
    bb.first_moment += link->mass * com;
    bb.inertia_origin += R * I_link * ~R + link->mass * Skew2(com);
    bb.links.push_back({link, X_body_link, {}});
    for (const UrdfSphere& s : link->spheres) {
      int foot = -1;
      if (link_name == "l_ankle") foot = 0;
      if (link_name == "r_ankle") foot = 1;
      bb.spheres.push_back({MobilizedBodyIndex(), X_body_link * ToVec3(s.center), s.radius, foot});
    }
  }
  for (const UrdfJoint* j : urdf.ChildJoints(link_name)) {
    const Transform X_link_joint(FromRpy(j->origin_rpy), ToVec3(j->origin_xyz));
    const Transform X_body_joint = X_body_link * X_link_joint;
    bodies[body].links[placed].child_joints.push_back(X_body_joint.p());
    const bool movable = j->type != "fixed";
    const bool actuated = movable && (std::find(config_.actuated.begin(), config_.actuated.end(),
                                                j->name) != config_.actuated.end() ||
                                      IsCoupledPartner(j->name, config_.actuated));
    if (actuated) {
      BodyBuild child;
      child.name = j->child;
      child.parent = body;
      child.joint = j;
      child.X_parent_joint = X_body_joint;
      bodies.push_back(child);
      const int child_index = static_cast<int>(bodies.size()) - 1;
      AddSubtree(urdf, j->child, child_index, Transform(), bodies);
    } else {
      double angle = 0;
      if (movable) {
        auto it = config_.initial_pose.find(j->name);
        if (it != config_.initial_pose.end()) angle = std::clamp(it->second, j->lower, j->upper);
      }
      const Rotation R_axis = AxisFrame(j->axis);
      const Transform X_locked(R_axis * Rotation(angle, SimTK::ZAxis) * ~R_axis, Vec3(0));
      AddSubtree(urdf, j->child, body, X_body_joint * X_locked, bodies);
    }
  }
}

void NaoSystem::AddGeometry(const std::vector<BodyBuild>& bodies) {
  for (size_t b = 0; b < bodies.size(); ++b) {
    const int body = static_cast<int>(b);
    geometry_.bodies.push_back(bodies[b].name);
    for (const BodyBuild::PlacedLink& placed : bodies[b].links) {
      const UrdfLink& link = *placed.link;
      const Vec3 origin = placed.X_body_link.p();
      for (const Vec3& joint : placed.child_joints) {
        geometry_.segments.push_back(
            {body, {origin[0], origin[1], origin[2]}, {joint[0], joint[1], joint[2]}});
      }
      if (link.mass < 1e-3) continue;  // massless dummy links have no size
      // A solid box of mass m has I_xx = m (y^2 + z^2) / 12, so y^2 + z^2 = 12 I_xx / m and
      // x^2 = 6 (I_yy + I_zz - I_xx) / m; the link's products of inertia are ignored.
      const auto& ic = link.inertia_com;
      const double k = 6.0 / link.mass;
      auto edge = [&](double a, double b, double c) {
        return std::clamp(std::sqrt(std::max(0.0, k * (b + c - a))), 0.01, 0.3);
      };
      const Vec3 center = placed.X_body_link * ToVec3(link.com);
      const SimTK::Quaternion q = placed.X_body_link.R().convertRotationToQuaternion();
      geometry_.boxes.push_back(
          {body,
           link.name,
           {center[0], center[1], center[2]},
           {q[0], q[1], q[2], q[3]},
           {edge(ic[0], ic[1], ic[2]), edge(ic[1], ic[0], ic[2]), edge(ic[2], ic[0], ic[1])}});
    }
  }
}

const MobilizedBody& NaoSystem::torso() const { return matter_.getMobilizedBody(torso_index_); }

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
