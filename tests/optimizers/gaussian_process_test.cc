#include "optimizers/gaussian_process.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "optimizers/rng.h"

namespace walkopt {
namespace {

// A GP fitted to 40 points of a smooth 2-D function, with or without noise.
struct Fitted {
  Eigen::MatrixXd x{40, 2};
  Eigen::VectorXd y{40};
  GaussianProcess gp;
};

Fitted FitSample(double noise) {
  Fitted f;
  Rng rng(3);
  for (int k = 0; k < 40; ++k) {
    f.x(k, 0) = rng.Uniform();
    f.x(k, 1) = rng.Uniform();
    f.y[k] = std::sin(3 * f.x(k, 0)) + f.x(k, 1) * f.x(k, 1) + noise * rng.Normal();
  }
  f.gp.Fit(f.x, f.y);
  return f;
}

struct Prediction {
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
};

Prediction Predict(const GaussianProcess& gp, const Eigen::MatrixXd& points) {
  Prediction p;
  gp.Posterior(points, &p.mean, &p.cov);
  return p;
}

TEST(GaussianProcessTest, InterpolatesASmoothFunction) {
  const Fitted f = FitSample(0.0);
  Eigen::MatrixXd probe(2, 2);
  probe << 0.5, 0.5, f.x(0, 0), f.x(0, 1);
  const Prediction p = Predict(f.gp, probe);
  EXPECT_NEAR(p.mean[0], std::sin(1.5) + 0.25, 0.02);  // between the data
  EXPECT_NEAR(p.mean[1], f.y[0], 1e-3);                // at a data point
  EXPECT_LT(p.cov(1, 1), 1e-4);
  EXPECT_GT(p.cov(0, 0), p.cov(1, 1));
  EXPECT_LE(f.gp.noise_ratio(), 1e-3);  // exact data: the smallest noise on the grid wins
}

TEST(GaussianProcessTest, NoisyDataGetAGreaterNoiseRatioAndWiderPosterior) {
  const Fitted f = FitSample(0.3);
  EXPECT_GE(f.gp.noise_ratio(), 0.05);
  // The data point's own value is not trusted exactly.
  EXPECT_GT(Predict(f.gp, f.x.topRows(1)).cov(0, 0), 1e-3);
}

TEST(GaussianProcessTest, FarFromTheDataThePosteriorIsThePrior) {
  const Fitted f = FitSample(0.0);
  Eigen::MatrixXd far(1, 2);
  far << 50.0, 50.0;
  const Prediction p = Predict(f.gp, far);
  EXPECT_NEAR(p.mean[0], f.y.mean(), 1e-6);
  EXPECT_GT(p.cov(0, 0), 0.1 * (f.y.array() - f.y.mean()).square().mean());
}

// A 4-D function of its first coordinate only: the ARD fit gives that coordinate a short
// length scale and the other three long ones, explains the data better than the isotropic
// grid's best, and predicts better between the points.
TEST(GaussianProcessTest, ArdFindsTheCoordinatesThatMatter) {
  Rng rng(11);
  Eigen::MatrixXd x(60, 4);
  Eigen::VectorXd y(60);
  auto f = [](double x0) { return std::sin(6 * x0); };
  for (int k = 0; k < 60; ++k) {
    for (int i = 0; i < 4; ++i) x(k, i) = rng.Uniform();
    y[k] = f(x(k, 0));
  }
  GaussianProcess iso;
  iso.Fit(x, y);
  GaussianProcess ard(true);
  ard.Fit(x, y);
  const Eigen::VectorXd& l = ard.length_scales();
  for (int i = 1; i < 4; ++i) EXPECT_GT(l[i], 5 * l[0]) << "coordinate " << i;
  EXPECT_GT(ard.log_likelihood(), iso.log_likelihood() + 10);
  EXPECT_EQ(iso.length_scales(), Eigen::VectorXd::Constant(4, iso.length_scale()));
  Eigen::MatrixXd probe(200, 4);
  Eigen::VectorXd truth(200);
  for (int k = 0; k < 200; ++k) {
    for (int i = 0; i < 4; ++i) probe(k, i) = rng.Uniform();
    truth[k] = f(probe(k, 0));
  }
  const double iso_error = (Predict(iso, probe).mean - truth).norm();
  const double ard_error = (Predict(ard, probe).mean - truth).norm();
  std::printf("rms error: isotropic %.4f, ard %.4f; length scales %.3g %.3g %.3g %.3g\n",
              iso_error / std::sqrt(200.0), ard_error / std::sqrt(200.0), l[0], l[1], l[2], l[3]);
  EXPECT_LT(ard_error, 0.5 * iso_error);
}

// The fit is a deterministic function of the data (no random restarts).
TEST(GaussianProcessTest, ArdFitIsDeterministic) {
  const Fitted f = FitSample(0.1);
  GaussianProcess a(true), b(true);
  a.Fit(f.x, f.y);
  b.Fit(f.x, f.y);
  EXPECT_EQ(a.length_scales(), b.length_scales());
  EXPECT_EQ(a.noise_ratio(), b.noise_ratio());
  EXPECT_GE(a.log_likelihood(), f.gp.log_likelihood());  // never worse than the grid
}

}  // namespace
}  // namespace walkopt
