#include "env/terrain.h"

#include <gtest/gtest.h>

#include <cmath>

namespace walkopt {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(TerrainTest, FlatGroundIsThePlaneZEqualsZero) {
  Terrain flat(TerrainSettings{});
  std::array<double, 3> n;
  EXPECT_DOUBLE_EQ(flat.Penetration({3.0, 1.0, 0.004}, 0.005, n), 0.001);
  EXPECT_EQ(n[2], 1.0);
  EXPECT_LT(flat.Penetration({3.0, 1.0, 0.01}, 0.005, n), 0);
  EXPECT_EQ(flat.HeightAt(10), 0);
}

TEST(TerrainTest, RampRisesAtItsAngleAfterItsStart) {
  TerrainSettings s;
  s.type = "ramp";
  s.ramp_angle_deg = 5;
  s.ramp_start_x = 1.0;
  Terrain ramp(s);
  EXPECT_EQ(ramp.HeightAt(0.5), 0);
  EXPECT_NEAR(ramp.HeightAt(3.0), 2.0 * std::tan(5 * kDeg), 1e-12);
  // A sphere resting on the slope touches it along the slope's normal, so gravity's
  // component along the surface is g sin(5 deg), pointing back down the ramp.
  const double x = 3.0;
  const double r = 0.01;
  std::array<double, 3> n;
  const double z = ramp.HeightAt(x) + r / std::cos(5 * kDeg);
  EXPECT_NEAR(ramp.Penetration({x, 0, z}, r, n), 0.0, 1e-12);
  EXPECT_NEAR(n[0], -std::sin(5 * kDeg), 1e-12);
  EXPECT_NEAR(n[2], std::cos(5 * kDeg), 1e-12);
  // Gravity (0, 0, -g) splits into -g cos along the normal and g sin along the surface.
  const double g_along_surface = -9.81 * n[0];
  EXPECT_NEAR(std::abs(g_along_surface), 9.81 * std::sin(5 * kDeg), 1e-12);
  // Before the ramp the flat face holds.
  EXPECT_NEAR(ramp.Penetration({0.5, 0, 0.005}, 0.01, n), 0.005, 1e-12);
  EXPECT_EQ(n[0], 0.0);
}

}  // namespace
}  // namespace walkopt
