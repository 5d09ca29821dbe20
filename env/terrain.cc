#include "env/terrain.h"

#include <algorithm>
#include <cmath>

namespace walkopt {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The faces of a course: its segments from x = 0; of a downhill ramp: the flat approach then
// the downhill face (which extends past its nominal end).
std::vector<TerrainSegment> Faces(const TerrainSettings& s) {
  if (s.type == "course") return s.segments;
  return {{s.ramp_start_x, 0.0}, {1.0, s.ramp_angle_deg}};
}

}  // namespace

namespace {

struct NamedCourseEntry {
  const char* name;
  std::vector<TerrainSegment> segments;
};

// Each slope 3 m or more along its surface, flats of 2 m between them.
const std::vector<NamedCourseEntry>& Courses() {
  static const std::vector<NamedCourseEntry> courses = {
      {"hill", {{2, 0}, {3, 5}, {2, 0}, {3, -5}, {2, 0}}},
      {"valley", {{2, 0}, {3, -5}, {2, 0}, {3, 5}, {2, 0}}},
      {"long_hill", {{2, 0}, {6, 5}, {3, 0}, {6, -5}, {2, 0}}},
      {"rolling", {{2, 0}, {3, 3}, {3, -3}, {3, 5}, {3, -5}, {2, 0}}},
  };
  return courses;
}

}  // namespace

const std::vector<TerrainSegment>* NamedCourse(const std::string& name) {
  for (const NamedCourseEntry& c : Courses()) {
    if (name == c.name) return &c.segments;
  }
  return nullptr;
}

std::vector<std::string> CourseNames() {
  std::vector<std::string> names;
  for (const NamedCourseEntry& c : Courses()) names.push_back(c.name);
  return names;
}

Terrain::Terrain(const TerrainSettings& settings)
    : ramp_(settings.type == "ramp"),
      course_(settings.type == "course"),
      x0_(settings.ramp_start_x),
      angle_(settings.ramp_angle_deg * kPi / 180.0),
      sin_(std::sin(angle_)),
      cos_(std::cos(angle_)) {
  polyline_ = course_ || (ramp_ && angle_ < 0);
  if (!polyline_) return;
  std::array<double, 2> at = {0.0, 0.0};
  double surface = 0.0;
  for (const TerrainSegment& s : Faces(settings)) {
    const double a = s.angle_deg * kPi / 180.0;
    vertices_.push_back(at);
    surface_.push_back(surface);
    face_sin_.push_back(std::sin(a));
    face_cos_.push_back(std::cos(a));
    face_tan_.push_back(std::tan(a));
    at = {at[0] + s.length * std::cos(a), at[1] + s.length * std::sin(a)};
    surface += s.length;
  }
  vertices_.push_back(at);
  surface_.push_back(surface);
}

int Terrain::FaceAt(double x) const {
  const int faces = static_cast<int>(face_sin_.size());
  int k = 0;
  while (k + 1 < faces && x >= vertices_[k + 1][0]) ++k;
  return k;
}

double Terrain::HeightAt(double x) const {
  if (polyline_) {
    const int k = FaceAt(x);
    return vertices_[k][1] + (x - vertices_[k][0]) * face_tan_[k];
  }
  if (!ramp_ || x <= x0_) return 0.0;
  return (x - x0_) * std::tan(angle_);
}

double Terrain::SlopeAt(double x) const {
  if (polyline_) return std::atan(face_tan_[FaceAt(x)]);
  return ramp_ && x > x0_ ? angle_ : 0.0;
}

double Terrain::finish_x() const { return vertices_.empty() ? 0.0 : vertices_.back()[0]; }

std::vector<std::array<double, 4>> Terrain::FaceSlabs(double far) const {
  std::vector<std::array<double, 4>> slabs;
  const std::vector<std::array<double, 2>>& v = vertices_;
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    double x0 = v[i][0], z0 = v[i][1], x1 = v[i + 1][0], z1 = v[i + 1][1];
    if (i == 0) {  // the first face extends behind the start
      const double t = (z1 - z0) / (x1 - x0);
      z0 -= t * (x0 + far);
      x0 = -far;
    }
    if (i + 2 == v.size()) {  // the last past the finish
      const double t = (z1 - z0) / (x1 - x0);
      z1 += t * far;
      x1 += far;
    }
    slabs.push_back({x0, z0, x1, z1});
  }
  return slabs;
}

double Terrain::SurfaceAt(double x) const {
  if (!polyline_) return ramp_ && x > x0_ ? x0_ + (x - x0_) / cos_ : x;
  const int k = FaceAt(x);
  return surface_[k] + (x - vertices_[k][0]) / face_cos_[k];
}

double Terrain::SurfaceDistance(double a, double b) const { return SurfaceAt(b) - SurfaceAt(a); }

double Terrain::PolylinePenetration(double px, double pz, double r,
                                    std::array<double, 3>& normal) const {
  // Faces are >= 0.5 m long (env_config.cc), so only the face under the sphere and its two
  // neighbours can be nearest.
  const int faces = static_cast<int>(face_sin_.size());
  const int k = FaceAt(px);
  double best = INFINITY, cx = 0, cz = 0;
  int best_face = k;
  for (int f = std::max(0, k - 1); f <= std::min(faces - 1, k + 1); ++f) {
    const double ux = face_cos_[f], uz = face_sin_[f];
    double s = (px - vertices_[f][0]) * ux + (pz - vertices_[f][1]) * uz;
    const double length = (vertices_[f + 1][0] - vertices_[f][0]) / ux;
    if (f > 0) s = std::max(s, 0.0);             // the first face extends behind the start
    if (f < faces - 1) s = std::min(s, length);  // the last one past the finish
    const double qx = vertices_[f][0] + s * ux, qz = vertices_[f][1] + s * uz;
    const double d = std::hypot(px - qx, pz - qz);
    if (d < best) best = d, cx = qx, cz = qz, best_face = f;
  }
  const bool inside = pz < HeightAt(px);
  if (best < 1e-12) {
    normal = {-face_sin_[best_face], 0, face_cos_[best_face]};
    return r;
  }
  const double sign = inside ? -1.0 : 1.0;
  normal = {sign * (px - cx) / best, 0, sign * (pz - cz) / best};
  return inside ? r + best : r - best;
}

double Terrain::Penetration(const std::array<double, 3>& p, double r,
                            std::array<double, 3>& normal) const {
  if (polyline_) return PolylinePenetration(p[0], p[2], r, normal);
  // Flat face: signed distance = z.
  double best = r - p[2];
  normal = {0, 0, 1};
  if (ramp_) {
    // Ramp face through (x0, 0) with normal (-sin, 0, cos); the flat face only exists for
    // x < x0 and the ramp face for x > x0: near the (concave) kink the deeper one wins.
    const double d = -(p[0] - x0_) * sin_ + p[2] * cos_;
    const double pen = r - d;
    if (pen > best) {
      best = pen;
      normal = {-sin_, 0, cos_};
    }
  }
  return best;
}

}  // namespace walkopt
