#ifndef WALKOPT_OPTIMIZERS_GAUSSIAN_PROCESS_H_
#define WALKOPT_OPTIMIZERS_GAUSSIAN_PROCESS_H_

#include <Eigen/Dense>

namespace walkopt {

// Gaussian-process regression with a Matern-5/2 kernel, for the trust-region Bayesian
// optimizer. The targets are standardized inside; the length scale and the noise ratio are
// chosen on a fixed grid by the profile marginal likelihood (the signal variance has a
// closed-form maximum for each), so a fit is deterministic. With `ard` each coordinate then gets
// its own length scale: the profile likelihood is maximised from the grid's best by L-BFGS
// (NLopt) on its analytic gradient, still deterministic.
class GaussianProcess {
 public:
  explicit GaussianProcess(bool ard = false) : ard_(ard) {}

  // Rows of `x` are points (any scale; the trust-region optimizer passes the unit cube).
  // Needs at least 2 points. Non-finite targets must be replaced by the caller.
  void Fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y);

  // Posterior of the latent function at the rows of `points`, in the units of y: the mean and
  // the full covariance (for joint Thompson samples).
  void Posterior(const Eigen::MatrixXd& points, Eigen::VectorXd* mean,
                 Eigen::MatrixXd* covariance) const;

  // The isotropic length scale (with ard: the grid's best, where the ARD fit started).
  double length_scale() const { return length_scale_; }
  // One per coordinate; all equal to length_scale() unless ard.
  const Eigen::VectorXd& length_scales() const { return length_scales_; }
  double noise_ratio() const { return noise_ratio_; }  // noise variance / signal variance
  double log_likelihood() const { return log_likelihood_; }

  // k(r) / signal variance for distance r and length scale l.
  static double Matern52(double r, double l);

 private:
  Eigen::MatrixXd Kernel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) const;
  void FitArd(const Eigen::VectorXd& ys);  // from the grid's isotropic best

  bool ard_ = false;
  Eigen::MatrixXd x_;
  Eigen::VectorXd length_scales_;
  double y_mean_ = 0;
  double y_scale_ = 1;
  double length_scale_ = 0.5;
  double noise_ratio_ = 1e-3;
  double signal_variance_ = 1;  // of the standardized targets
  double log_likelihood_ = 0;
  Eigen::LLT<Eigen::MatrixXd> chol_;  // of K + noise I (standardized units / signal variance)
  Eigen::VectorXd alpha_;             // (K + noise I)^-1 y_standardized
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_GAUSSIAN_PROCESS_H_
