#ifndef WALKOPT_OPTIMIZERS_CMAES_H_
#define WALKOPT_OPTIMIZERS_CMAES_H_

#include <Eigen/Dense>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/best_point.h"
#include "optimizers/cmaes_run.h"
#include "optimizers/optimizer.h"
#include "optimizers/option_check.h"
#include "optimizers/rng.h"

namespace walkopt {

struct CmaesOptions {
  enum class Restarts { kNone, kIpop, kBipop };
  // kPenalty: evaluate the candidate clipped into the bounds, and rank it by that value plus
  //   IQR(generation fitness) * sum_i (distance outside along i / (sigma sqrt(C_ii)))^2, so
  //   the distribution is pulled back inside without being distorted (the update uses the
  //   unclipped candidate). Scale-free: one sigma outside costs one inter-quartile range.
  // kMirror: reflect the candidate into the bounds; the update uses the reflected point.
  // kNone: evaluate candidates wherever they fall (only for unbounded test problems).
  enum class BoundHandling { kPenalty, kMirror, kNone };

  int popsize = 0;                   // lambda; 0 = 4 + floor(3 ln n)
  double sigma0 = 0.3;               // initial step size relative to each coordinate's range
  bool random_initial_mean = false;  // false: centre of the bounds
  bool active = true;                // negative weights for the worst half in the covariance update
  Restarts restarts = Restarts::kNone;
  int max_restarts = 9;  // IPOP restarts; for BIPOP the large-regime ones (small ones interleave)
  double popsize_factor = 2.0;  // IPOP / BIPOP large-regime growth
  int reevaluations = 1;        // k > 1: each candidate asked k times, its fitness the mean
  BoundHandling bound_handling = BoundHandling::kPenalty;
  CmaesTolerances tolerances;  // tolx is relative to each coordinate's range

  bool IsValid(std::string* why) const { return CheckOptions(*this, why); }
  static CmaesOptions FromJson(const nlohmann::json& params);
  template <class O, class V>
  static void Fields(O& o, V& v) {
    v.Integer("popsize", o.popsize, 0, 1000000);
    v.NumberAbove("sigma0", o.sigma0, 0.0, 10.0);
    v.Flag("active", o.active);
    v.OneOf("initial_mean", o.random_initial_mean, {{"center", false}, {"random", true}});
    v.OneOf("restarts", o.restarts,
            {{"none", Restarts::kNone}, {"ipop", Restarts::kIpop}, {"bipop", Restarts::kBipop}});
    v.Integer("max_restarts", o.max_restarts, 0, 1000);
    v.Number("popsize_factor", o.popsize_factor, 1.0, 100.0);
    v.Integer("reevaluations", o.reevaluations, 1, 1000);
    v.OneOf("bound_handling", o.bound_handling,
            {{"penalty", BoundHandling::kPenalty},
             {"mirror", BoundHandling::kMirror},
             {"none", BoundHandling::kNone}});
    auto& t = o.tolerances;
    v.Number("tolfun", t.tolfun, 0.0, 1e300);
    v.Number("tolx", t.tolx, 0.0, 1e300);
    v.NumberAbove("tolupsigma", t.tolupsigma, 0.0, 1e300);
    v.NumberAbove("tolconditioncov", t.tolconditioncov, 0.0, 1e300);
    v.Integer("max_generations_per_run", t.max_generations, 0, int64_t{1} << 50);
  }
};

// CMA-ES (cmaes_run.h) behind the ask/tell interface, with bound handling, IPOP / BIPOP
// restarts and re-evaluation for noisy objectives. It searches in coordinates normalised to
// the bounds box (u = (x - lower) / (upper - lower)), so sigma0 and tolx are fractions of
// each gene's range: the walking genome mixes milliseconds with radians.
//
// A restart (IPOP: popsize times popsize_factor; BIPOP: alternating with small populations
// and small sigma, Hansen 2009) begins from a mean uniform in the box. After the last
// allowed restart ends, ShouldStop() reports kConverged.
class Cmaes : public AskTellOptimizer {
 public:
  explicit Cmaes(CmaesOptions options = {}) : options_(Validated(options, "cmaes")) {}

  std::string Name() const override { return "cmaes"; }
  void Initialize(const Bounds& bounds, uint64_t seed) override;
  std::vector<Vector> Ask(int64_t max_count) override;
  void Tell(const std::vector<Vector>& xs, const std::vector<double>& objectives) override;
  StopReason ShouldStop() const override { return stop_; }
  std::string StopMessage() const override { return stop_message_; }
  Vector BestX() const override { return best_.x; }
  double BestObjective() const override { return best_.f; }
  nlohmann::json SaveState() const override;
  void LoadState(const nlohmann::json& state) override;

  // For tests and logs.
  const CmaesRun& run() const { return run_; }
  int restarts_done() const { return restarts_done_; }
  int large_restarts() const { return large_restarts_; }
  bool small_regime() const { return small_regime_; }
  int64_t evaluations_large_regime() const { return evaluations_large_; }
  int64_t evaluations_small_regime() const { return evaluations_small_; }

 private:
  void StartRun(int lambda, double sigma, const Eigen::VectorXd& mean);
  void DrawGeneration();
  void FinishGeneration();
  bool Restart();  // false when no restart is left
  Eigen::VectorXd RandomMean();
  Vector ToReal(const Eigen::VectorXd& u) const;

  CmaesOptions options_;
  Bounds bounds_;
  Rng rng_;
  bool initialized_ = false;
  CmaesRun run_;
  int default_lambda_ = 0;
  int large_lambda_ = 0;    // popsize of the current (or last) large-regime run
  int restarts_done_ = 0;   // all restarts
  int large_restarts_ = 0;  // restarts into the large (IPOP) regime
  bool small_regime_ = false;
  int64_t evaluations_large_ = 0;
  int64_t evaluations_small_ = 0;
  int64_t run_evaluations_ = 0;
  // The generation in progress (empty between generations).
  std::vector<Eigen::VectorXd> samples_;  // as drawn, normalised
  std::vector<Eigen::VectorXd> used_;     // what the update sees, normalised
  std::vector<Vector> eval_x_;            // what the objective sees, real coordinates
  Vector sum_f_;
  size_t told_ = 0;  // slots told; slot s evaluates candidate s / reevaluations
  size_t asked_ = 0;
  BestPoint best_;
  StopReason stop_ = StopReason::kNone;
  std::string stop_message_;
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_CMAES_H_
