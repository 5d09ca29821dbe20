#ifndef WALKOPT_ENV_SERVO_LINE_H_
#define WALKOPT_ENV_SERVO_LINE_H_

// The motor's torque-speed line (ServoSettings::line) as the bounds of a position servo's
// torque, shared by the engines that apply the PD law joint by joint.

#include <algorithm>
#include <array>

#include "env/env_config.h"

namespace walkopt {

// Lower and upper torque bound (N m) at joint speed u: 1 - u/w0 .. -1 - u/w0 of the stall
// torque, capped at +-1 (full torque for braking). Past the no-load speed the DC line brakes
// (back-EMF); `braking_scale` divides that braking part (its slope taken at the end-of-step speed,
// as Simbody's diagonal solve does; 1: taken at u). The cutoff line stops at zero.
inline std::array<double, 2> ServoTorqueBounds(const ServoSettings& s, double u,
                                               double braking_scale = 1.0) {
  const double w = u / s.no_load_speed;
  double hi = std::min(1.0, 1.0 - w);
  double lo = std::max(-1.0, -1.0 - w);
  if (s.line == ServoLine::kDc) {
    if (hi < 0) hi = std::max(-1.0, hi / braking_scale);
    if (lo > 0) lo = std::min(1.0, lo / braking_scale);
  } else {
    hi = std::max(hi, 0.0);
    lo = std::min(lo, 0.0);
  }
  return {lo * s.max_torque, hi * s.max_torque};
}

}  // namespace walkopt

#endif  // WALKOPT_ENV_SERVO_LINE_H_
