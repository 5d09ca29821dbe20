// Cost of a GP fit as turbo makes one per batch: isotropic (grid) and ARD (grid + L-BFGS), on
// n random points of a 10-D function with a few coordinates that matter.
//   build/microbench/gaussian_process_bench
#include <benchmark/benchmark.h>

#include <cmath>

#include "optimizers/gaussian_process.h"
#include "optimizers/rng.h"

namespace walkopt {
namespace {

void Sample(int n, Eigen::MatrixXd* x, Eigen::VectorXd* y) {
  Rng rng(1);
  *x = Eigen::MatrixXd(n, 10);
  *y = Eigen::VectorXd(n);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < 10; ++i) (*x)(k, i) = rng.Uniform();
    (*y)[k] = std::sin(5 * (*x)(k, 0)) + 3 * std::pow((*x)(k, 3) - 0.4, 2) + 0.1 * rng.Normal();
  }
}

void BM_GaussianProcessFit(benchmark::State& state) {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  Sample(static_cast<int>(state.range(0)), &x, &y);
  for (auto _ : state) {
    GaussianProcess gp(state.range(1) != 0);
    gp.Fit(x, y);
    benchmark::DoNotOptimize(gp.log_likelihood());
  }
}
BENCHMARK(BM_GaussianProcessFit)
    ->ArgsProduct({{60, 150, 300}, {0, 1}})
    ->ArgNames({"points", "ard"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace walkopt

BENCHMARK_MAIN();
