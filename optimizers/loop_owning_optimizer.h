#ifndef WALKOPT_OPTIMIZERS_LOOP_OWNING_OPTIMIZER_H_
#define WALKOPT_OPTIMIZERS_LOOP_OWNING_OPTIMIZER_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/best_point.h"
#include "optimizers/optimizer.h"
#include "optimizers/rng.h"

namespace walkopt {

// Common part of the NLopt and Ceres adapters, whose libraries own the loop: Minimize() is
// the only way to run them (they have no Ask/Tell).
//
// Resuming: a library's internal state cannot be saved, so SaveState() holds only the best
// point and the counters of the last Minimize(). An interrupted run is resumed by the study
// replaying the recorded evaluations from its cache: Minimize() is deterministic for a seed
// (same bounds, same options, same objective values -> same sequence of points), so the
// replayed prefix costs no simulation and the run continues where it stopped.
class LoopOwningOptimizer : public Optimizer {
 public:
  void Initialize(const Bounds& bounds, uint64_t seed) override;
  Vector BestX() const override { return best_.x; }
  double BestObjective() const override { return best_.f; }
  nlohmann::json SaveState() const override;
  void LoadState(const nlohmann::json& state) override;

 protected:
  // The start point: centre of the bounds, or uniform in them from the seed.
  Vector StartPoint(bool random) const;
  void Record(const OptimizeResult& result);
  void RequireInitialized() const;

  Bounds bounds_;
  uint64_t seed_ = 0;
  bool initialized_ = false;
  BestPoint best_;
  int64_t evaluations_ = 0;
  int64_t generations_ = 0;
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_LOOP_OWNING_OPTIMIZER_H_
