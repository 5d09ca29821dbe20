// The servo, joint-stop and push forces of the Simbody engine (env/simbody/nao_system.h).
#include <algorithm>
#include <array>
#include <cmath>

#include "env/servo_line.h"
#include "env/servo_solver.h"
#include "env/simbody/nao_system.h"

namespace walkopt {

using SimTK::MobilizedBody;
using SimTK::Vec3;

ServoForce::ServoForce(const SimTK::SimbodyMatterSubsystem& matter, std::vector<Joint> joints)
    : matter_(matter),
      joints_(std::move(joints)),
      targets_(joints_.size(), 0.0),
      torques_(joints_.size(), 0.0) {}

double ServoForce::DiagonalServoTorque(size_t i, double q, double u) const {
  const ServoSettings& s = joints_[i].servo;
  double tau = s.kp * (targets_[i] - q) - s.kd * u;
  if (step_ > 0) {
    tau = (s.kp * (targets_[i] - q) - (s.kp * step_ + s.kd) * u) /
          (1.0 + (s.kp * step_ + s.kd) * step_ / inertia_[i]);
  }
  // The motor's torque-speed line bounds the torque (ServoSettings::line). Past the no-load
  // speed the DC line's back-EMF braking, its slope (stall / w0, a damping) taken at the
  // end-of-step speed as the PD is: explicit, it is unstable on light joints at 2 ms.
  const double k = step_ > 0 ? 1.0 + step_ * s.max_torque / (s.no_load_speed * inertia_[i]) : 1.0;
  const std::array<double, 2> bounds = ServoTorqueBounds(s, u, k);
  tau = std::clamp(tau, bounds[0], bounds[1]);
  torques_[i] = tau;
  return tau;
}

void ServoForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                           SimTK::Vector_<Vec3>&, SimTK::Vector& mobility_forces) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    const MobilizedBody& body = matter_.getMobilizedBody(joints_[i].body);
    const ServoSettings& s = joints_[i].servo;
    const double q = body.getOneQ(state, SimTK::MobilizerQIndex(0));
    const double u = body.getOneU(state, SimTK::MobilizerUIndex(0));
    if (applied_) {
      body.applyOneMobilityForce(state, SimTK::MobilizerUIndex(0), torques_[i] + stops_[i],
                                 mobility_forces);
      continue;
    }
    const double tau = DiagonalServoTorque(i, q, u);
    // Mechanical stop, at the end-of-step state with the joint's own effective inertia.
    const Joint& j = joints_[i];
    const StopLaw law = JointStop(s, q, j.lower, j.upper, step_);
    const double stop =
        step_ > 0 ? (law.c + law.d * u) / (1.0 - law.d * step_ / inertia_[i]) : law.c + law.d * u;
    body.applyOneMobilityForce(state, SimTK::MobilizerUIndex(0), tau + stop, mobility_forces);
  }
}

void PushForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                          SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
  if (state.getTime() > until_) return;
  matter_.getMobilizedBody(torso_).applyBodyForce(state, SimTK::SpatialVec(Vec3(0), force_),
                                                  body_forces);
}

}  // namespace walkopt
