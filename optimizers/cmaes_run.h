#ifndef WALKOPT_OPTIMIZERS_CMAES_RUN_H_
#define WALKOPT_OPTIMIZERS_CMAES_RUN_H_

#include <Eigen/Dense>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/rng.h"

namespace walkopt {

struct CmaesTolerances {
  double tolfun = 1e-12;     // fitness range over recent generations
  double tolx = 1e-12;       // sigma * max(sqrt(C_ii), |pc_i|), in the run's coordinates
  double tolupsigma = 1e20;  // sigma * max(D) / sigma0: divergence
  double tolconditioncov = 1e14;
  int64_t max_generations = 0;  // per run; 0 = 100 + 150 (n + 3)^2 / sqrt(lambda)
};

// One CMA-ES run without restarts or bounds, following Hansen, "The CMA Evolution Strategy:
// A Tutorial" (2016): weighted recombination of the mu best, cumulative step-size
// adaptation, rank-one plus rank-mu covariance update, lazily updated eigen decomposition.
// With `active` the rank-mu update also gets negative weights for the lambda - mu worst
// (the tutorial's active CMA, as in pycma and libcmaes): C shrinks along directions that
// failed. All strategy parameters are the tutorial's defaults for (n, lambda).
class CmaesRun {
 public:
  CmaesRun() = default;
  CmaesRun(const Eigen::VectorXd& mean, double sigma, int lambda, bool active);

  int dimension() const { return static_cast<int>(mean_.size()); }
  int lambda() const { return lambda_; }
  bool active() const { return active_; }
  // Recombination weights by rank: the mu best get positive ones summing to 1, the
  // lambda - mu others non-positive ones (all zero without the active update).
  const Eigen::VectorXd& weights() const { return weights_; }
  const Eigen::VectorXd& negative_weights() const { return negative_weights_; }
  int64_t generation() const { return generation_; }
  double sigma() const { return sigma_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::MatrixXd& covariance() const { return C_; }
  static int DefaultLambda(int n);

  // lambda candidates mean + sigma * B D z, z ~ N(0, I).
  std::vector<Eigen::VectorXd> Sample(Rng& rng) const;
  // One generation's update from the candidates as the objective saw them (after any bound
  // repair) and their fitness (lower is better).
  void Update(const std::vector<Eigen::VectorXd>& xs, const std::vector<double>& fitness);
  // Empty while the run should go on, otherwise the name of the criterion met.
  std::string Termination(const CmaesTolerances& tol) const;

  nlohmann::json Save() const;
  void Load(const nlohmann::json& state);

 private:
  void SetStrategyParameters();
  void UpdateEigensystem();
  Eigen::MatrixXd NegativeRankMu(const std::vector<Eigen::VectorXd>& xs,
                                 const std::vector<int>& order,
                                 const Eigen::VectorXd& old_mean) const;
  size_t HistoryLength() const;

  // Strategy parameters, derived from (n, lambda).
  int lambda_ = 0;
  int mu_ = 0;
  bool active_ = false;
  Eigen::VectorXd weights_, negative_weights_;
  double weight_sum_ = 1;  // of all lambda weights: 1 without the active update
  double mueff_ = 0, cc_ = 0, cs_ = 0, c1_ = 0, cmu_ = 0, damps_ = 0, chi_n_ = 0;
  // State.
  Eigen::VectorXd mean_, pc_, ps_, D_;
  Eigen::MatrixXd C_, B_;
  double sigma_ = 0, sigma0_ = 0;
  int64_t generation_ = 0, eigen_generation_ = 0;
  bool eigen_failed_ = false;
  std::vector<double> best_history_;  // best fitness of the last HistoryLength() generations
  double last_range_ = 0;             // fitness range of the last generation
};

Eigen::VectorXd EigenFromJson(const nlohmann::json& values);
nlohmann::json EigenToJson(const Eigen::VectorXd& values);

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_CMAES_RUN_H_
