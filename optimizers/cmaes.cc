#include "optimizers/cmaes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "optimizers/bound_repair.h"
#include "optimizers/param_reader.h"
#include "optimizers/state_json.h"

namespace walkopt {

CmaesOptions CmaesOptions::FromJson(const nlohmann::json& params) {
  ParamReader r("cmaes", params);
  CmaesOptions o;
  Fields(o, r);
  r.Finish();
  return o;
}

void Cmaes::Initialize(const Bounds& bounds, uint64_t seed) {
  CheckBounds(bounds);
  bounds_ = bounds;
  rng_ = Rng(seed);
  const int n = bounds.Dimension();
  default_lambda_ = options_.popsize > 0 ? options_.popsize : CmaesRun::DefaultLambda(n);
  large_lambda_ = default_lambda_;
  restarts_done_ = large_restarts_ = 0;
  small_regime_ = false;
  evaluations_large_ = evaluations_small_ = 0;
  best_ = BestPoint();
  stop_ = StopReason::kNone;
  stop_message_.clear();
  Eigen::VectorXd mean =
      options_.random_initial_mean ? RandomMean() : Eigen::VectorXd::Constant(n, 0.5);
  if (start_point()) {
    // The run works in the unit box; the warm start is mapped into it.
    const Vector x = bounds.Clamp(*start_point());
    for (int i = 0; i < n; ++i) {
      const double width = bounds.upper[i] - bounds.lower[i];
      mean[i] = width > 0 ? (x[i] - bounds.lower[i]) / width : 0.5;
    }
  }
  StartRun(default_lambda_, options_.sigma0, mean);
  initialized_ = true;
}

Eigen::VectorXd Cmaes::RandomMean() {
  Eigen::VectorXd mean(bounds_.Dimension());
  for (int i = 0; i < mean.size(); ++i) mean[i] = rng_.Uniform();
  return mean;
}

void Cmaes::StartRun(int lambda, double sigma, const Eigen::VectorXd& mean) {
  // Mirrored candidates were never drawn from N(m, sigma^2 C): negative weights on them
  // degenerate C (a corner optimum: 0 of 40 seeds found it), so mirror keeps the update passive.
  const bool active =
      options_.active && options_.bound_handling != CmaesOptions::BoundHandling::kMirror;
  run_ = CmaesRun(mean, sigma, lambda, active);
  run_evaluations_ = 0;
  samples_.clear();
  used_.clear();
  eval_x_.clear();
  sum_f_.clear();
  told_ = asked_ = 0;
}

Vector Cmaes::ToReal(const Eigen::VectorXd& u) const {
  Vector x(u.size());
  for (int i = 0; i < u.size(); ++i) {
    x[i] = bounds_.lower[i] + u[i] * (bounds_.upper[i] - bounds_.lower[i]);
  }
  // lower + 1 * (upper - lower) can round past upper.
  return options_.bound_handling == CmaesOptions::BoundHandling::kNone ? x : bounds_.Clamp(x);
}

void Cmaes::DrawGeneration() {
  samples_ = run_.Sample(rng_);
  used_.clear();
  eval_x_.clear();
  for (const Eigen::VectorXd& u : samples_) {
    switch (options_.bound_handling) {
      case CmaesOptions::BoundHandling::kPenalty:
        used_.push_back(u);
        eval_x_.push_back(ToReal(u.cwiseMax(0.0).cwiseMin(1.0)));
        break;
      case CmaesOptions::BoundHandling::kMirror: {
        Eigen::VectorXd m = u;
        for (int i = 0; i < m.size(); ++i) m[i] = Reflect(m[i], 0.0, 1.0);
        used_.push_back(m);
        eval_x_.push_back(ToReal(m));
        break;
      }
      case CmaesOptions::BoundHandling::kNone:
        used_.push_back(u);
        eval_x_.push_back(ToReal(u));
        break;
    }
  }
  sum_f_.assign(samples_.size(), 0.0);
  told_ = asked_ = 0;
}

std::vector<Vector> Cmaes::Ask(int64_t max_count) {
  if (!initialized_) throw std::logic_error("cmaes: Ask() before Initialize()");
  if (samples_.empty()) DrawGeneration();
  asked_ = told_;
  const size_t slots = samples_.size() * options_.reevaluations;
  const size_t count = static_cast<size_t>(std::min<int64_t>(max_count, slots - told_));
  std::vector<Vector> xs;
  xs.reserve(count);
  for (size_t s = told_; s < told_ + count; ++s) {
    xs.push_back(eval_x_[s / options_.reevaluations]);
  }
  asked_ = told_ + count;
  return xs;
}

void Cmaes::Tell(const std::vector<Vector>& xs, const std::vector<double>& objectives) {
  if (xs.size() != objectives.size() || told_ + xs.size() != asked_ || samples_.empty()) {
    throw std::logic_error("cmaes: Tell() must answer exactly the candidates of the last Ask()");
  }
  for (size_t k = 0; k < xs.size(); ++k) {
    const size_t c = (told_ + k) / options_.reevaluations;
    const double f =
        std::isnan(objectives[k]) ? std::numeric_limits<double>::infinity() : objectives[k];
    sum_f_[c] += f;
    best_.Offer(eval_x_[c], f);
  }
  told_ += xs.size();
  if (told_ == samples_.size() * options_.reevaluations) FinishGeneration();
}

// Inter-quartile range of the finite values, with fallbacks so a flat generation still
// yields a positive penalty scale.
static double PenaltyScale(const Vector& fitness) {
  Vector finite;
  for (double f : fitness) {
    if (std::isfinite(f)) finite.push_back(f);
  }
  if (finite.size() < 2) return 1.0;
  std::sort(finite.begin(), finite.end());
  const double q1 = finite[finite.size() / 4];
  const double q3 = finite[(3 * finite.size()) / 4];
  if (q3 > q1) return q3 - q1;
  if (finite.back() > finite.front()) return finite.back() - finite.front();
  return 1e-3 * std::max(1.0, std::abs(finite.front()));
}

void Cmaes::FinishGeneration() {
  const int lambda = static_cast<int>(samples_.size());
  Vector fitness(lambda);
  for (int i = 0; i < lambda; ++i) fitness[i] = sum_f_[i] / options_.reevaluations;
  if (options_.bound_handling == CmaesOptions::BoundHandling::kPenalty) {
    const double scale = PenaltyScale(fitness);
    const Eigen::VectorXd variance = run_.sigma() * run_.sigma() * run_.covariance().diagonal();
    for (int i = 0; i < lambda; ++i) {
      const Eigen::VectorXd outside = samples_[i] - samples_[i].cwiseMax(0.0).cwiseMin(1.0);
      const double d = outside.cwiseProduct(outside).cwiseQuotient(variance).sum();
      if (d > 0) fitness[i] += scale * d;
    }
  }
  run_.Update(used_, fitness);
  run_evaluations_ += static_cast<int64_t>(lambda) * options_.reevaluations;
  samples_.clear();
  used_.clear();
  eval_x_.clear();
  sum_f_.clear();
  told_ = asked_ = 0;

  const std::string why = run_.Termination(options_.tolerances);
  if (why.empty()) return;
  if (options_.restarts != CmaesOptions::Restarts::kNone && Restart()) return;
  stop_ = StopReason::kConverged;
  stop_message_ = "cmaes: " + why + " (run " + std::to_string(restarts_done_ + 1) + ", popsize " +
                  std::to_string(run_.lambda()) + ")";
}

bool Cmaes::Restart() {
  (small_regime_ ? evaluations_small_ : evaluations_large_) += run_evaluations_;
  // BIPOP (Hansen 2009): a small-population run with smaller sigma whenever the small regime
  // has used fewer evaluations than the large one (not before the first large restart);
  // otherwise the next IPOP-style run. Only large restarts count against max_restarts, so the
  // cheap small runs interleave until their evaluations catch up.
  const bool small = options_.restarts == CmaesOptions::Restarts::kBipop && large_restarts_ > 0 &&
                     evaluations_small_ < evaluations_large_;
  if (!small && large_restarts_ >= options_.max_restarts) return false;
  ++restarts_done_;
  const Eigen::VectorXd mean = RandomMean();
  if (small) {
    const double u = rng_.Uniform();
    const double ratio = 0.5 * large_lambda_ / default_lambda_;
    const int lambda =
        std::max(2, static_cast<int>(std::floor(default_lambda_ * std::pow(ratio, u * u))));
    const double sigma = options_.sigma0 * std::pow(10.0, -2.0 * rng_.Uniform());
    small_regime_ = true;
    StartRun(lambda, sigma, mean);
    return true;
  }
  ++large_restarts_;
  large_lambda_ = static_cast<int>(std::lround(large_lambda_ * options_.popsize_factor));
  small_regime_ = false;
  StartRun(large_lambda_, options_.sigma0, mean);
  return true;
}

nlohmann::json Cmaes::SaveState() const {
  if (!initialized_) throw std::logic_error("cmaes: SaveState() before Initialize()");
  nlohmann::json samples = nlohmann::json::array(), used = nlohmann::json::array();
  for (const auto& u : samples_) samples.push_back(EigenToJson(u));
  for (const auto& u : used_) used.push_back(EigenToJson(u));
  return {{"optimizer", Name()},
          {"rng", rng_.Save()},
          {"bounds", BoundsToJson(bounds_)},
          {"run", run_.Save()},
          {"default_lambda", default_lambda_},
          {"large_lambda", large_lambda_},
          {"restarts_done", restarts_done_},
          {"large_restarts", large_restarts_},
          {"small_regime", small_regime_},
          {"evaluations_large", evaluations_large_},
          {"evaluations_small", evaluations_small_},
          {"run_evaluations", run_evaluations_},
          {"samples", samples},
          {"used", used},
          {"eval_x", VectorsToJson(eval_x_)},
          {"sum_f", VectorToJson(sum_f_)},
          {"told", told_},
          {"best", best_.Save()},
          {"stop", ToString(stop_)},
          {"stop_message", stop_message_}};
}

void Cmaes::LoadState(const nlohmann::json& state) {
  CheckStateOwner(state, Name());
  bounds_ = BoundsFromJson(state.at("bounds"));
  CheckBounds(bounds_);
  rng_.Load(state.at("rng").get<std::string>());
  run_.Load(state.at("run"));
  default_lambda_ = state.at("default_lambda").get<int>();
  large_lambda_ = state.at("large_lambda").get<int>();
  restarts_done_ = state.at("restarts_done").get<int>();
  large_restarts_ = state.at("large_restarts").get<int>();
  small_regime_ = state.at("small_regime").get<bool>();
  evaluations_large_ = state.at("evaluations_large").get<int64_t>();
  evaluations_small_ = state.at("evaluations_small").get<int64_t>();
  run_evaluations_ = state.at("run_evaluations").get<int64_t>();
  samples_.clear();
  used_.clear();
  for (const auto& u : state.at("samples")) samples_.push_back(EigenFromJson(u));
  for (const auto& u : state.at("used")) used_.push_back(EigenFromJson(u));
  eval_x_ = VectorsFromJson(state.at("eval_x"));
  sum_f_ = VectorFromJson(state.at("sum_f"));
  told_ = asked_ = state.at("told").get<size_t>();
  best_.Load(state.at("best"));
  stop_ = StopReasonFromString(state.at("stop").get<std::string>()).value_or(StopReason::kNone);
  stop_message_ = state.at("stop_message").get<std::string>();
  initialized_ = true;
}

}  // namespace walkopt
