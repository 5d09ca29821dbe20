#include "optimizers/cmaes_run.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "optimizers/state_json.h"

namespace walkopt {

Eigen::VectorXd EigenFromJson(const nlohmann::json& values) {
  const Vector v = VectorFromJson(values);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

nlohmann::json EigenToJson(const Eigen::VectorXd& values) {
  return VectorToJson(Vector(values.data(), values.data() + values.size()));
}

static nlohmann::json MatrixToJson(const Eigen::MatrixXd& m) {
  return EigenToJson(Eigen::Map<const Eigen::VectorXd>(m.data(), m.size()));
}

static Eigen::MatrixXd MatrixFromJson(const nlohmann::json& values, int n) {
  const Eigen::VectorXd flat = EigenFromJson(values);
  return Eigen::Map<const Eigen::MatrixXd>(flat.data(), n, n);
}

int CmaesRun::DefaultLambda(int n) {
  return 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(n))));
}

CmaesRun::CmaesRun(const Eigen::VectorXd& mean, double sigma, int lambda, bool active)
    : lambda_(std::max(2, lambda)), active_(active), mean_(mean), sigma_(sigma), sigma0_(sigma) {
  const int n = dimension();
  SetStrategyParameters();
  pc_ = ps_ = Eigen::VectorXd::Zero(n);
  C_ = B_ = Eigen::MatrixXd::Identity(n, n);
  D_ = Eigen::VectorXd::Ones(n);
}

void CmaesRun::SetStrategyParameters() {
  const double n = dimension();
  mu_ = lambda_ / 2;
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_[i] = std::log((lambda_ + 1) / 2.0) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mueff_ = 1.0 / weights_.squaredNorm();
  cc_ = (4 + mueff_ / n) / (n + 4 + 2 * mueff_ / n);
  cs_ = (mueff_ + 2) / (n + mueff_ + 3);  // pycma's and Hansen's C code's (the tutorial: + 5)
  c1_ = 2 / ((n + 1.3) * (n + 1.3) + mueff_);
  cmu_ = std::min(1 - c1_, 2 * (mueff_ - 2 + 1 / mueff_) / ((n + 2) * (n + 2) + mueff_));
  damps_ = 1 + 2 * std::max(0.0, std::sqrt((mueff_ - 1) / (n + 1)) - 1) + cs_;
  chi_n_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));

  // Active CMA (tutorial, Table 1): the raw weights of the worst lambda - mu, scaled so they
  // sum to -min(alpha_mu, alpha_mueff, alpha_posdef). alpha_mu = 1 + c1/cmu makes the decay
  // of C vanish; alpha_mueff bounds the negative update's variance like the positive one's;
  // alpha_posdef keeps C positive definite given the Mahalanobis rescaling of the steps.
  negative_weights_ = Eigen::VectorXd::Zero(lambda_ - mu_);
  weight_sum_ = 1;
  if (!active_) return;
  for (int i = mu_; i < lambda_; ++i) {
    negative_weights_[i - mu_] = std::log((lambda_ + 1) / 2.0) - std::log(i + 1.0);
  }
  const double raw_sum = -negative_weights_.sum();
  const double raw_squares = negative_weights_.squaredNorm();
  if (raw_sum <= 0 || cmu_ <= 0) {  // mu = 1: no rank-mu update to make active
    negative_weights_.setZero();
    return;
  }
  const double mueff_minus = raw_sum * raw_sum / raw_squares;
  const double alpha_mu = 1 + c1_ / cmu_;
  const double alpha_mueff = 1 + 2 * mueff_minus / (mueff_ + 2);
  const double alpha_posdef = (1 - c1_ - cmu_) / (n * cmu_);
  negative_weights_ *= std::min({alpha_mu, alpha_mueff, alpha_posdef}) / raw_sum;
  weight_sum_ = 1 + negative_weights_.sum();
}

size_t CmaesRun::HistoryLength() const {
  return 10 + static_cast<size_t>(std::ceil(30.0 * dimension() / lambda_));
}

std::vector<Eigen::VectorXd> CmaesRun::Sample(Rng& rng) const {
  std::vector<Eigen::VectorXd> xs(lambda_);
  for (Eigen::VectorXd& x : xs) {
    Eigen::VectorXd z(dimension());
    for (int i = 0; i < dimension(); ++i) z[i] = rng.Normal();
    x = mean_ + sigma_ * (B_ * D_.cwiseProduct(z));
  }
  return xs;
}

