#ifndef WALKOPT_ENV_URDF_MODEL_H_
#define WALKOPT_ENV_URDF_MODEL_H_

#include <array>
#include <map>
#include <string>
#include <vector>

namespace walkopt {

using Vec3d = std::array<double, 3>;

struct UrdfSphere {
  std::string name;
  Vec3d center{};  // in the link frame
  double radius = 0;
};

struct UrdfLink {
  std::string name;
  double mass = 0;
  Vec3d com{};
  // Inertia about the CoM in link axes (URDF semantics): ixx, iyy, izz, ixy, ixz, iyz.
  std::array<double, 6> inertia_com{};
  std::vector<UrdfSphere> spheres;
};

struct UrdfJoint {
  std::string name;
  std::string type;  // revolute, continuous, fixed
  std::string parent;
  std::string child;
  Vec3d origin_xyz{};
  Vec3d origin_rpy{};
  Vec3d axis{1, 0, 0};
  double lower = 0, upper = 0, effort = 0, velocity = 0;
  std::string mimic_joint;
  double mimic_multiplier = 1, mimic_offset = 0;
};

// A URDF robot as parsed by tinyxml2: links, joints, and the tree between them.
struct UrdfModel {
  std::string name;
  std::string file;
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;

  const UrdfLink* FindLink(const std::string& name) const;
  const UrdfJoint* FindJoint(const std::string& name) const;
  std::string RootLink() const;  // the link that is no joint's child
  std::vector<const UrdfJoint*> ChildJoints(const std::string& link) const;
  double TotalMass() const;
};

// Parses a URDF file. Errors throw ConfigError "file: robot.joint[NAME].axis: what".
UrdfModel LoadUrdf(const std::string& file);

}  // namespace walkopt

#endif  // WALKOPT_ENV_URDF_MODEL_H_
