#ifndef WALKOPT_ENV_TERRAIN_H_
#define WALKOPT_ENV_TERRAIN_H_

#include <array>
#include <vector>

#include "env/env_config.h"

namespace walkopt {

// Ground surface, a profile z = h(x) the same for every y; the solid is the region below it.
//   flat: z = 0.
//   ramp, uphill: flat up to ramp_start_x, then the uphill plane; at the kink a point is
//     tested against whichever face it penetrates more (exact for that concave kink).
//   course, or a downhill ramp: a polyline of faces (the first extended behind x = 0, the
//     last past the finish); a sphere gets the exact distance to the nearest face or vertex,
//     so a crest (convex kink) pushes along the line from the vertex.
class Terrain {
 public:
  explicit Terrain(const TerrainSettings& settings);

  // Penetration depth of a sphere of radius r centred at p (> 0 when in contact) and the
  // outward unit normal of the surface it touches.
  double Penetration(const std::array<double, 3>& p, double r, std::array<double, 3>& normal) const;
  double HeightAt(double x) const;
  // Slope (rad, > 0 rising along +x) of the face under x.
  double SlopeAt(double x) const;
  bool is_ramp() const { return ramp_; }
  bool is_course() const { return course_; }
  double ramp_start_x() const { return x0_; }
  double slope_angle() const { return angle_; }
  // Course: x of the finish (the end of the last segment), and the distance along the surface
  // from x = a to x = b (negative when b < a).
  double finish_x() const;
  double SurfaceDistance(double a, double b) const;
  // The polyline's vertices (x, z): the start of each face, then the finish. Flat ground and
  // the uphill ramp have none.
  const std::vector<std::array<double, 2>>& vertices() const { return vertices_; }
  // The top faces of the static slabs an engine builds a polyline terrain from, one per face
  // (x0, z0, x1, z1): the first extended `far` m behind its start, the last `far` m past the
  // finish. A crest is then a convex edge between two slabs, a dip their overlap. Empty for
  // flat ground and the uphill ramp.
  std::vector<std::array<double, 4>> FaceSlabs(double far) const;

 private:
  double PolylinePenetration(double px, double pz, double r, std::array<double, 3>& normal) const;
  int FaceAt(double x) const;
  double SurfaceAt(double x) const;  // distance along the surface from x = 0

  bool ramp_;
  bool course_;
  double x0_;
  double angle_;
  double sin_, cos_;
  bool polyline_ = false;
  std::vector<std::array<double, 2>> vertices_;
  std::vector<double> face_sin_, face_cos_, face_tan_;
  std::vector<double> surface_;  // distance along the surface at each vertex, from x = 0
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_TERRAIN_H_
