#include "env/mujoco/mujoco_model.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "env/terrain.h"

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

// The terrain boxes' extent: as Bullet's slabs, 60 m beyond the course's ends, 120 m wide and
// 1 m thick, so no sphere tunnels through a face.
constexpr double kTerrainFar = 60.0, kTerrainHalfWidth = 60.0, kTerrainHalfThickness = 0.5;

struct FaceBox {
  std::array<double, 3> half, center;
  std::array<double, 4> quaternion;  // w x y z
};

FaceBox FaceBoxOf(const std::array<double, 4>& slab) {
  const auto [x0, z0, x1, z1] = slab;
  const double angle = std::atan2(z1 - z0, x1 - x0);
  FaceBox box;
  box.half = {std::hypot(x1 - x0, z1 - z0) / 2, kTerrainHalfWidth, kTerrainHalfThickness};
  // Top face through the slab's ends: the centre is half a thickness below its middle, along
  // the face's normal (-sin, 0, cos); the box's x axis turned up by the face's angle about -y.
  box.center = {(x0 + x1) / 2 + kTerrainHalfThickness * std::sin(angle), 0,
                (z0 + z1) / 2 - kTerrainHalfThickness * std::cos(angle)};
  box.quaternion = {std::cos(angle / 2), 0, -std::sin(angle / 2), 0};
  return box;
}

// The terrain's static geoms (contype 1, conaffinity 0: they touch robot geoms only, never each
// other). Flat ground is the plane z = 0, the uphill ramp that plane and the tilted one from
// ramp_start_x (their union is its solid); a course or a downhill ramp is a box under each
// face, its top face the surface (Terrain::FaceSlabs, the slabs Bullet builds too).
void WriteTerrain(const Terrain& terrain, const TerrainSettings& settings,
                  std::ostringstream& xml) {
  if (!terrain.vertices().empty()) {
    const std::vector<std::array<double, 4>> slabs = terrain.FaceSlabs(kTerrainFar);
    for (size_t i = 0; i < slabs.size(); ++i) {
      const FaceBox box = FaceBoxOf(slabs[i]);
      xml << "    <geom name=\"face" << i << "\" type=\"box\" size=\"" << Nums(box.half)
          << "\" contype=\"1\" conaffinity=\"0\" pos=\"" << Nums(box.center) << "\" quat=\""
          << Nums(box.quaternion) << "\"/>\n";
    }
    return;
  }
  xml << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"1\" "
         "conaffinity=\"0\"/>\n";
  if (settings.type == "ramp") {
    // Uphill along +x: the plane's normal tilted back by the ramp angle about y.
    const double angle = settings.ramp_angle_deg * kPi / 180.0;
    xml << "    <geom name=\"ramp\" type=\"plane\" size=\"0 0 1\" contype=\"1\" conaffinity=\"0\" "
           "pos=\""
        << Num(settings.ramp_start_x) << " 0 0\" euler=\"0 " << Num(-angle) << " 0\"/>\n";
  }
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
      << "  <worldbody>\n";
  WriteTerrain(Terrain(config.terrain), config.terrain, xml);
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
