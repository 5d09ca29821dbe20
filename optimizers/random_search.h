#ifndef WALKOPT_OPTIMIZERS_RANDOM_SEARCH_H_
#define WALKOPT_OPTIMIZERS_RANDOM_SEARCH_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/best_point.h"
#include "optimizers/optimizer.h"
#include "optimizers/option_check.h"
#include "optimizers/rng.h"

namespace walkopt {

struct RandomSearchOptions {
  int batch_size = 10;  // candidates per Ask (evaluated in parallel by the study)

  bool IsValid(std::string* why) const { return CheckOptions(*this, why); }
  static RandomSearchOptions FromJson(const nlohmann::json& params);
  template <class O, class V>
  static void Fields(O& o, V& v) {
    v.Integer("batch_size", o.batch_size, 1, 1000000);
  }
};

// Baseline: independent points uniform in the bounds. Anything smarter should beat it.
class RandomSearch : public AskTellOptimizer {
 public:
  explicit RandomSearch(RandomSearchOptions options = {})
      : options_(Validated(options, "random")) {}

  std::string Name() const override { return "random"; }
  void Initialize(const Bounds& bounds, uint64_t seed) override;
  std::vector<Vector> Ask(int64_t max_count) override;
  void Tell(const std::vector<Vector>& xs, const std::vector<double>& objectives) override;
  Vector BestX() const override { return best_.x; }
  double BestObjective() const override { return best_.f; }
  nlohmann::json SaveState() const override;
  void LoadState(const nlohmann::json& state) override;

 private:
  RandomSearchOptions options_;
  Bounds bounds_;
  Rng rng_;
  bool initialized_ = false;
  bool start_pending_ = false;  // the warm start has not been handed out yet
  BestPoint best_;
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_RANDOM_SEARCH_H_