void CmaesRun::Update(const std::vector<Eigen::VectorXd>& xs, const std::vector<double>& fitness) {
  const int n = dimension();
  std::vector<int> order(lambda_);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return fitness[a] < fitness[b]; });

  const Eigen::VectorXd old_mean = mean_;
  Eigen::MatrixXd steps(n, mu_);  // the mu best steps, in units of sigma
  for (int k = 0; k < mu_; ++k) steps.col(k) = (xs[order[k]] - old_mean) / sigma_;
  const Eigen::VectorXd y_w = steps * weights_;
  mean_ = old_mean + sigma_ * y_w;

  // Evolution paths; C^-1/2 = B D^-1 B^T from the last eigen decomposition.
  const Eigen::VectorXd c_inv_sqrt_y = B_ * (B_.transpose() * y_w).cwiseQuotient(D_);
  ps_ = (1 - cs_) * ps_ + std::sqrt(cs_ * (2 - cs_) * mueff_) * c_inv_sqrt_y;
  const double ps_norm = ps_.norm();
  const double hsig_denominator = std::sqrt(1 - std::pow(1 - cs_, 2.0 * (generation_ + 1)));
  const bool hsig = ps_norm / hsig_denominator / chi_n_ < 1.4 + 2.0 / (n + 1);
  pc_ = (1 - cc_) * pc_ + (hsig ? std::sqrt(cc_ * (2 - cc_) * mueff_) : 0.0) * y_w;

  // Rank-one plus rank-mu update; (1 - hsig) term keeps C's scale when pc is stalled. With
  // negative weights C decays by less (weight_sum_ < 1) and loses the worst steps' directions.
  const double delta_hsig = hsig ? 0.0 : cc_ * (2 - cc_);
  const Eigen::MatrixXd negative =
      active_ ? NegativeRankMu(xs, order, old_mean) : Eigen::MatrixXd();
  C_ = (1 - c1_ - cmu_ * weight_sum_) * C_ + c1_ * (pc_ * pc_.transpose() + delta_hsig * C_) +
       cmu_ * steps * weights_.asDiagonal() * steps.transpose();
  if (active_) C_ += cmu_ * negative;
  sigma_ *= std::exp((cs_ / damps_) * (ps_norm / chi_n_ - 1));

  // Flat fitness: with the best and the ceil(0.1 + lambda/4)-th equal, ranks carry no
  // information; enlarging sigma escapes plateaus (fallen gaits often score the same).
  const size_t flat_index = std::min<size_t>(lambda_ - 1, std::ceil(0.1 + lambda_ / 4.0));
  if (fitness[order[0]] == fitness[order[flat_index]]) sigma_ *= std::exp(0.2 + cs_ / damps_);

  ++generation_;
  best_history_.push_back(fitness[order[0]]);
  if (best_history_.size() > HistoryLength()) best_history_.erase(best_history_.begin());
  last_range_ = fitness[order[lambda_ - 1]] - fitness[order[0]];
  if (generation_ - eigen_generation_ > lambda_ / (c1_ + cmu_) / n / 10) UpdateEigensystem();
}

// sum_i w_i^- y_i y_i^T over the worst steps, each rescaled to Mahalanobis length sqrt(n)
// (y sqrt(n) / ||C^-1/2 y||): long bad steps then cannot drive C indefinite.
Eigen::MatrixXd CmaesRun::NegativeRankMu(const std::vector<Eigen::VectorXd>& xs,
                                         const std::vector<int>& order,
                                         const Eigen::VectorXd& old_mean) const {
  const int n = dimension();
  Eigen::MatrixXd steps = Eigen::MatrixXd::Zero(n, lambda_ - mu_);
  for (int k = mu_; k < lambda_; ++k) {
    const Eigen::VectorXd y = (xs[order[k]] - old_mean) / sigma_;
    const double mahalanobis = (B_.transpose() * y).cwiseQuotient(D_).norm();
    if (mahalanobis > 0) steps.col(k - mu_) = y * (std::sqrt(static_cast<double>(n)) / mahalanobis);
  }
  return steps * negative_weights_.asDiagonal() * steps.transpose();
}

