#include "optimizers/gaussian_process.h"

#include <gtest/gtest.h>

#include <cmath>

#include "optimizers/rng.h"

namespace walkopt {
namespace {

// 40 points of a smooth 2-D function, with or without noise.
void Sample(double noise, Eigen::MatrixXd* x, Eigen::VectorXd* y) {
  Rng rng(3);
  *x = Eigen::MatrixXd(40, 2);
  *y = Eigen::VectorXd(40);
  for (int k = 0; k < 40; ++k) {
    (*x)(k, 0) = rng.Uniform();
    (*x)(k, 1) = rng.Uniform();
    (*y)[k] = std::sin(3 * (*x)(k, 0)) + (*x)(k, 1) * (*x)(k, 1) + noise * rng.Normal();
  }
}

TEST(GaussianProcessTest, InterpolatesASmoothFunction) {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  Sample(0.0, &x, &y);
  GaussianProcess gp;
  gp.Fit(x, y);
  Eigen::MatrixXd probe(2, 2);
  probe << 0.5, 0.5, x(0, 0), x(0, 1);
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
  gp.Posterior(probe, &mean, &cov);
  EXPECT_NEAR(mean[0], std::sin(1.5) + 0.25, 0.02);  // between the data
  EXPECT_NEAR(mean[1], y[0], 1e-3);                  // at a data point
  EXPECT_LT(cov(1, 1), 1e-4);
  EXPECT_GT(cov(0, 0), cov(1, 1));
  EXPECT_LE(gp.noise_ratio(), 1e-3);  // exact data: the smallest noise on the grid wins
}

TEST(GaussianProcessTest, NoisyDataGetAGreaterNoiseRatioAndWiderPosterior) {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  Sample(0.3, &x, &y);
  GaussianProcess gp;
  gp.Fit(x, y);
  EXPECT_GE(gp.noise_ratio(), 0.05);
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
  gp.Posterior(x.topRows(1), &mean, &cov);
  EXPECT_GT(cov(0, 0), 1e-3);  // the data point's own value is not trusted exactly
}

TEST(GaussianProcessTest, FarFromTheDataThePosteriorIsThePrior) {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  Sample(0.0, &x, &y);
  GaussianProcess gp;
  gp.Fit(x, y);
  Eigen::MatrixXd far(1, 2);
  far << 50.0, 50.0;
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
  gp.Posterior(far, &mean, &cov);
  EXPECT_NEAR(mean[0], y.mean(), 1e-6);
  EXPECT_GT(cov(0, 0), 0.1 * (y.array() - y.mean()).square().mean());
}

}  // namespace
}  // namespace walkopt
