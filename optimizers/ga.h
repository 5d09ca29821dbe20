#ifndef WALKOPT_OPTIMIZERS_GA_H_
#define WALKOPT_OPTIMIZERS_GA_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/best_point.h"
#include "optimizers/optimizer.h"
#include "optimizers/option_check.h"
#include "optimizers/rng.h"

namespace walkopt {

// Defaults are the paper's GAlib 2.4.7 settings (docs/facts/implementation-facts.md).
struct GaOptions {
  enum class BoundHandling { kNone, kClip, kReflect };  // for crossover children
  enum class Selection { kRoulette, kTournament };

  int population = 150;
  double replacement = 0.8;  // offspring per generation = round(replacement * population)
  double crossover_probability = 0.9;
  double blx_alpha = 0.5;
  BoundHandling bound_handling = BoundHandling::kNone;  // the paper's children leave the bounds
  double mutation_probability = 0.05;
  double mutation_stddev = 1.0;
  bool mutation_stddev_relative = false;  // stddev times each gene's range
  double scaling_multiplier = 1.2;
  Selection selection = Selection::kRoulette;
  int tournament_size = 2;
  // 0: GAlib's steady state, offspring join and the worst of both are removed (the best can
  // never be lost). e > 0: offspring replace everyone but the e best of the old population,
  // which keeps more diversity.
  int elitism = 0;
  double convergence_threshold = 0;  // relative improvement of the best; 0 = never converge
  int convergence_generations = 1;   // consecutive generations below the threshold
  // GAlib keeps the score of a child that is an unmutated copy of its parent instead of
  // evaluating it again; true evaluates every child (useful on noisy objectives).
  bool evaluate_copies = false;

  int OffspringCount() const;
  bool IsValid(std::string* why) const { return CheckOptions(*this, why); }
  // Maps a JSON parameter object onto the fields; throws OptimizerConfigError.
  static GaOptions FromJson(const nlohmann::json& params);

  // Every option once: key, member, valid range (option_check.h).
  template <class O, class V>
  static void Fields(O& o, V& v) {
    v.Integer("population", o.population, 2, 1000000);
    v.NumberAbove("replacement", o.replacement, 0.0, 1.0);
    v.Number("crossover_probability", o.crossover_probability, 0.0, 1.0);
    v.Number("blx_alpha", o.blx_alpha, 0.0, 10.0);
    v.OneOf("bound_handling", o.bound_handling,
            {{"none", BoundHandling::kNone},
             {"clip", BoundHandling::kClip},
             {"reflect", BoundHandling::kReflect}});
    v.Number("mutation_probability", o.mutation_probability, 0.0, 1.0);
    v.Number("mutation_stddev", o.mutation_stddev, 0.0, 1e300);
    v.Flag("mutation_stddev_relative", o.mutation_stddev_relative);
    // GAlib requires > 1: the scaling formula divides by (multiplier - 1).
    v.NumberAbove("scaling_multiplier", o.scaling_multiplier, 1.0, 1e6);
    v.OneOf("selection", o.selection,
            {{"roulette", Selection::kRoulette}, {"tournament", Selection::kTournament}});
    v.Integer("tournament_size", o.tournament_size, 1, 1000000);
    v.Integer("elitism", o.elitism, 0, o.population - 1);
    v.Number("convergence_threshold", o.convergence_threshold, 0.0, 1e300);
    v.Integer("convergence_generations", o.convergence_generations, 1, 1000000);
    v.Flag("evaluate_copies", o.evaluate_copies);
  }
};

// GAlib's GASteadyStateGA on real genomes: roulette selection on linearly scaled fitness,
// blend crossover, Gaussian mutation, offspring added and the worst removed. The framework
// minimises, so the fitness the GA maximises is -objective.
//
// Ask() first hands out the initial population (uniform in the bounds), then each
// generation's offspring that need an evaluation, in pieces if max_count is small. A
// generation is complete, and replacement happens, once all its candidates were told.
class SteadyStateGa : public AskTellOptimizer {
 public:
  explicit SteadyStateGa(GaOptions options = {});

  std::string Name() const override { return "ga"; }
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
  const GaOptions& options() const { return options_; }
  const std::vector<Vector>& population() const { return population_; }
  const Vector& population_objectives() const { return population_f_; }
  int64_t generation() const { return generation_; }  // completed offspring generations
  int last_offspring_count() const { return static_cast<int>(children_.size()); }

 private:
  void BeginOffspringGeneration();
  void FinishGeneration();
  void Replace();
  void UpdateConvergence();
  size_t SelectParent(const Vector& scaled);
  Vector Cross(const Vector& mom, const Vector& dad);

  GaOptions options_;
  Bounds bounds_;
  Vector mutation_stddev_;
  Rng rng_;
  bool initialized_ = false;
  std::vector<Vector> population_;
  Vector population_f_;
  // The generation in progress: the initial population, then each batch of offspring.
  bool initial_phase_ = true;
  std::vector<Vector> children_;
  Vector children_f_;
  std::vector<int> to_evaluate_;  // indices into children_ still to be asked and told
  size_t told_ = 0;
  size_t asked_ = 0;
  int64_t generation_ = 0;
  BestPoint best_;
  double last_generation_best_ = 0;
  int stalled_generations_ = 0;
  StopReason stop_ = StopReason::kNone;
  std::string stop_message_;
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_GA_H_
