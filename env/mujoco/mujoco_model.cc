#include "env/mujoco/mujoco_model.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace walkopt {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Full precision: the two engines must get the same numbers.
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <typename List>
std::string Nums(const List& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + Num(v[i]);
  return s;
}

void WriteBody(const RobotModel& model, int b, int depth, std::ostringstream& xml) {
  const MergedBody& m = model.merged_bodies()[b];
  const std::string pad(2 * depth, ' ');
  xml << pad << "<body name=\"" << m.name << "\" pos=\"" << Nums(m.position) << "\" quat=\""
      << Nums(m.quaternion) << "\">\n";
  if (m.parent < 0) {
    xml << pad << "  <freejoint name=\"root\"/>\n";
  } else {
    xml << pad << "  <joint name=\"" << m.joint << "\" type=\"hinge\" axis=\"" << Nums(m.axis)
        << "\" limited=\"false\"/>\n";
  }
  xml << pad << "  <inertial pos=\"" << Nums(m.com) << "\" mass=\"" << Num(m.mass)
      << "\" fullinertia=\"" << Nums(m.inertia_com) << "\"/>\n";
  const std::vector<ModelGeometry::Sphere>& spheres = model.Geometry().spheres;
  for (size_t i = 0; i < spheres.size(); ++i) {
    if (spheres[i].body != b) continue;
    xml << pad << "  <geom name=\"sphere" << i << "\" type=\"sphere\" size=\""
        << Num(spheres[i].radius) << "\" pos=\"" << Nums(spheres[i].center) << "\"/>\n";
  }
  for (size_t c = 0; c < model.merged_bodies().size(); ++c) {
    if (model.merged_bodies()[c].parent == b) WriteBody(model, static_cast<int>(c), depth + 1, xml);
  }
  xml << pad << "</body>\n";
}

}  // namespace

std::string MujocoModelXml(const RobotModel& model, const EnvConfig& config) {
  std::ostringstream xml;
  const double mu = config.contact.mu_static;
  const MujocoSettings& m = config.mujoco;
  xml << "<mujoco model=\"nao\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" "
         "boundinertia=\"0\"/>\n"
      << "  <option timestep=\"" << Num(config.integrator.step) << "\" gravity=\"0 0 "
      << Num(-config.gravity) << "\" integrator=\"Euler\" cone=\"" << m.cone << "\" impratio=\""
      << Num(m.impratio) << "\" noslip_iterations=\"" << m.noslip_iterations
      << "\"/>\n"
      // Robot geoms touch the terrain only (contype 0: never each other); every geom, the
      // terrain's too, has the same solref and solimp, so a contact gets exactly those.
      << "  <default><geom contype=\"0\" conaffinity=\"1\" condim=\"3\" friction=\"" << Num(mu)
      << " 0 0\" solref=\"" << Nums(m.solref) << "\" solimp=\"" << Nums(m.solimp)
      << "\"/></default>\n"
      << "  <worldbody>\n"
      << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"1\" "
         "conaffinity=\"0\"/>\n";
  if (config.terrain.type == "ramp") {
    // Uphill along +x: the plane's normal tilted back by the ramp angle about y.
    const double angle = config.terrain.ramp_angle_deg * kPi / 180.0;
    xml << "    <geom name=\"ramp\" type=\"plane\" size=\"0 0 1\" contype=\"1\" conaffinity=\"0\" "
           "pos=\""
        << Num(config.terrain.ramp_start_x) << " 0 0\" euler=\"0 " << Num(-angle) << " 0\"/>\n";
  }
  WriteBody(model, 0, 2, xml);
  xml << "  </worldbody>\n";
  bool coupled = false;
  for (const MergedBody& m : model.merged_bodies()) coupled |= m.joint == "RHipYawPitch";
  if (coupled) {  // one motor drives both HipYawPitch joints: q_R = q_L
    xml << "  <equality><joint joint1=\"RHipYawPitch\" joint2=\"LHipYawPitch\"/></equality>\n";
  }
  xml << "</mujoco>\n";
  return xml.str();
}

}  // namespace walkopt
