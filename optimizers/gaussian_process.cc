#include "optimizers/gaussian_process.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace walkopt {
namespace {

// Grids of the fit. Length scales span a tenth of a trust region's smallest side to several
// unit-cube diagonals; noise ratios from nearly exact to mostly noise (walking scores are).
constexpr double kLengthScales[] = {0.02, 0.035, 0.06, 0.1, 0.16, 0.25, 0.4, 0.63, 1.0, 1.6, 2.5};
constexpr double kNoiseRatios[] = {1e-4, 1e-3, 1e-2, 0.05, 0.2, 0.5};
constexpr double kJitter = 1e-8;

}  // namespace

double GaussianProcess::Matern52(double r, double l) {
  const double s = std::sqrt(5.0) * r / l;
  return (1.0 + s + s * s / 3.0) * std::exp(-s);
}

Eigen::MatrixXd GaussianProcess::Kernel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd k(a.rows(), b.rows());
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
  Eigen::MatrixXd kn = distance.unaryExpr([this](double r) { return Matern52(r, length_scale_); });
  kn.diagonal().array() += noise_ratio_ + kJitter;
  chol_.compute(kn);
  alpha_ = chol_.solve(ys);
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
