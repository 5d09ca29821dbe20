#include "env/urdf_model.h"

#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "base/config_reader.h"

namespace walkopt {
namespace {

class UrdfParser {
 public:
  explicit UrdfParser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const {
    throw ConfigError(file_ + ": " + where + ": " + what);
  }

  Vec3d ParseVec3(const char* text, const std::string& where, Vec3d fallback) const {
    if (!text) return fallback;
    std::istringstream in(text);
    Vec3d v{};
    if (!(in >> v[0] >> v[1] >> v[2]) || !std::isfinite(v[0] + v[1] + v[2])) {
      Fail(where, "expected three finite numbers, got '" + std::string(text) + "'");
    }
    return v;
  }

  double ParseDouble(const tinyxml2::XMLElement* e, const char* attr, const std::string& where,
                     double fallback) const {
    if (!e || !e->Attribute(attr)) return fallback;
    double v;
    if (e->QueryDoubleAttribute(attr, &v) != tinyxml2::XML_SUCCESS || !std::isfinite(v)) {
      Fail(where + "." + attr,
           "expected a finite number, got '" + std::string(e->Attribute(attr)) + "'");
    }
    return v;
  }

  // A physical inertia matrix is symmetric positive semi-definite and its principal moments obey
  // the triangle inequality; Simbody asserts on the first and integrates nonsense without the
  // second, far from the file that caused it.
  void CheckInertia(const std::array<double, 6>& i, const std::string& where) const {
    for (double v : i) {
      if (!std::isfinite(v)) Fail(where, "every entry must be a finite number");
    }
    const double xx = i[0], yy = i[1], zz = i[2], xy = i[3], xz = i[4], yz = i[5];
    const double scale = std::max({xx, yy, zz, 1e-30});
    const double tol = 1e-9 * scale;
    const double det =
        xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
    if (xx < 0 || yy < 0 || zz < 0 || xx * yy - xy * xy < -tol * scale ||
        xx * zz - xz * xz < -tol * scale || yy * zz - yz * yz < -tol * scale ||
        det < -tol * scale * scale) {
      Fail(where, "not positive semi-definite");
    }
    if (xy == 0 && xz == 0 && yz == 0 &&
        (xx > yy + zz + tol || yy > xx + zz + tol || zz > xx + yy + tol)) {
      Fail(where, "violates the triangle inequality (each moment <= the sum of the others)");
    }
  }

  UrdfLink ParseLink(const tinyxml2::XMLElement* e) const {
    UrdfLink link;
    const char* name = e->Attribute("name");
    if (!name) Fail("robot.link", "link without a name");
    link.name = name;
    const std::string where = "robot.link[" + link.name + "]";
    if (const auto* inertial = e->FirstChildElement("inertial")) {
      const auto* mass = inertial->FirstChildElement("mass");
      if (!mass) Fail(where + ".inertial", "missing <mass>");
      link.mass = ParseDouble(mass, "value", where + ".inertial.mass", 0);
      if (!(link.mass >= 0 && std::isfinite(link.mass))) {
        Fail(where + ".inertial.mass", "must be a finite number >= 0");
      }
      if (const auto* origin = inertial->FirstChildElement("origin")) {
        link.com = ParseVec3(origin->Attribute("xyz"), where + ".inertial.origin.xyz", {});
        const Vec3d rpy = ParseVec3(origin->Attribute("rpy"), where + ".inertial.origin.rpy", {});
        if (rpy[0] != 0 || rpy[1] != 0 || rpy[2] != 0) {
          Fail(where + ".inertial.origin.rpy", "rotated inertial frames are not supported");
        }
      }
      const auto* in = inertial->FirstChildElement("inertia");
      if (!in) Fail(where + ".inertial", "missing <inertia>");
      const char* keys[] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
      for (int i = 0; i < 6; ++i) {
        link.inertia_com[i] = ParseDouble(in, keys[i], where + ".inertial.inertia", 0);
      }
      CheckInertia(link.inertia_com, where + ".inertial.inertia");
    }
    for (const auto* c = e->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      const auto* geometry = c->FirstChildElement("geometry");
      const auto* sphere = geometry ? geometry->FirstChildElement("sphere") : nullptr;
      if (!sphere) continue;  // only spheres take part in walkopt's contact model
      UrdfSphere s;
      s.name = c->Attribute("name") ? c->Attribute("name") : link.name;
      s.radius = ParseDouble(sphere, "radius", where + ".collision.sphere", 0);
      if (s.radius <= 0) Fail(where + ".collision.sphere.radius", "must be positive");
      if (const auto* origin = c->FirstChildElement("origin")) {
        s.center = ParseVec3(origin->Attribute("xyz"), where + ".collision.origin.xyz", {});
      }
      link.spheres.push_back(s);
    }
    return link;
  }

