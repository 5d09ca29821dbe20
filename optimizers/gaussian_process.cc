#include "optimizers/gaussian_process.h"

#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

namespace walkopt {
namespace {

// Grids of the fit. Length scales span a tenth of a trust region's smallest side to several
// unit-cube diagonals; noise ratios from nearly exact to mostly noise (walking scores are).
constexpr double kLengthScales[] = {0.02, 0.035, 0.06, 0.1, 0.16, 0.25, 0.4, 0.63, 1.0, 1.6, 2.5};
constexpr double kNoiseRatios[] = {1e-4, 1e-3, 1e-2, 0.05, 0.2, 0.5};
constexpr double kJitter = 1e-8;
// Bounds and effort of the ARD fit: length scales from half the smallest grid value to far
// beyond the unit cube (a coordinate that does not matter), noise ratios as on the grid and more.
constexpr double kArdMinLength = 0.01;
constexpr double kArdMaxLength = 20.0;
constexpr double kArdMinNoise = 1e-6;
constexpr double kArdMaxNoise = 2.0;
constexpr int kArdMaxLikelihoodEvaluations = 100;

// Negative profile log likelihood of an ARD Matern-5/2 GP and its gradient in the log length
// scales and the log noise ratio: d ll = 1/2 tr((a a' / s2 - K^-1) dK), a = K^-1 y.
struct ArdLikelihood {
  const Eigen::MatrixXd* x;
  const Eigen::VectorXd* y;
  double best_value = std::numeric_limits<double>::infinity();
  std::vector<double> best_theta;

  double operator()(const std::vector<double>& theta, std::vector<double>& grad) {
    const Eigen::Index n = x->rows();
    const Eigen::Index d = x->cols();
    Eigen::VectorXd inverse_length(d);
    for (Eigen::Index i = 0; i < d; ++i) inverse_length[i] = std::exp(-theta[i]);
    const double noise = std::exp(theta[d]);
    const Eigen::MatrixXd scaled = *x * inverse_length.asDiagonal();
    Eigen::MatrixXd r(n, n);
    Eigen::MatrixXd k(n, n);
    for (Eigen::Index a = 0; a < n; ++a) {
      for (Eigen::Index b = 0; b <= a; ++b) {
        r(a, b) = r(b, a) = (scaled.row(a) - scaled.row(b)).norm();
        k(a, b) = k(b, a) = GaussianProcess::Matern52(r(a, b), 1.0);
      }
    }
    k.diagonal().array() += noise + kJitter;
    Eigen::LLT<Eigen::MatrixXd> chol(k);
    if (chol.info() != Eigen::Success) {
      if (!grad.empty()) std::fill(grad.begin(), grad.end(), 0.0);
      return 1e100;  // the line search backs off
    }
    const Eigen::VectorXd alpha = chol.solve(*y);
    const double s2 = std::max(y->dot(alpha) / static_cast<double>(n), 1e-12);
    const double log_det = 2.0 * chol.matrixLLT().diagonal().array().log().sum();
    const double value = 0.5 * static_cast<double>(n) * (std::log(s2) + 1.0) + 0.5 * log_det;
    if (!grad.empty()) {
      Eigen::MatrixXd w = -chol.solve(Eigen::MatrixXd::Identity(n, n));
      w.noalias() += alpha * alpha.transpose() / s2;
      // dk/dlog(l_i) = 5/3 (1 + sqrt5 r) exp(-sqrt5 r) (dx_i / l_i)^2.
      Eigen::MatrixXd dk_common(n, n);
      for (Eigen::Index a = 0; a < n; ++a) {
        for (Eigen::Index b = 0; b < n; ++b) {
          const double s = std::sqrt(5.0) * r(a, b);
          dk_common(a, b) = w(a, b) * (5.0 / 3.0) * (1.0 + s) * std::exp(-s);
        }
      }
      for (Eigen::Index i = 0; i < d; ++i) {
        double g = 0;
        for (Eigen::Index a = 0; a < n; ++a) {
          for (Eigen::Index b = 0; b < n; ++b) {
            const double delta = scaled(a, i) - scaled(b, i);
            g += dk_common(a, b) * delta * delta;
          }
        }
        grad[i] = -0.5 * g;  // of the negative log likelihood
      }
      grad[d] = -0.5 * noise * w.trace();
    }
    if (value < best_value) {
      best_value = value;
      best_theta = theta;
    }
    return value;
  }
};

double ArdObjective(const std::vector<double>& theta, std::vector<double>& grad, void* data) {
  return (*static_cast<ArdLikelihood*>(data))(theta, grad);
}

}  // namespace

double GaussianProcess::Matern52(double r, double l) {
  const double s = std::sqrt(5.0) * r / l;
  return (1.0 + s + s * s / 3.0) * std::exp(-s);
}

Eigen::MatrixXd GaussianProcess::Kernel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd k(a.rows(), b.rows());
  if (ard_) {
    const Eigen::VectorXd inverse_length = length_scales_.cwiseInverse();
    const Eigen::MatrixXd sa = a * inverse_length.asDiagonal();
    const Eigen::MatrixXd sb = b * inverse_length.asDiagonal();
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      for (Eigen::Index j = 0; j < b.rows(); ++j) {
        k(i, j) = Matern52((sa.row(i) - sb.row(j)).norm(), 1.0);
      }
    }
    return k;
  }
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    for (Eigen::Index j = 0; j < b.rows(); ++j) {
      k(i, j) = Matern52((a.row(i) - b.row(j)).norm(), length_scale_);
    }
  }
  return k;
}

