// The feet's sphere contact (SphereContactForce, declared in env/simbody/nao_system.h): normal
// spring and damper against the terrain, Coulomb friction with anchors or regularized.
#include <algorithm>
#include <cmath>

#include "env/simbody/nao_system.h"

namespace walkopt {

using SimTK::MobilizedBody;
using SimTK::Transform;
using SimTK::Vec3;

SphereContactForce::SphereContactForce(const SimTK::SimbodyMatterSubsystem& matter,
                                       const Terrain& terrain, std::vector<ContactSphere> spheres,
                                       ContactSettings settings)
    : matter_(matter), terrain_(terrain), spheres_(std::move(spheres)), settings_(settings) {
  ResetAnchors();
}

void SphereContactForce::ResetAnchors() {
  anchors_.assign(spheres_.size(), Vec3(0));
  anchored_.assign(spheres_.size(), 0);
}

void SphereContactForce::UpdateAnchors(const SimTK::State& state) {
  const double mu_s = settings_.mu_static * friction_scale_;
  const double mu_d = settings_.mu_dynamic * friction_scale_;
  for (size_t i = 0; i < spheres_.size(); ++i) {
    const ContactSphere& s = spheres_[i];
    const Vec3 p = matter_.getMobilizedBody(s.body).getBodyTransform(state) * s.station;
    std::array<double, 3> n3;
    const double pen = terrain_.Penetration({p[0], p[1], p[2]}, s.radius, n3);
    if (pen <= 0) {
      anchored_[i] = 0;
      continue;
    }
    const Vec3 n(n3[0], n3[1], n3[2]);
    const Vec3 contact = p - s.radius * n;
    if (!anchored_[i]) {
      anchors_[i] = contact;
      anchored_[i] = 1;
      continue;
    }
    Vec3 d = contact - anchors_[i];
    d -= (~d * n) * n;
    const double stretch = d.norm();
    const double fn = settings_.stiffness * pen;
    if (settings_.tangential_stiffness * stretch > mu_s * fn && stretch > 0) {
      // Sliding: the anchor follows so the spring holds the dynamic friction force.
      anchors_[i] = contact - (mu_d * fn / settings_.tangential_stiffness / stretch) * d;
    }
  }
}

void SphereContactForce::calcForce(const SimTK::State& state,
                                   SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                   SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
  foot_force_[0] = foot_force_[1] = 0;
  const double k = settings_.stiffness;
  const double c = settings_.damping;
  const double mu_s = settings_.mu_static * friction_scale_;
  const double mu_d = settings_.mu_dynamic * friction_scale_;
  const double vt_ref = settings_.transition_velocity;
  for (const ContactSphere& s : spheres_) {
    const MobilizedBody& body = matter_.getMobilizedBody(s.body);
    const Transform& X_GB = body.getBodyTransform(state);
    const Vec3 p = X_GB * s.station;
    std::array<double, 3> n3;
    const double pen = terrain_.Penetration({p[0], p[1], p[2]}, s.radius, n3);
    if (pen <= 0) continue;
    const Vec3 n(n3[0], n3[1], n3[2]);
    const Vec3 v = body.findStationVelocityInGround(state, s.station);
    const double vn = ~v * n;
    const double fn = k * pen - c * vn;  // damper only while penetrating; never pulls
    if (fn <= 0) continue;
    const Vec3 vt = v - vn * n;
    const double speed = vt.norm();
    Vec3 force = fn * n;
    const size_t i = &s - spheres_.data();
    if (anchored_[i]) {
      Vec3 d = (p - s.radius * n) - anchors_[i];
      d -= (~d * n) * n;
      Vec3 ft = -settings_.tangential_stiffness * d - settings_.tangential_damping * vt;
      const double limit = mu_s * fn;
      const double mag = ft.norm();
      if (mag > limit) ft *= limit / mag;
      force += ft;
    } else if (!uses_anchors() && speed > 1e-12) {
      // Regularised Coulomb: linear below vt_ref (no stick-slip discontinuity), static
      // coefficient at vt_ref decaying towards the dynamic one when sliding faster.
      const double mu = speed < vt_ref
                            ? mu_s * speed / vt_ref
                            : mu_d + (mu_s - mu_d) * std::exp(-(speed - vt_ref) / vt_ref);
      force -= (mu * fn / speed) * vt;
    }
    // Force acts at the contact point on the sphere's surface.
    const Vec3 contact_station = s.station + ~X_GB.R() * (-s.radius * n);
    body.applyForceToBodyPoint(state, contact_station, force, body_forces);
    if (s.foot >= 0) foot_force_[s.foot] += force[2];
  }
}

}  // namespace walkopt