  UrdfJoint ParseJoint(const tinyxml2::XMLElement* e) const {
    UrdfJoint j;
    const char* name = e->Attribute("name");
    if (!name) Fail("robot.joint", "joint without a name");
    j.name = name;
    const std::string where = "robot.joint[" + j.name + "]";
    j.type = e->Attribute("type") ? e->Attribute("type") : "";
    if (j.type != "revolute" && j.type != "continuous" && j.type != "fixed") {
      Fail(where + ".type", "unsupported joint type '" + j.type + "'");
    }
    const auto* parent = e->FirstChildElement("parent");
    const auto* child = e->FirstChildElement("child");
    if (!parent || !parent->Attribute("link")) Fail(where + ".parent", "missing parent link");
    if (!child || !child->Attribute("link")) Fail(where + ".child", "missing child link");
    j.parent = parent->Attribute("link");
    j.child = child->Attribute("link");
    if (const auto* origin = e->FirstChildElement("origin")) {
      j.origin_xyz = ParseVec3(origin->Attribute("xyz"), where + ".origin.xyz", {});
      j.origin_rpy = ParseVec3(origin->Attribute("rpy"), where + ".origin.rpy", {});
    }
    if (const auto* axis = e->FirstChildElement("axis")) {
      j.axis = ParseVec3(axis->Attribute("xyz"), where + ".axis.xyz", {1, 0, 0});
    }
    const double norm = j.axis[0] * j.axis[0] + j.axis[1] * j.axis[1] + j.axis[2] * j.axis[2];
    if (j.type != "fixed" && norm < 1e-12) Fail(where + ".axis", "zero axis");
    if (const auto* limit = e->FirstChildElement("limit")) {
      j.lower = ParseDouble(limit, "lower", where + ".limit", 0);
      j.upper = ParseDouble(limit, "upper", where + ".limit", 0);
      j.effort = ParseDouble(limit, "effort", where + ".limit", 0);
      j.velocity = ParseDouble(limit, "velocity", where + ".limit", 0);
      if (j.lower > j.upper) Fail(where + ".limit", "lower > upper");
    } else if (j.type == "revolute") {
      Fail(where + ".limit", "revolute joint without <limit>");
    }
    if (const auto* mimic = e->FirstChildElement("mimic")) {
      j.mimic_joint = mimic->Attribute("joint") ? mimic->Attribute("joint") : "";
      j.mimic_multiplier = ParseDouble(mimic, "multiplier", where + ".mimic", 1);
      j.mimic_offset = ParseDouble(mimic, "offset", where + ".mimic", 0);
    }
    return j;
  }

 private:
  std::string file_;
};

// One root, every link reached from it exactly once: a link with two parents, a cycle or a
// detached part would otherwise be dropped or loop in the model builder.
void CheckTree(const UrdfModel& model, const UrdfParser& parser) {
  std::map<std::string, std::string> parent_joint;  // child link -> joint
  std::set<std::string> names;
  for (const auto& l : model.links) {
    if (!names.insert(l.name).second) parser.Fail("robot.link[" + l.name + "]", "duplicate link");
  }
  names.clear();
  for (const auto& j : model.joints) {
    const std::string where = "robot.joint[" + j.name + "]";
    if (!names.insert(j.name).second) parser.Fail(where, "duplicate joint");
    if (!model.FindLink(j.parent)) {
      parser.Fail(where + ".parent", "unknown link '" + j.parent + "'");
    }
    if (!model.FindLink(j.child)) parser.Fail(where + ".child", "unknown link '" + j.child + "'");
    if (!parent_joint.emplace(j.child, j.name).second) {
      parser.Fail(where + ".child", "link '" + j.child + "' already has a parent (joint '" +
                                        parent_joint[j.child] + "')");
    }
  }
  const std::string root = model.RootLink();
  if (root.empty()) parser.Fail("robot", "no root link (the joints form a cycle)");
  std::set<std::string> reached{root};
  std::vector<std::string> todo{root};
  while (!todo.empty()) {
    const std::string link = todo.back();
    todo.pop_back();
    for (const UrdfJoint* j : model.ChildJoints(link)) {
      if (reached.insert(j->child).second) todo.push_back(j->child);
    }
  }
  for (const auto& l : model.links) {
    if (!reached.count(l.name)) {
      parser.Fail("robot.link[" + l.name + "]",
                  "not connected to the root link '" + root + "' (a cycle or a second tree)");
    }
  }
}

}  // namespace

const UrdfLink* UrdfModel::FindLink(const std::string& n) const {
  for (const auto& l : links) {
    if (l.name == n) return &l;
  }
  return nullptr;
}

const UrdfJoint* UrdfModel::FindJoint(const std::string& n) const {
  for (const auto& j : joints) {
    if (j.name == n) return &j;
  }
  return nullptr;
}

std::string UrdfModel::RootLink() const {
  for (const auto& l : links) {
    bool is_child = false;
    for (const auto& j : joints) is_child = is_child || j.child == l.name;
    if (!is_child) return l.name;
  }
  return "";
}

std::vector<const UrdfJoint*> UrdfModel::ChildJoints(const std::string& link) const {
  std::vector<const UrdfJoint*> out;
  for (const auto& j : joints) {
    if (j.parent == link) out.push_back(&j);
  }
  return out;
}

double UrdfModel::TotalMass() const {
  double m = 0;
  for (const auto& l : links) m += l.mass;
  return m;
}

UrdfModel LoadUrdf(const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
    const char* err = doc.ErrorStr();
    throw ConfigError(file + ": cannot read URDF" + (err ? std::string(": ") + err : ""));
  }
  const auto* robot = doc.FirstChildElement("robot");
  if (!robot) throw ConfigError(file + ": robot: missing <robot> element");
  UrdfParser parser(file);
  UrdfModel model;
  model.file = file;
  model.name = robot->Attribute("name") ? robot->Attribute("name") : "";
  for (const auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    model.links.push_back(parser.ParseLink(e));
  }
  for (const auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    model.joints.push_back(parser.ParseJoint(e));
  }
  CheckTree(model, parser);
  return model;
}

}  // namespace walkopt
