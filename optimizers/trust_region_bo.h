#ifndef WALKOPT_OPTIMIZERS_TRUST_REGION_BO_H_
#define WALKOPT_OPTIMIZERS_TRUST_REGION_BO_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/best_point.h"
#include "optimizers/optimizer.h"
#include "optimizers/option_check.h"
#include "optimizers/rng.h"

namespace walkopt {

struct TrustRegionBoOptions {
  int batch_size = 4;          // candidates per Ask (evaluated in parallel by the study)
  int initial_points = 0;      // Latin-hypercube design per (re)start; 0 = 2 x dimension
  int candidates = 1000;       // Thompson-sampled points per batch inside the trust region
  int max_model_points = 400;  // the GP sees at most the latest this many points of a start
  double length_init = 0.8;    // trust-region side, unit cube
  double length_min = 0.5 / 128;
  double length_max = 1.6;
  int success_tolerance = 3;  // improving batches in a row that double the side
  // Batches without improvement that halve the side; 0 = ceil(max(4, d) / batch).
  int failure_tolerance = 0;
  // How the objectives enter the GP: "standardize" (mean 0, sd 1) or "rank" (each value
  // replaced by the normal quantile of its rank, ties averaged): robust to heavy tails such as
  // walking scores, where most gaits fall at once and a few walk.
  std::string output_transform = "standardize";
  // Where the trust region is centred: "best" (the start's best evaluated point, as TuRBO) or
  // "best_mean" (the evaluated point of lowest GP posterior mean: on a noisy objective the best
  // evaluation is partly luck).
  std::string center = "best";
  // The GP's kernel: "isotropic" (one length scale) or "ard" (one per coordinate, fitted by
  // L-BFGS). With ard the trust region is stretched along the long length scales, as in TuRBO:
  // side_i = length * l_i / geometric mean(l), so its volume is that of the cube.
  std::string kernel = "isotropic";

  bool IsValid(std::string* why) const { return CheckOptions(*this, why); }
  static TrustRegionBoOptions FromJson(const nlohmann::json& params);
  template <class O, class V>
  static void Fields(O& o, V& v) {
    v.Integer("batch_size", o.batch_size, 1, 1000);
    v.Integer("initial_points", o.initial_points, 0, 100000);  // 1 counts as 2: a GP needs two
    v.Integer("candidates", o.candidates, 1, 5000);
    v.Integer("max_model_points", o.max_model_points, 2, 5000);
    v.NumberAbove("length_init", o.length_init, 0.0, 2.0);
    v.NumberAbove("length_min", o.length_min, 0.0, 1.0);
    v.NumberAbove("length_max", o.length_max, 0.0, 2.0);
    v.Integer("success_tolerance", o.success_tolerance, 1, 1000);
    v.Integer("failure_tolerance", o.failure_tolerance, 0, 1000);
    v.OneOf("output_transform", o.output_transform,
            {{"standardize", std::string("standardize")}, {"rank", std::string("rank")}});
    v.OneOf("center", o.center,
            {{"best", std::string("best")}, {"best_mean", std::string("best_mean")}});
    v.OneOf("kernel", o.kernel,
            {{"isotropic", std::string("isotropic")}, {"ard", std::string("ard")}});
    v.Require(o.length_min <= o.length_init && o.length_init <= o.length_max, "length_init",
              "needs length_min <= length_init <= length_max");
  }
};

// Bayesian optimization in a trust region (TuRBO-1, Eriksson et al., NeurIPS 2019): a Gaussian
// process (optimizers/gaussian_process.h) fitted to the points of the current start, batches
// chosen by Thompson sampling among random candidates in a box around the best point, the box
// doubled after repeated improvement and halved after repeated failure; when it shrinks below
// length_min the search restarts from a fresh design. Built for small budgets of expensive,
// noisy evaluations (a walking evaluation is seconds of simulation).
class TrustRegionBo : public AskTellOptimizer {
 public:
  explicit TrustRegionBo(TrustRegionBoOptions options = {})
      : options_(Validated(options, "turbo")) {}

  std::string Name() const override { return "turbo"; }
  void Initialize(const Bounds& bounds, uint64_t seed) override;
  std::vector<Vector> Ask(int64_t max_count) override;
  void Tell(const std::vector<Vector>& xs, const std::vector<double>& objectives) override;
  StopReason ShouldStop() const override { return StopReason::kNone; }
  Vector BestX() const override { return best_.x; }
  double BestObjective() const override { return best_.f; }
  nlohmann::json SaveState() const override;
  void LoadState(const nlohmann::json& state) override;

  double length() const { return length_; }
  int restarts() const { return restarts_; }

 private:
  void StartDesign();  // a new Latin-hypercube design; the trust region reset
  std::vector<Vector> ProposeInRegion(int count);
  Vector ToUnit(const Vector& x) const;
  Vector FromUnit(const Vector& u) const;

  TrustRegionBoOptions options_;
  Bounds bounds_;
  Rng rng_;
  bool initialized_ = false;
  std::vector<Vector> design_;   // unit-cube design points not yet asked
  std::vector<Vector> unit_x_;   // every told point of the current start, unit cube
  std::vector<double> values_;   // their objectives (non-finite replaced by the worst)
  std::vector<Vector> pending_;  // unit-cube points of the current batch not yet asked
  bool batch_from_design_ = true;
  int batch_size_ = 0;           // points in the current batch
  int batch_told_ = 0;           // of which told
  double batch_start_best_ = 0;  // the start's best objective when the batch was made
  double length_ = 0.8;
  int successes_ = 0;
  int failures_ = 0;
  int restarts_ = 0;
  BestPoint best_;        // over the whole run
  BestPoint start_best_;  // over the current start (unit cube)
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_TRUST_REGION_BO_H_
