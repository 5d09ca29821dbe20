#include "env/servo_solver.h"

#include <algorithm>
#include <cmath>

namespace walkopt {
namespace {

// One linear piece of a joint's torque as a function of its end-of-step speed: c + d u.
struct Piece {
  double c = 0;
  double d = 0;
  int id = 0;  // which piece: the Newton passes stop when no joint changes piece
  double At(double u) const { return c + d * u; }
};

// Upper bound of the torque-speed line at speed u (lower bound: mirrored).
Piece UpperLine(const ServoSettings& s, double u) {
  const double t = s.max_torque;
  const double w0 = s.no_load_speed;
  if (u <= 0) return {t, 0, 1};
  if (s.line == ServoLine::kCutoff) {
    if (u >= w0) return {0, 0, 2};
  } else if (u >= 2 * w0) {
    return {-t, 0, 2};  // back-EMF braking, capped at the stall torque
  }
  return {t, -t / w0, 3};
}

Piece LowerLine(const ServoSettings& s, double u) {
  const Piece p = UpperLine(s, -u);
  return {-p.c, p.d, p.id + 3};
}

// Velocity law: the torque that brings the joint to the commanded speed within a step, so stiff
// that V-REP's motor constraint is matched to 0.1% of the speed; implicit at the end-of-step
// speed, so stable however light the joint.
constexpr double kVelocityTracking = 1000.0;  // N m s/rad

Piece VelocityPiece(const ServoStepJoint& j, double u) {
  const ServoSettings& s = j.servo;
  const double command = std::clamp(s.speed_gain * (j.target - j.q), -s.max_speed, s.max_speed);
  const Piece track{kVelocityTracking * command, -kVelocityTracking, 0};
  if (track.At(u) > s.max_torque) return {s.max_torque, 0, 1};
  if (track.At(u) < -s.max_torque) return {-s.max_torque, 0, 2};
  return track;
}

Piece PieceAt(const ServoStepJoint& j, double h, double u) {
  const ServoSettings& s = j.servo;
  if (s.law == ServoLaw::kVelocity) return VelocityPiece(j, u);
  const Piece pd{s.kp * (j.target - j.q), -(s.kp * h + s.kd), 0};
  const Piece hi = UpperLine(s, u);
  if (pd.At(u) > hi.At(u)) return hi;
  const Piece lo = LowerLine(s, u);
  if (pd.At(u) < lo.At(u)) return lo;
  return pd;
}

// The step t in (0, 1] to F's minimum along the Newton direction: 1 when F still falls there,
// else the root of its slope by 40 halvings.
template <typename Slope>
double LineSearch(const Slope& slope) {
  if (!(slope(1.0) > 0)) return 1.0;
  double lo = 0, hi = 1;
  for (int k = 0; k < 40; ++k) {
    const double t = 0.5 * (lo + hi);
    (slope(t) > 0 ? hi : lo) = t;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

StopLaw JointStop(const ServoSettings& servo, double q, double lower, double upper, double h) {
  const double over = q < lower ? lower - q : (q > upper ? upper - q : 0.0);
  if (over == 0) return {};
  // A velocity servo has no kp: its stop holds the full torque 2 mrad past the limit, as stiff
  // as Bullet's hinge limit is rigid.
  const double k =
      servo.law == ServoLaw::kVelocity ? servo.max_torque / 0.002 : 50.0 * std::max(servo.kp, 10.0);
  const double c = 2.0 * servo.kd + 0.05 * std::sqrt(k);
  return {k * over, -(k * h + c)};
}

ServoStepResult SolveServoStep(const Eigen::MatrixXd& A, double h, const Eigen::VectorXd& u_free,
                               const std::vector<ServoStepJoint>& joints,
                               const Eigen::VectorXd& guess) {
  // The end-of-step speeds minimise the strictly convex
  //   F(u) = (u - u_free)' A^-1 (u - u_free) / (2h) - sum_i integral_0^u_i g_i,
  // since dF/du = A^-1 (u - u_free) / h - g(u) = 0 is the step's equation. Newton on the
  // current pieces gives a descent direction; an exact line search along it (F's slope there
  // is monotone and needs no integral of g) keeps the passes from cycling between pieces,
  // which plain piecewise Newton does on the stiffly coupled leg chain.
  const int n = static_cast<int>(joints.size());
  ServoStepResult result;
  const Eigen::LLT<Eigen::MatrixXd> a_llt(A);
  Eigen::VectorXd u = u_free + h * (A * guess);
  std::vector<Piece> pieces(n);
  std::vector<StopLaw> stops(n);
  for (int i = 0; i < n; ++i) {
    stops[i] = JointStop(joints[i].servo, joints[i].q, joints[i].lower, joints[i].upper, h);
  }
  auto torque_at = [&](const Eigen::VectorXd& v, Eigen::VectorXd& tau) {  // motor + stop
    for (int i = 0; i < n; ++i) {
      tau[i] = PieceAt(joints[i], h, v[i]).At(v[i]) + stops[i].c + stops[i].d * v[i];
    }
  };
  Eigen::VectorXd c(n), tau(n), d(n), w(n), trial(n);
  Eigen::MatrixXd system(n, n);
  constexpr int kMaxPasses = 50;
  for (result.iterations = 1; result.iterations <= kMaxPasses; ++result.iterations) {
    for (int i = 0; i < n; ++i) {
      pieces[i] = PieceAt(joints[i], h, u[i]);
      c[i] = pieces[i].c + stops[i].c;
    }
    // Newton point on these pieces: u = u_free + h A (c + D u).
    system = -h * A;
    for (int i = 0; i < n; ++i) system.col(i) *= pieces[i].d + stops[i].d;
    system.diagonal().array() += 1.0;
    d = system.partialPivLu().solve(u_free + h * (A * c)) - u;
    w = a_llt.solve(d);
    // F's slope along d at u + t d, non-decreasing in t.
    auto slope = [&](double t) {
      trial = u + t * d;
      torque_at(trial, tau);
      return w.dot(trial - u_free) / h - d.dot(tau);
    };
    const double t = LineSearch(slope);
    u += t * d;
    bool same = t == 1.0;
    for (int i = 0; same && i < n; ++i) same = PieceAt(joints[i], h, u[i]).id == pieces[i].id;
    if (same || d.lpNorm<Eigen::Infinity>() < 1e-12) {
      result.converged = true;
      break;
    }
  }
  result.iterations = std::min(result.iterations, kMaxPasses);
  result.torque.resize(n);
  result.stop.resize(n);
  for (int i = 0; i < n; ++i) {
    result.torque[i] = PieceAt(joints[i], h, u[i]).At(u[i]);
    result.stop[i] = stops[i].c + stops[i].d * u[i];
  }
  return result;
}

}  // namespace walkopt
