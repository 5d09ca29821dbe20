#ifndef WALKOPT_ENV_TERRAIN_H_
#define WALKOPT_ENV_TERRAIN_H_

#include <array>

#include "env/env_config.h"

namespace walkopt {

// Ground surface: flat (z = 0), or flat up to ramp_start_x followed by an uphill plane along
// +x. The solid is the region below max(0, slope), so at the kink a point is tested against
// whichever face it penetrates more.
class Terrain {
 public:
  explicit Terrain(const TerrainSettings& settings);

  // Penetration depth of a sphere of radius r centred at p (> 0 when in contact) and the
  // outward unit normal of the face it touches.
  double Penetration(const std::array<double, 3>& p, double r,
                     std::array<double, 3>& normal) const;
  double HeightAt(double x) const;
  bool is_ramp() const { return ramp_; }
  double ramp_start_x() const { return x0_; }
  double slope_angle() const { return angle_; }

 private:
  bool ramp_;
  double x0_;
  double angle_;
  double sin_, cos_;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_TERRAIN_H_
