#include "optimizers/gaussian_process.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace walkopt
