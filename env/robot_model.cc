#include "env/robot_model.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "base/config_reader.h"

namespace walkopt {
namespace {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

// The merge's arithmetic is spelled out element by element in one fixed order: each sum
// left to right, ((a0 b0 + a1 b1) + a2 b2), the order SimTK's small matrices use. Every engine
// then gets the bits the reference (Simbody) build has always had; Eigen's own products sum in
// another order and would move the last bits, and with them every replay.
Mat3 Mul(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  }
  return r;
}

Mat3 MulTransposed(const Mat3& a, const Mat3& b) {  // a b^T
  Mat3 r;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) r(i, j) = a(i, 0) * b(j, 0) + a(i, 1) * b(j, 1) + a(i, 2) * b(j, 2);
  }
  return r;
}

Vec3 Apply(const Mat3& R, const Vec3& v) {
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = R(i, 0) * v[0] + R(i, 1) * v[1] + R(i, 2) * v[2];
  return r;
}

Vec3 Plus(const Vec3& a, const Vec3& b) { return Vec3(a[0] + b[0], a[1] + b[1], a[2] + b[2]); }

Vec3 ToVec3(const Vec3d& v) { return Vec3(v[0], v[1], v[2]); }

Vec3 Cross(const Vec3& a, const Vec3& b) {
  return Vec3(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

Vec3 Normalized(const Vec3& v) {
  double sum = 0;
  for (int i = 0; i < 3; ++i) sum += v[i] * v[i];
  const double norm = std::sqrt(sum);
  return Vec3(v[0] / norm, v[1] / norm, v[2] / norm);
}

// A rigid frame: rotation and origin in the outer frame.
struct Frame {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
};

Frame Compose(const Frame& a, const Frame& b) {
  return {Mul(a.R, b.R), Plus(a.p, Apply(a.R, b.p))};
}
Vec3 Station(const Frame& X, const Vec3& v) { return Plus(X.p, Apply(X.R, v)); }

Mat3 AboutX(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}

Mat3 AboutY(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Mat3 AboutZ(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

// URDF: fixed-axis roll about x, then pitch about y, then yaw about z.
Mat3 FromRpy(const Vec3d& rpy) { return Mul(Mul(AboutZ(rpy[2]), AboutY(rpy[1])), AboutX(rpy[0])); }

// A rotation whose z axis is the joint axis (x: the axis crossed with the coordinate axis it
// is farthest from, y: z cross x), as a pin turning about its frames' z axes has it.
Mat3 AxisFrame(const Vec3d& axis) {
  const Vec3 z = Normalized(ToVec3(axis));
  const Vec3 u = z.cwiseAbs();
  const int farthest = u[0] <= u[1] ? (u[0] <= u[2] ? 0 : 2) : (u[1] <= u[2] ? 1 : 2);
  const Vec3 x = Normalized(Cross(z, Vec3::Unit(farthest)));
  const Vec3 y = Normalized(Cross(z, x));
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

// Spurrier's method from the largest of the trace and the diagonal; w >= 0.
std::array<double, 4> ToQuaternion(const Mat3& R) {
  double tr = 0;
  for (int i = 0; i < 3; ++i) tr += R(i, i);
  std::array<double, 4> q;
  if (tr >= R(0, 0) && tr >= R(1, 1) && tr >= R(2, 2)) {
    q = {1 + tr, R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)};
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    q = {R(2, 1) - R(1, 2), 1 - (tr - 2 * R(0, 0)), R(0, 1) + R(1, 0), R(0, 2) + R(2, 0)};
  } else if (R(1, 1) >= R(2, 2)) {
    q = {R(0, 2) - R(2, 0), R(0, 1) + R(1, 0), 1 - (tr - 2 * R(1, 1)), R(1, 2) + R(2, 1)};
  } else {
    q = {R(1, 0) - R(0, 1), R(0, 2) + R(2, 0), R(1, 2) + R(2, 1), 1 - (tr - 2 * R(2, 2))};
  }
  double sum = 0;
  for (double v : q) sum += v * v;
  double scale = std::sqrt(sum);
  if (q[0] < 0) scale = -scale;
  for (double& v : q) v /= scale;
  return q;
}

// c.c I - c c^T: the parallel-axis term per unit mass.
Mat3 Skew2(const Vec3& c) {
  const double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  Mat3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = (i == j ? cc : 0.0) - c[i] * c[j];
  }
  return m;
}

std::array<double, 3> ToArray(const Vec3& v) { return {v[0], v[1], v[2]}; }
std::array<double, 9> RowMajor(const Mat3& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}

bool IsCoupledPartner(const std::string& joint, const std::vector<std::string>& actuated) {
  return joint == "RHipYawPitch" &&
         std::find(actuated.begin(), actuated.end(), "LHipYawPitch") != actuated.end();
}

void CheckActuated(const UrdfModel& urdf, const EnvConfig& config) {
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

}  // namespace

// The merge: each body's mass, first moment and inertia about its origin summed over its
// links, the contact spheres and the drawing shapes placed in its frame.
struct RobotModel::Build {
  struct PlacedLink {
    const UrdfLink* link;
    Frame X_body_link;
    std::vector<Vec3> child_joints;  // in the body frame
  };
  struct Body {
    std::string name;
    int parent = -1;
    const UrdfJoint* joint = nullptr;
    Frame X_parent_joint;  // joint origin frame in the parent body's frame
    double mass = 0;
    Vec3 first_moment = Vec3::Zero();
    Mat3 inertia_origin = Mat3::Zero();  // about the body origin, body axes
    std::vector<ModelGeometry::Sphere> spheres;
    std::vector<PlacedLink> links;  // the URDF links merged into this body
  };

  Build(const UrdfModel& urdf, const EnvConfig& config) : urdf(urdf), config(config) {}
  void AddLink(const UrdfLink& link, int body, const Frame& X_body_link);
  void AddSubtree(const std::string& link, int body, const Frame& X_body_link);
  MergedBody Describe(const Body& b) const;
  void AddGeometry(ModelGeometry& geometry) const;

  const UrdfModel& urdf;
  const EnvConfig& config;
  std::vector<Body> bodies;
};

void RobotModel::Build::AddLink(const UrdfLink& link, int body, const Frame& X_body_link) {
  Body& bb = bodies[body];
  const Mat3& R = X_body_link.R;
  const Vec3 com = Station(X_body_link, ToVec3(link.com));
  const auto& ic = link.inertia_com;
  // URDF stores the tensor elements (products with their minus sign included).
  Mat3 I_link;
  I_link << ic[0], ic[3], ic[4], ic[3], ic[1], ic[5], ic[4], ic[5], ic[2];
  bb.mass += link.mass;
  bb.first_moment += link.mass * com;
  bb.inertia_origin += MulTransposed(Mul(R, I_link), R) + link.mass * Skew2(com);
  bb.links.push_back({&link, X_body_link, {}});
  for (const UrdfSphere& s : link.spheres) {
    int foot = -1;
    if (link.name == "l_ankle") foot = 0;
    if (link.name == "r_ankle") foot = 1;
    bb.spheres.push_back({body, ToArray(Station(X_body_link, ToVec3(s.center))), s.radius, foot});
  }
}

void RobotModel::Build::AddSubtree(const std::string& link_name, int body,
                                   const Frame& X_body_link) {
  const size_t placed = bodies[body].links.size();
  AddLink(*urdf.FindLink(link_name), body, X_body_link);
  const std::vector<std::string>& actuated = config.actuated;
  for (const UrdfJoint* j : urdf.ChildJoints(link_name)) {
    const Frame X_body_joint =
        Compose(X_body_link, Frame{FromRpy(j->origin_rpy), ToVec3(j->origin_xyz)});
    bodies[body].links[placed].child_joints.push_back(X_body_joint.p);
    const bool movable = j->type != "fixed";
    const bool pin =
        movable && (std::find(actuated.begin(), actuated.end(), j->name) != actuated.end() ||
                    IsCoupledPartner(j->name, actuated));
    if (pin) {
      Body child;
      child.name = j->child;
      child.parent = body;
      child.joint = j;
      child.X_parent_joint = X_body_joint;
      bodies.push_back(child);
      AddSubtree(j->child, static_cast<int>(bodies.size()) - 1, Frame());
      continue;
    }
    double angle = 0;
    if (movable) {
      auto it = config.initial_pose.find(j->name);
      if (it != config.initial_pose.end()) angle = std::clamp(it->second, j->lower, j->upper);
    }
    const Mat3 R_axis = AxisFrame(j->axis);
    const Frame X_locked{MulTransposed(Mul(R_axis, AboutZ(angle)), R_axis), Vec3::Zero()};
    AddSubtree(j->child, body, Compose(X_body_joint, X_locked));
  }
}

MergedBody RobotModel::Build::Describe(const Body& b) const {
  Vec3 com = Vec3::Zero();
  if (b.mass > 0) {
    for (int i = 0; i < 3; ++i) com[i] = b.first_moment[i] / b.mass;
  }
  MergedBody m;
  m.name = b.name;
  m.parent = b.parent;
  m.mass = b.mass;
  m.com = ToArray(com);
  const Mat3 I = b.inertia_origin - b.mass * Skew2(com);
  m.inertia_com = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
  m.inertia_origin = RowMajor(b.inertia_origin);
  m.axis = {0, 0, 1};
  m.position = {0, 0, 0};
  m.quaternion = {1, 0, 0, 0};
  m.rotation = RowMajor(Mat3::Identity());
  if (b.joint) {
    m.joint = b.joint->name;
    m.axis = b.joint->axis;
    m.position = ToArray(b.X_parent_joint.p);
    m.quaternion = ToQuaternion(b.X_parent_joint.R);
    m.rotation = RowMajor(b.X_parent_joint.R);
  }
  return m;
}

void RobotModel::Build::AddGeometry(ModelGeometry& geometry) const {
  for (size_t b = 0; b < bodies.size(); ++b) {
    const int body = static_cast<int>(b);
    geometry.bodies.push_back(bodies[b].name);
    for (const PlacedLink& placed : bodies[b].links) {
      const UrdfLink& link = *placed.link;
      const std::array<double, 3> origin = ToArray(placed.X_body_link.p);
      for (const Vec3& joint : placed.child_joints) {
        geometry.segments.push_back({body, origin, ToArray(joint)});
      }
      if (link.mass < 1e-3) continue;  // massless dummy links have no size
      // A solid box of mass m has I_xx = m (y^2 + z^2) / 12, so y^2 + z^2 = 12 I_xx / m and
      // x^2 = 6 (I_yy + I_zz - I_xx) / m; the link's products of inertia are ignored.
      const auto& ic = link.inertia_com;
      const double k = 6.0 / link.mass;
      auto edge = [&](double a, double b, double c) {
        return std::clamp(std::sqrt(std::max(0.0, k * (b + c - a))), 0.01, 0.3);
      };
      geometry.boxes.push_back(
          {body,
           link.name,
           ToArray(Station(placed.X_body_link, ToVec3(link.com))),
           ToQuaternion(placed.X_body_link.R),
           {edge(ic[0], ic[1], ic[2]), edge(ic[1], ic[0], ic[2]), edge(ic[2], ic[0], ic[1])}});
    }
  }
}

RobotModel::RobotModel(const UrdfModel& urdf, const EnvConfig& config) {
  CheckActuated(urdf, config);
  total_mass_ = urdf.TotalMass();
  Build build(urdf, config);
  build.bodies.resize(1);
  build.bodies[0].name = urdf.RootLink();
  build.AddSubtree(build.bodies[0].name, 0, Frame());
  build.AddGeometry(geometry_);
  for (const Build::Body& b : build.bodies) {
    body_names_.push_back(b.name);
    bodies_.push_back(build.Describe(b));
    geometry_.spheres.insert(geometry_.spheres.end(), b.spheres.begin(), b.spheres.end());
    coupled_ |= b.joint && b.joint->name == "RHipYawPitch";
  }
  AddActuatedJoints(urdf, config);
}

void RobotModel::AddActuatedJoints(const UrdfModel& urdf, const EnvConfig& config) {
  for (const auto& name : config.actuated) {
    const UrdfJoint* j = urdf.FindJoint(name);
    int body = 0;
    while (body + 1 < static_cast<int>(bodies_.size()) && bodies_[body].joint != name) ++body;
    actuated_.push_back(name);
    lower_.push_back(j->lower);
    upper_.push_back(j->upper);
    auto it = config.initial_pose.find(name);
    initial_.push_back(
        std::clamp(it == config.initial_pose.end() ? 0.0 : it->second, j->lower, j->upper));
    servo_joints_.push_back({name, body, config.ServoFor(name), j->lower, j->upper});
  }
}

}  // namespace walkopt