void GaussianProcess::Fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  const Eigen::Index n = x.rows();
  if (n < 2 || y.size() != n) throw std::invalid_argument("GaussianProcess: needs >= 2 points");
  x_ = x;
  y_mean_ = y.mean();
  const double var = (y.array() - y_mean_).square().sum() / static_cast<double>(n);
  y_scale_ = var > 0 ? std::sqrt(var) : 1.0;
  const Eigen::VectorXd ys = (y.array() - y_mean_) / y_scale_;

  Eigen::MatrixXd distance(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) distance(i, j) = (x.row(i) - x.row(j)).norm();
  }
  double best = -std::numeric_limits<double>::infinity();
  for (double l : kLengthScales) {
    Eigen::MatrixXd k = distance.unaryExpr([l](double r) { return Matern52(r, l); });
    for (double noise : kNoiseRatios) {
      Eigen::MatrixXd kn = k;
      kn.diagonal().array() += noise + kJitter;
      Eigen::LLT<Eigen::MatrixXd> chol(kn);
      if (chol.info() != Eigen::Success) continue;
      const Eigen::VectorXd a = chol.solve(ys);
      // Profile likelihood: the signal variance s2 = y' K^-1 y / n maximises it.
      const double s2 = std::max(ys.dot(a) / static_cast<double>(n), 1e-12);
      const double log_det = 2.0 * chol.matrixLLT().diagonal().array().log().sum();
      const double ll = -0.5 * static_cast<double>(n) * (std::log(s2) + 1.0) - 0.5 * log_det;
      if (ll > best) {
        best = ll;
        length_scale_ = l;
        noise_ratio_ = noise;
        signal_variance_ = s2;
      }
    }
  }
  if (!std::isfinite(best)) throw std::runtime_error("GaussianProcess: no kernel factorised");
  log_likelihood_ = best;
  length_scales_ = Eigen::VectorXd::Constant(x.cols(), length_scale_);
  if (ard_) {
    FitArd(ys);
    return;
  }
  Eigen::MatrixXd kn = distance.unaryExpr([this](double r) { return Matern52(r, length_scale_); });
  kn.diagonal().array() += noise_ratio_ + kJitter;
  chol_.compute(kn);
  alpha_ = chol_.solve(ys);
}

void GaussianProcess::FitArd(const Eigen::VectorXd& ys) {
  const Eigen::Index d = x_.cols();
  ArdLikelihood likelihood{&x_, &ys, std::numeric_limits<double>::infinity(), {}};
  std::vector<double> theta(d + 1, std::log(length_scale_));
  theta[d] = std::log(std::max(noise_ratio_, kArdMinNoise));
  std::vector<double> lower(d + 1, std::log(kArdMinLength));
  std::vector<double> upper(d + 1, std::log(kArdMaxLength));
  lower[d] = std::log(kArdMinNoise);
  upper[d] = std::log(kArdMaxNoise);
  nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(d + 1));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(ArdObjective, &likelihood);
  opt.set_maxeval(kArdMaxLikelihoodEvaluations);
  opt.set_ftol_rel(1e-7);
  double value = 0;
  try {
    opt.optimize(theta, value);
  } catch (const std::exception&) {
    // Round-off or a failed line search: keep the best point the search evaluated.
  }
  if (likelihood.best_theta.empty() || !(likelihood.best_value < -log_likelihood_)) {
    likelihood.best_theta.assign(d + 1, std::log(length_scale_));  // the grid's best stands
    likelihood.best_theta[d] = std::log(noise_ratio_);
  } else {
    log_likelihood_ = -likelihood.best_value;
  }
  for (Eigen::Index i = 0; i < d; ++i) length_scales_[i] = std::exp(likelihood.best_theta[i]);
  noise_ratio_ = std::exp(likelihood.best_theta[d]);
  Eigen::MatrixXd kn = Kernel(x_, x_);
  kn.diagonal().array() += noise_ratio_ + kJitter;
  chol_.compute(kn);
  alpha_ = chol_.solve(ys);
  signal_variance_ = std::max(ys.dot(alpha_) / static_cast<double>(x_.rows()), 1e-12);
}

void GaussianProcess::Posterior(const Eigen::MatrixXd& points, Eigen::VectorXd* mean,
                                Eigen::MatrixXd* covariance) const {
  const Eigen::MatrixXd ks = Kernel(points, x_);  // m x n
  *mean = (ks * alpha_).array() * y_scale_ + y_mean_;
  const Eigen::MatrixXd v = chol_.matrixL().solve(ks.transpose());  // n x m
  Eigen::MatrixXd c = Kernel(points, points);
  c.noalias() -= v.transpose() * v;
  *covariance = c * (signal_variance_ * y_scale_ * y_scale_);
}

}  // namespace walkopt
