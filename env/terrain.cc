#include "env/terrain.h"

#include <cmath>


namespace walkopt {
constexpr double kPi = 3.14159265358979323846;

Terrain::Terrain(const TerrainSettings& settings)
    : ramp_(settings.type == "ramp"),
      x0_(settings.ramp_start_x),
      angle_(settings.ramp_angle_deg * kPi / 180.0),
      sin_(std::sin(angle_)),
      cos_(std::cos(angle_)) {}

double Terrain::HeightAt(double x) const {
  if (!ramp_ || x <= x0_) return 0.0;
  return (x - x0_) * std::tan(angle_);
}

double Terrain::Penetration(const std::array<double, 3>& p, double r,
                            std::array<double, 3>& normal) const {
  // Flat face: signed distance = z.
  double best = r - p[2];
  normal = {0, 0, 1};
  if (ramp_) {
    // Ramp face through (x0, 0) with normal (-sin, 0, cos).
    const double d = -(p[0] - x0_) * sin_ + p[2] * cos_;
    const double pen = r - d;
    // The flat face only exists for x < x0 and the ramp face for x > x0; near the kink the
    // deeper penetration wins, which is exact for an uphill (convex-down) kink.
    if (angle_ >= 0 ? pen > best : (p[0] > x0_ && pen > best)) {
      best = pen;
      normal = {-sin_, 0, cos_};
    }
  }
  return best;
}

}  // namespace walkopt