void CmaesRun::UpdateEigensystem() {
  eigen_generation_ = generation_;
  const Eigen::MatrixXd symmetric = C_.selfadjointView<Eigen::Upper>();  // drop rounding skew
  C_ = symmetric;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(C_);
  if (solver.info() != Eigen::Success || !C_.allFinite()) {
    eigen_failed_ = true;
    return;
  }
  B_ = solver.eigenvectors();
  D_ = solver.eigenvalues().cwiseMax(std::numeric_limits<double>::min()).cwiseSqrt();
}

std::string CmaesRun::Termination(const CmaesTolerances& tol) const {
  const int n = dimension();
  if (eigen_failed_ || !std::isfinite(sigma_) || !mean_.allFinite()) return "numerical error";
  const int64_t max_generations =
      tol.max_generations > 0
          ? tol.max_generations
          : 100 + static_cast<int64_t>(150.0 * (n + 3) * (n + 3) / std::sqrt(lambda_));
  if (generation_ >= max_generations) return "max generations per run";
  if (best_history_.size() >= HistoryLength()) {
    const auto [lo, hi] = std::minmax_element(best_history_.begin(), best_history_.end());
    if (*hi - *lo < tol.tolfun && last_range_ < tol.tolfun) return "tolfun";
  }
  bool small = true;
  for (int i = 0; i < n && small; ++i) {
    small = sigma_ * std::max(std::sqrt(C_(i, i)), std::abs(pc_[i])) < tol.tolx;
  }
  if (small) return "tolx";
  if (sigma_ * D_.maxCoeff() / sigma0_ > tol.tolupsigma) return "tolupsigma";
  const double condition = (D_.maxCoeff() / D_.minCoeff()) * (D_.maxCoeff() / D_.minCoeff());
  if (condition > tol.tolconditioncov) return "condition of C";
  // No effect: a step of 0.1 sigma along a principal axis, or 0.2 sigma along a coordinate,
  // no longer changes the mean in floating point.
  const int axis = static_cast<int>(generation_ % n);
  const Eigen::VectorXd moved = mean_ + 0.1 * sigma_ * D_[axis] * B_.col(axis);
  if ((moved.array() == mean_.array()).all()) return "no effect axis";
  for (int i = 0; i < n; ++i) {
    if (mean_[i] == mean_[i] + 0.2 * sigma_ * std::sqrt(C_(i, i))) return "no effect coordinate";
  }
  return "";
}

nlohmann::json CmaesRun::Save() const {
  return {{"lambda", lambda_},
          {"active", active_},
          {"mean", EigenToJson(mean_)},
          {"pc", EigenToJson(pc_)},
          {"ps", EigenToJson(ps_)},
          {"D", EigenToJson(D_)},
          {"C", MatrixToJson(C_)},
          {"B", MatrixToJson(B_)},
          {"sigma", DoubleToJson(sigma_)},
          {"sigma0", DoubleToJson(sigma0_)},
          {"generation", generation_},
          {"eigen_generation", eigen_generation_},
          {"eigen_failed", eigen_failed_},
          {"best_history", VectorToJson(best_history_)},
          {"last_range", DoubleToJson(last_range_)}};
}

void CmaesRun::Load(const nlohmann::json& state) {
  lambda_ = state.at("lambda").get<int>();
  active_ = state.value("active", false);  // states saved before the active update had none
  mean_ = EigenFromJson(state.at("mean"));
  const int n = dimension();
  SetStrategyParameters();
  pc_ = EigenFromJson(state.at("pc"));
  ps_ = EigenFromJson(state.at("ps"));
  D_ = EigenFromJson(state.at("D"));
  C_ = MatrixFromJson(state.at("C"), n);
  B_ = MatrixFromJson(state.at("B"), n);
  sigma_ = DoubleFromJson(state.at("sigma"));
  sigma0_ = DoubleFromJson(state.at("sigma0"));
  generation_ = state.at("generation").get<int64_t>();
  eigen_generation_ = state.at("eigen_generation").get<int64_t>();
  eigen_failed_ = state.at("eigen_failed").get<bool>();
  best_history_ = VectorFromJson(state.at("best_history"));
  last_range_ = DoubleFromJson(state.at("last_range"));
}

}  // namespace walkopt
